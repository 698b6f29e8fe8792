# src/cli: the raymite executable: options, the host callbacks, and the
# wiring of interpreter, bindings, engine, display and platform.
add_executable(raymite main.c options.c console_host.c)
target_compile_definitions(raymite PRIVATE RAYMITE_VERSION="${PROJECT_VERSION}")
target_link_libraries(raymite PRIVATE raymite_console raymite_bind raymite_basic raymite_warnings)
