# Engine unit tests (cmocka), one executable per engine module.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

add_library(engine_test_helpers STATIC helpers.c ref_render.c)
target_link_libraries(engine_test_helpers PUBLIC raymite_engine PkgConfig::CMOCKA
                      PRIVATE raymite_warnings)
# white-box tests (trigonometry, the reference renderer) see engine internals
target_include_directories(engine_test_helpers PUBLIC ${CMAKE_SOURCE_DIR}/src/engine)

# The same helpers over the engine built with the firmware CPU's narrow
# paths (src/engine/internal.h, RAY_WIDE_HOST).
add_library(engine_test_helpers_narrow STATIC EXCLUDE_FROM_ALL helpers.c ref_render.c)
target_link_libraries(engine_test_helpers_narrow PUBLIC raymite_engine_narrow
                      PkgConfig::CMOCKA PRIVATE raymite_warnings)
target_include_directories(engine_test_helpers_narrow PUBLIC ${CMAKE_SOURCE_DIR}/src/engine)

# The geometry and frame tests over the engine whose caster falls back to
# walking every column after one level of refinement.
add_library(engine_test_helpers_shallow STATIC EXCLUDE_FROM_ALL helpers.c ref_render.c)
target_link_libraries(engine_test_helpers_shallow PUBLIC raymite_engine_shallow
                      PkgConfig::CMOCKA PRIVATE raymite_warnings)
target_include_directories(engine_test_helpers_shallow PUBLIC ${CMAKE_SOURCE_DIR}/src/engine)
foreach(name test_reference test_cast test_render)
  add_executable(engine_shallow_${name} ${name}.c)
  target_link_libraries(engine_shallow_${name} PRIVATE engine_test_helpers_shallow
                        raymite_warnings)
  add_test(NAME engine-shallow/${name} COMMAND engine_shallow_${name})
endforeach()

file(GLOB ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${ENGINE_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(engine_${name} ${src})
  target_link_libraries(engine_${name} PRIVATE engine_test_helpers raymite_warnings)
  add_test(NAME engine/${name} COMMAND engine_${name})
  add_executable(engine_narrow_${name} ${src})
  target_link_libraries(engine_narrow_${name} PRIVATE engine_test_helpers_narrow
                        raymite_warnings)
  add_test(NAME engine-narrow/${name} COMMAND engine_narrow_${name})
endforeach()
