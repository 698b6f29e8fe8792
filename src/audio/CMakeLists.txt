# src/audio: the mixer (audio.h): PLAY's state to 16-bit stereo PCM. No SDL,
# no files: the platform pulls its samples.
add_library(raymite_audio STATIC mixer.c)
target_include_directories(raymite_audio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_audio PRIVATE m raymite_warnings)
