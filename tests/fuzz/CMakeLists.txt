# tests/fuzz: the fuzz harnesses (BASIC programs, engine call sequences,
# .spr files, bench scenes, sound files). Every build makes a plain replay
# program per harness and a CTest test that runs the seed corpus and the kept
# crash inputs (regress/<fuzzer>/) through it; with -DRAYMITE_FUZZ=ON (clang
# only, configured by scripts/fuzz in build-fuzz) the libFuzzer binaries too.
option(RAYMITE_FUZZ "Build the libFuzzer targets (clang; see scripts/fuzz)" OFF)
if(RAYMITE_FUZZ AND NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RAYMITE_FUZZ needs clang (CC=clang); scripts/fuzz sets it up")
endif()

set(FUZZ_SRC ${CMAKE_CURRENT_SOURCE_DIR})
set(FUZZ_BENCH ${CMAKE_SOURCE_DIR}/bench)
# The BASIC core calls malloc itself, so its heap cap wraps the C allocator
# at link time (fuzz_alloc_cap.c).
set(FUZZ_WRAP_MALLOC
  -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc -Wl,--wrap=free)

# raymite_fuzz_harness(NAME SOURCES ... LIBS ... [WRAP])
function(raymite_fuzz_harness name)
  cmake_parse_arguments(H "WRAP" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  set(targets fuzz_replay_${name})
  add_executable(fuzz_replay_${name} ${FUZZ_SRC}/fuzz_replay.c ${H_SOURCES})
  if(RAYMITE_FUZZ)
    list(APPEND targets fuzz_${name})
    add_executable(fuzz_${name} ${H_SOURCES})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
  foreach(t ${targets})
    target_include_directories(${t} PRIVATE ${FUZZ_SRC} ${H_INCLUDES})
    target_link_libraries(${t} PRIVATE ${H_LIBS} raymite_warnings)
    if(H_WRAP)
      target_link_options(${t} PRIVATE ${FUZZ_WRAP_MALLOC})
    endif()
  endforeach()
endfunction()

if(TARGET raymite_basic)
  set(basic_sources ${FUZZ_SRC}/fuzz_basic.c ${FUZZ_SRC}/fuzz_basic_ext.c
                    ${FUZZ_SRC}/fuzz_alloc_cap.c)
  set(basic_libs raymite_basic)
  # The RAY/graphics bindings join the BASIC fuzzer through one more
  # extension entry, fuzz_basic_bind.c (docs/fuzzing.md).
  if(TARGET raymite_bind AND EXISTS ${FUZZ_SRC}/fuzz_basic_bind.c)
    list(APPEND basic_sources ${FUZZ_SRC}/fuzz_basic_bind.c)
    list(APPEND basic_libs raymite_bind)
    set(basic_bind ON)
  endif()
  raymite_fuzz_harness(basic WRAP SOURCES ${basic_sources} LIBS ${basic_libs})
  if(basic_bind)
    target_compile_definitions(fuzz_replay_basic PRIVATE RAYMITE_FUZZ_BIND)
    if(RAYMITE_FUZZ)
      target_compile_definitions(fuzz_basic PRIVATE RAYMITE_FUZZ_BIND)
    endif()
  endif()
  add_test(NAME fuzz.regress.basic
    COMMAND fuzz_replay_basic --suffix=.bas ${CMAKE_SOURCE_DIR}/tests/basic
            ${CMAKE_SOURCE_DIR}/bench/basic ${CMAKE_SOURCE_DIR}/examples
            ${CMAKE_SOURCE_DIR}/tests/bind
            --any ${FUZZ_SRC}/seeds/basic ${FUZZ_SRC}/regress/basic)
  # The committed dictionary is what gen-basic-dict makes from the
  # interpreter's own keyword tables.
  add_test(NAME fuzz.basic_dict_current
    COMMAND sh ${FUZZ_SRC}/gen-basic-dict --check
            ${CMAKE_SOURCE_DIR}/src/basic/lex.c ${FUZZ_SRC}/dict/basic.dict
            ${CMAKE_SOURCE_DIR}/src/bind)
endif()

if(TARGET raymite_engine)
  raymite_fuzz_harness(engine SOURCES ${FUZZ_SRC}/fuzz_engine.c
                       ${FUZZ_SRC}/engine_model.c ${FUZZ_SRC}/engine_rig.c
                       LIBS raymite_engine m)
  # Seeds: the bench scenes turned into call sequences, made at test time.
  if(TARGET raymite_scene_parse)
    add_executable(fuzz_engine_seeds ${FUZZ_SRC}/engine_seeds.c)
    target_include_directories(fuzz_engine_seeds PRIVATE ${FUZZ_SRC})
    target_link_libraries(fuzz_engine_seeds PRIVATE raymite_scene_parse
                          raymite_warnings)
    set(engine_seed_dir ${CMAKE_CURRENT_BINARY_DIR}/engine-seeds)
    add_test(NAME fuzz.engine_seeds
      COMMAND fuzz_engine_seeds ${engine_seed_dir}
              ${FUZZ_BENCH}/scenes/hall.scene ${FUZZ_BENCH}/scenes/maze.scene
              ${FUZZ_BENCH}/scenes/close.scene ${FUZZ_BENCH}/scenes/crowd.scene)
    set_tests_properties(fuzz.engine_seeds PROPERTIES
                         FIXTURES_SETUP fuzz_engine_seeds)
  endif()
  add_test(NAME fuzz.regress.engine
    COMMAND fuzz_replay_engine ${engine_seed_dir} ${FUZZ_SRC}/regress/engine)
  if(TARGET raymite_scene_parse)
    set_tests_properties(fuzz.regress.engine PROPERTIES
                         FIXTURES_REQUIRED fuzz_engine_seeds)
  endif()
endif()

if(TARGET raymite_gfx)
  raymite_fuzz_harness(spr SOURCES ${FUZZ_SRC}/fuzz_spr.c LIBS raymite_gfx)
  add_test(NAME fuzz.regress.spr
    COMMAND fuzz_replay_spr ${FUZZ_SRC}/seeds/spr ${FUZZ_SRC}/regress/spr)
endif()

if(TARGET raymite_gfx AND TARGET raymite_png)
  raymite_fuzz_harness(image SOURCES ${FUZZ_SRC}/fuzz_image.c LIBS raymite_gfx raymite_png)
  add_test(NAME fuzz.regress.image
    COMMAND fuzz_replay_image ${FUZZ_SRC}/seeds/image)
endif()

if(TARGET raymite_decode)
  raymite_fuzz_harness(sound SOURCES ${FUZZ_SRC}/fuzz_sound.c LIBS raymite_decode)
  add_test(NAME fuzz.regress.sound
    COMMAND fuzz_replay_sound ${FUZZ_SRC}/seeds/sound --any ${FUZZ_SRC}/regress/sound)
endif()

if(TARGET raymite_scene_parse AND TARGET raymite_engine)
  raymite_fuzz_harness(scene SOURCES ${FUZZ_SRC}/fuzz_scene.c
                       ${FUZZ_BENCH}/scene_run.c
                       LIBS raymite_scene_parse raymite_engine
                       INCLUDES ${FUZZ_BENCH})
  add_test(NAME fuzz.regress.scene
    COMMAND fuzz_replay_scene --suffix=.scene ${FUZZ_BENCH}/scenes
            ${FUZZ_BENCH}/bad-scenes --any ${FUZZ_SRC}/regress/scene)
endif()
