# port/picomite: the firmware adapter built for the host against the stand-in
# of the firmware's C interface (test/), and its CTest cases. The engine is
# compiled a second time here exactly as raymite.cmake compiles it into the
# firmware: with ray_close renamed and ray_patterns read from Turtle's table.

set(PORT_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(PORT_STANDIN_INCLUDE ${PORT_DIR}/test/include)

# Turtle's fill_patterns for the stand-in: the engine's own generator over
# the same data file, under the firmware's name (no second copy of the data).
set(PORT_PATTERNS_C ${CMAKE_CURRENT_BINARY_DIR}/fill_patterns.c)
set(PORT_COLUMNS_C ${CMAKE_CURRENT_BINARY_DIR}/pattern_columns.c)
add_custom_command(
  OUTPUT ${PORT_PATTERNS_C} ${PORT_COLUMNS_C}
  COMMAND ${CMAKE_COMMAND} -DIN=${RAYMITE_DATA_DIR}/fill-patterns.txt
          -DOUT=${PORT_PATTERNS_C} -DOUT_COLUMNS=${PORT_COLUMNS_C}
          -P ${CMAKE_SOURCE_DIR}/tools/gen_patterns.cmake
  DEPENDS ${RAYMITE_DATA_DIR}/fill-patterns.txt
          ${CMAKE_SOURCE_DIR}/tools/gen_patterns.cmake
  COMMENT "Generating the stand-in's fill_patterns table")
set_source_files_properties(${PORT_PATTERNS_C} PROPERTIES
  COMPILE_DEFINITIONS ray_patterns=fill_patterns)

add_library(raymite_port_standin STATIC
  test/standin_core.c test/standin_text.c test/standin_eval.c test/standin_vars.c
  ${PORT_PATTERNS_C})
target_include_directories(raymite_port_standin
  PUBLIC ${PORT_STANDIN_INCLUDE} ${PORT_DIR}/test
  PRIVATE ${CMAKE_SOURCE_DIR}/include)
# every RP2350 variant of the firmware is compiled with STRUCTENABLED
target_compile_definitions(raymite_port_standin PUBLIC STRUCTENABLED)
target_link_libraries(raymite_port_standin PUBLIC m PRIVATE raymite_warnings)

# The engine as the firmware build compiles it (see raymite.cmake).
file(GLOB PORT_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/engine/*.c)
add_library(raymite_port_engine STATIC ${PORT_ENGINE_SOURCES} ${PORT_COLUMNS_C})
target_include_directories(raymite_port_engine PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_definitions(raymite_port_engine PRIVATE
  ray_patterns=fill_patterns)
target_link_libraries(raymite_port_engine
  PUBLIC raymite_port_standin m PRIVATE raymite_warnings)

add_library(raymite_port STATIC Raycaster.c)
target_include_directories(raymite_port PUBLIC ${PORT_DIR})
target_link_libraries(raymite_port
  PUBLIC raymite_port_engine raymite_port_standin PRIVATE raymite_warnings)

# ---- tests ------------------------------------------------------------------
find_library(PORT_CMOCKA_LIBRARY cmocka)
find_path(PORT_CMOCKA_INCLUDE cmocka.h)
if(NOT PORT_CMOCKA_LIBRARY OR NOT PORT_CMOCKA_INCLUDE)
  message(FATAL_ERROR "port/picomite: cmocka not found (scripts/install-deps)")
endif()

foreach(t standin commands functions errors frame)
  add_executable(port_test_${t} test/test_${t}.c test/fixture.c)
  target_include_directories(port_test_${t} PRIVATE ${PORT_CMOCKA_INCLUDE})
  target_link_libraries(port_test_${t}
    PRIVATE raymite_port ${PORT_CMOCKA_LIBRARY} raymite_warnings)
  add_test(NAME port_${t} COMMAND port_test_${t})
  # a hang (say, in a render loop) fails instead of stalling the suite
  set_tests_properties(port_${t} PROPERTIES TIMEOUT 120)
endforeach()

# The drop-in recipe of README.md (install.sh + the one CMake line), built as
# a stand-in firmware tree with the host compiler and run.
add_test(NAME port_dropin
  COMMAND ${CMAKE_COMMAND} -DREPO=${CMAKE_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/dropin -DCC=${CMAKE_C_COMPILER}
          -DPATTERNS=${PORT_PATTERNS_C} -P ${PORT_DIR}/test/dropin_check.cmake)
set_tests_properties(port_dropin PROPERTIES TIMEOUT 600)

# build-firmware.sh's refusals: it names what is missing and builds nothing.
add_test(NAME port_build_firmware_args
  COMMAND sh ${PORT_DIR}/test/build_firmware_check.sh ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/build_firmware_check)
set_tests_properties(port_build_firmware_args PROPERTIES TIMEOUT 60)
