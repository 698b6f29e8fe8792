# src/audio: the mixer (audio.h): PLAY's state to 16-bit stereo PCM. No SDL,
# no files: the platform pulls its samples. The decoders beside it.
add_library(raymite_audio STATIC mixer.c)
target_include_directories(raymite_audio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_audio PRIVATE m raymite_warnings)

# The browser build (make web) has none of the decoders' libraries: its
# decode_web.c decodes WAV, FLAC and MP3 with the browser's own decoders
# (Web Audio) and refuses MODs with AU_DECODE_UNAVAILABLE.
if(EMSCRIPTEN)
  add_library(raymite_decode STATIC decode_web.c decode_list.c)
  target_include_directories(raymite_decode PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(raymite_decode PUBLIC raymite_audio PRIVATE raymite_warnings)
  return()
endif()

# The decoders (decode.h): libsndfile for WAV/FLAC, libmpg123 for MP3,
# libxmp for MODs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(XMP REQUIRED IMPORTED_TARGET libxmp)
pkg_check_modules(MPG123 REQUIRED IMPORTED_TARGET libmpg123)
add_library(raymite_decode STATIC decode.c decode_list.c)
target_include_directories(raymite_decode PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_decode PUBLIC raymite_audio
  PRIVATE PkgConfig::SNDFILE PkgConfig::XMP PkgConfig::MPG123 raymite_warnings)
