# bench/: the scene tool (raymite-scene), the scene parser, and the tests
# that guard them: golden checksums per scene, malformed-scene messages and
# the parser's unit test. The callgrind benchmark (scripts/bench) is not a
# test: it is slow and run by `make bench`.
add_library(raymite_scene_parse STATIC scene.c)
target_include_directories(raymite_scene_parse PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(raymite_scene_parse PUBLIC m PRIVATE raymite_warnings)

add_executable(raymite-scene raymite_scene.c frames.c scene_run.c)
target_link_libraries(raymite-scene PRIVATE raymite_scene_parse raymite_engine
                      raymite_png raymite_warnings)

set(BENCH_SCENES hall maze close crowd)

# Golden frames: a regression guard only (see docs/bench.md for refreshing
# bench/golden.txt with `scripts/bench --update-golden`).
foreach(name IN LISTS BENCH_SCENES)
  add_test(NAME bench_golden_${name}
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:raymite-scene>
            -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/scenes/${name}.scene
            -DNAME=${name} -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden.txt
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake)
endforeach()

# The firmware CPU's narrow code paths built on the host must give the same
# frames (src/engine/internal.h, RAY_WIDE_HOST).
if(TARGET raymite_engine_narrow)
  add_executable(raymite-scene-narrow raymite_scene.c frames.c scene_run.c)
  target_link_libraries(raymite-scene-narrow PRIVATE raymite_scene_parse
                        raymite_engine_narrow raymite_png raymite_warnings)
  foreach(name IN LISTS BENCH_SCENES)
    add_test(NAME bench_golden_narrow_${name}
      COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:raymite-scene-narrow>
              -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/scenes/${name}.scene
              -DNAME=${name} -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden.txt
              -P ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake)
  endforeach()
endif()

# Every file in bad-scenes/ must be refused with the line its first line
# names (`# expect LINE: text`).
add_test(NAME bench_bad_scenes
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:raymite-scene>
          -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/bad-scenes
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_scenes.cmake)

find_path(CMOCKA_INCLUDE_DIR cmocka.h)
find_library(CMOCKA_LIBRARY cmocka)
add_executable(bench_scene_test test_scene.c)
target_include_directories(bench_scene_test PRIVATE ${CMOCKA_INCLUDE_DIR})
target_link_libraries(bench_scene_test PRIVATE raymite_scene_parse
                      ${CMOCKA_LIBRARY} raymite_warnings)
add_test(NAME bench_scene_parse COMMAND bench_scene_test)

# the sprite workload's output against its generator's model
# (sprite_scene.py); its instruction count is scripts/bench-basic's (make
# bench), not part of the suite
# (not in a narrowed build without the command line, e.g. the fuzzers')
if(TARGET raymite)
foreach(prog sprite_scene)
  add_test(NAME bench_basic_${prog}
           COMMAND sh ${CMAKE_SOURCE_DIR}/tests/basic/run_bas_test.sh
                   $<TARGET_FILE:raymite> ${CMAKE_CURRENT_SOURCE_DIR}/basic/${prog}.bas
                   ${CMAKE_CURRENT_BINARY_DIR}/basic-out)
endforeach()
endif()
