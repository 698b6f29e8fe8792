# src/platform: display, keyboard, clock, image files. The PNG writer (and
# the temporary-and-rename of capture files, out_file.c) is
# shared with the scene tool.
if(EMSCRIPTEN)
  # The browser build (make web): the page is the display, keyboard and
  # clock (web.c); no SDL, libpng or giflib there.
  add_library(raymite_platform STATIC plat.c keys.c palette.c web.c)
  target_include_directories(raymite_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(raymite_platform PUBLIC raymite_gfx PRIVATE m raymite_warnings)
  if(NOT RAYMITE_WEB_ASYNCIFY)
    target_compile_definitions(raymite_platform PRIVATE RAYMITE_WEB_BLOCKING)
  endif()
  return()
endif()
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED) # libjpeg-turbo: LOAD JPG (jpg_in.c)
add_library(raymite_png STATIC png_out.c png_in.c jpg_in.c out_file.c palette.c)
target_include_directories(raymite_png PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_png PUBLIC PNG::PNG JPEG::JPEG PRIVATE raymite_warnings)

find_package(GIF REQUIRED)
find_package(SDL2 REQUIRED)
# The platform interface (plat.h) with both implementations; the CLI links
# this and picks one at run time.
add_library(raymite_platform STATIC
  plat.c keys.c keyscript.c gif_out.c wav_out.c headless.c sdl.c)
target_include_directories(raymite_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_platform
  PUBLIC raymite_gfx raymite_png
  PRIVATE GIF::GIF SDL2::SDL2 m raymite_warnings)
