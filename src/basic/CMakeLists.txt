# src/basic: the MMBasic interpreter core. No graphics, files or terminal:
# the embedder supplies them through bas_host and the extension API (bas.h).
file(GLOB BASIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(raymite_basic STATIC ${BASIC_SOURCES})
target_include_directories(raymite_basic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_basic PUBLIC m PRIVATE raymite_warnings)
# AES-128 of MATH AES128 / LONGSTRING AES128 (lib_aes.c): nettle; the
# browser build has none and gives a clear error there.
if(NOT EMSCRIPTEN)
  find_library(NETTLE_LIB nettle REQUIRED)
  target_link_libraries(raymite_basic PUBLIC ${NETTLE_LIB})
endif()
