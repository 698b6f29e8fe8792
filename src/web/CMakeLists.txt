# src/web: the browser build (make web, emscripten only). raymite.js and
# raymite.wasm are the interpreter, bindings, engine and gfx of the desktop
# build with the page as the platform (src/platform/web.c); the page
# (page/) and a copy of examples/ with a list of its files go beside them,
# so build-web/ is a static site.
if(NOT EMSCRIPTEN)
  return()
endif()

add_executable(raymite_web main.c ${CMAKE_SOURCE_DIR}/src/cli/console_host.c)
target_include_directories(raymite_web PRIVATE ${CMAKE_SOURCE_DIR}/src/cli)
target_link_libraries(raymite_web PRIVATE raymite_bind raymite_basic raymite_warnings)
# Asyncify lets the program's waits (and plat_poll's slices) return to the
# browser and resume; 64 KB holds the deepest interpreter stack that is
# saved at a wait (nested SUBs and expressions).
if(RAYMITE_WEB_ASYNCIFY)
  target_link_options(raymite_web PRIVATE -sASYNCIFY=1 -sASYNCIFY_STACK_SIZE=65536)
endif()
target_link_options(raymite_web PRIVATE
  -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web -sFORCE_FILESYSTEM=1
  -sEXPORTED_FUNCTIONS=_main,_raymite_web_run
  -sEXPORTED_RUNTIME_METHODS=ccall,FS
  -lidbfs.js)
set_target_properties(raymite_web PROPERTIES
  OUTPUT_NAME raymite SUFFIX ".js"
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The page and the examples, with examples/index.json (the file list the
# page offers and copies into the program's folder).
file(GLOB PAGE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/*)
file(GLOB EXAMPLE_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/examples
     ${CMAKE_SOURCE_DIR}/examples/*)
list(SORT EXAMPLE_FILES)
set(EXAMPLES_JSON "[")
set(sep "")
foreach(f ${EXAMPLE_FILES})
  string(APPEND EXAMPLES_JSON "${sep}\"${f}\"")
  set(sep ", ")
endforeach()
string(APPEND EXAMPLES_JSON "]\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/index.json "${EXAMPLES_JSON}")
add_custom_target(raymite_web_site ALL
  COMMAND ${CMAKE_COMMAND} -E copy ${PAGE_FILES} ${CMAKE_BINARY_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/examples
          ${CMAKE_BINARY_DIR}/examples
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_BINARY_DIR}/index.json
          ${CMAKE_BINARY_DIR}/examples/index.json
  DEPENDS ${PAGE_FILES}
  COMMENT "Copying the page and examples into ${CMAKE_BINARY_DIR}")
