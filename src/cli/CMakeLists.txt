# src/cli: the raymite executable (console host for now).
add_executable(raymite main.c options.c console_host.c)
target_compile_definitions(raymite PRIVATE RAYMITE_VERSION="${PROJECT_VERSION}")
target_link_libraries(raymite PRIVATE raymite_basic raymite_warnings)
