# tests/e2e: the examples run headless for a number of frames with
# scripted keys (exit status, stdout, properties of the frames, golden
# frame hashes), the --record GIF decoded back, and the real SDL window
# under Xvfb driven by xdotool.
find_package(PNG REQUIRED)
find_package(GIF REQUIRED)
add_executable(e2e_probe e2e_probe.c)
target_link_libraries(e2e_probe PRIVATE PNG::PNG GIF::GIF raymite_warnings)

set(E2E_ENV "RAYMITE=$<TARGET_FILE:raymite>;PROBE=$<TARGET_FILE:e2e_probe>;EXAMPLES=${CMAKE_SOURCE_DIR}/examples;E2E=${CMAKE_CURRENT_SOURCE_DIR};OUT=${CMAKE_CURRENT_BINARY_DIR}/out")
foreach(t demo_walk demo_frames demo_esc quickstart doors gameloop record layer automap gemhunt)
  add_test(NAME e2e.${t} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
  set_tests_properties(e2e.${t} PROPERTIES ENVIRONMENT "${E2E_ENV}" TIMEOUT 120)
endforeach()

# --window where no window can open. It starts SDL's video, whose D-Bus
# use leaks (LeakSanitizer), hence the label.
add_test(NAME e2e.no_window COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/no_window.sh)
set_tests_properties(e2e.no_window PROPERTIES ENVIRONMENT "${E2E_ENV}" TIMEOUT 120
                     LABELS no-sanitize)

# The window: SDL and the X libraries are not sanitizer-clean.
add_test(NAME e2e.window COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/window.sh)
set_tests_properties(e2e.window PROPERTIES ENVIRONMENT "${E2E_ENV}" TIMEOUT 120
                     LABELS no-sanitize SKIP_RETURN_CODE 77
                     RESOURCE_LOCK xvfb)

# Sound in the window: SDL's dummy, a missing and the disk audio driver.
add_test(NAME e2e.window_audio COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/window_audio.sh)
set_tests_properties(e2e.window_audio PROPERTIES ENVIRONMENT "${E2E_ENV}" TIMEOUT 120
                     LABELS no-sanitize SKIP_RETURN_CODE 77
                     RESOURCE_LOCK xvfb)

# The prompt in the window (src/console): keys through the X server.
add_test(NAME e2e.edit_window COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/edit_window.sh)
set_tests_properties(e2e.edit_window PROPERTIES ENVIRONMENT "${E2E_ENV}" TIMEOUT 120
                     LABELS no-sanitize SKIP_RETURN_CODE 77
                     RESOURCE_LOCK xvfb)
add_test(NAME e2e.ray_window COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/ray_window.sh)
set_tests_properties(e2e.ray_window PROPERTIES ENVIRONMENT "${E2E_ENV}" TIMEOUT 150
                     LABELS no-sanitize SKIP_RETURN_CODE 77
                     RESOURCE_LOCK xvfb)
add_test(NAME e2e.prompt_window COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/prompt_window.sh)
set_tests_properties(e2e.prompt_window PROPERTIES ENVIRONMENT "${E2E_ENV}" TIMEOUT 120
                     LABELS no-sanitize SKIP_RETURN_CODE 77
                     RESOURCE_LOCK xvfb)
add_test(NAME e2e.fm_window COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fm_window.sh)
set_tests_properties(e2e.fm_window PROPERTIES ENVIRONMENT "${E2E_ENV}" TIMEOUT 120
                     LABELS no-sanitize SKIP_RETURN_CODE 77
                     RESOURCE_LOCK xvfb)

# The games and demos of the firmware's own Testfiles/ (testfiles.py,
# docs/games.md), read from a clone of the firmware, never copied here:
# skipped (77) when RAYMITE_FIRMWARE_GIT does not name one.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(RAYMITE_FIRMWARE_GIT "/work/.mirror/UKTailwind+PicoMite/repo" CACHE STRING
    "A (bare) git clone of the PicoMite firmware, for the Testfiles tests")
# demo.bas plays a MOD Testfiles/ lacks: tests/audio's fixture tool makes one
if(TARGET audio_make_fixtures)
  set(testfiles_fixtures $<TARGET_FILE:audio_make_fixtures>)
else()
  set(testfiles_fixtures none)
endif()
foreach(t Breakout Platform example bginterrupt_demo brownian_bg_demo
          raycaster_demo demo MandelbrotTest play_sample_demo TilemapTest)
  add_test(NAME e2e.testfiles.${t}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/testfiles.py ${t}
                   $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/testfiles
                   ${testfiles_fixtures})
  set_tests_properties(e2e.testfiles.${t} PROPERTIES
                       ENVIRONMENT "FIRMWARE_GIT=${RAYMITE_FIRMWARE_GIT}"
                       TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS games)
endforeach()

# thwill1000's mmbasic-sptools unit tests (sptools.py): programs with their
# own asserts, written against the PicoMite and MMB4L, read from a clone of
# that repository, never copied here; skipped (77) without one. The list is
# the tests raymite passes; the others are in docs/corpus.md with why.
set(RAYMITE_SPTOOLS_GIT "/work/.mirror/thwill1000+mmbasic-sptools/repo" CACHE STRING
    "A (bare) git clone of thwill1000/mmbasic-sptools, for its unit tests")
foreach(t splib/string splib/bits splib/ctrl splib/list splib/map splib/map2 splib/math
          splib/set splib/vt100 splib/array splib/inifile gonzo/gonzo spflow/cmdline
          spflow/options spflow/process spgpconfig/spgpconfig sptrans/cmdline
          sptrans/defines sptrans/options sptrans/symbols sptrans/expression
          sptrans/format sptrans/keywords sptrans/lexer sptrans/output sptrans/symproc
          sptrans/trans bas2js/bas2js_trans)
  string(REPLACE "/" "." tn ${t})
  add_test(NAME e2e.sptools.${tn}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sptools.py ${t}
                   $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(e2e.sptools.${tn} PROPERTIES
                       ENVIRONMENT "SPTOOLS_GIT=${RAYMITE_SPTOOLS_GIT}"
                       TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS corpus)
endforeach()
