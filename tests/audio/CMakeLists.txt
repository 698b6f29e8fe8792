# tests/audio: the mixer's unit tests (cmocka) and PLAY checked on the
# samples of --record-audio and on its error texts (python3 computes the
# expected figures independently of raymite).
find_library(CMOCKA_LIB cmocka REQUIRED)
add_executable(audio_test_mixer test_mixer.c)
target_link_libraries(audio_test_mixer PRIVATE raymite_audio ${CMOCKA_LIB} raymite_warnings)
add_test(NAME audio.mixer COMMAND audio_test_mixer)

# The sound files the tests play, written with libsndfile's encoders and
# libxmp (make_fixtures.c), not with raymite's own code.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(XMP REQUIRED IMPORTED_TARGET libxmp)
add_executable(audio_make_fixtures make_fixtures.c)
target_link_libraries(audio_make_fixtures PRIVATE PkgConfig::SNDFILE PkgConfig::XMP m raymite_warnings)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME audio.play_wav
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/play_test.py
                 $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/wav
                 $<TARGET_FILE:audio_make_fixtures>)
add_test(NAME audio.play_errors
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/play_errors.py
                 $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/err
                 $<TARGET_FILE:audio_make_fixtures>)
add_test(NAME audio.play_end
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/play_end.py
                 $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/end
                 $<TARGET_FILE:audio_make_fixtures>)
add_test(NAME audio.sample_hires
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/play_sample_hires.py
                 $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/hires)
