# src/engine: the raycaster. Pure C: no I/O, no globals, no allocation while
# rendering. Links only libm.
set(PATTERNS_C ${CMAKE_CURRENT_BINARY_DIR}/patterns.c)
set(PATTERN_COLUMNS_C ${CMAKE_CURRENT_BINARY_DIR}/pattern_columns.c)
add_custom_command(
  OUTPUT ${PATTERNS_C} ${PATTERN_COLUMNS_C}
  COMMAND ${CMAKE_COMMAND} -DIN=${RAYMITE_DATA_DIR}/fill-patterns.txt
          -DOUT=${PATTERNS_C} -DOUT_COLUMNS=${PATTERN_COLUMNS_C}
          -P ${CMAKE_SOURCE_DIR}/tools/gen_patterns.cmake
  DEPENDS ${RAYMITE_DATA_DIR}/fill-patterns.txt
          ${CMAKE_SOURCE_DIR}/tools/gen_patterns.cmake
  COMMENT "Generating the fill-pattern table")

file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(raymite_engine STATIC ${ENGINE_SOURCES} ${PATTERNS_C}
                                  ${PATTERN_COLUMNS_C})
target_include_directories(raymite_engine PUBLIC ${CMAKE_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_engine PUBLIC m PRIVATE raymite_warnings)

# The same engine with the 32-bit CPU's code paths forced on (see
# RAY_WIDE_HOST in internal.h), for the tests only: the firmware's paths are
# held to the same pixels on the host.
add_library(raymite_engine_narrow STATIC EXCLUDE_FROM_ALL ${ENGINE_SOURCES}
            ${PATTERNS_C} ${PATTERN_COLUMNS_C})
target_compile_definitions(raymite_engine_narrow PRIVATE RAY_FORCE_NARROW)
target_include_directories(raymite_engine_narrow PUBLIC ${CMAKE_SOURCE_DIR}/include
                                                 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_engine_narrow PUBLIC m PRIVATE raymite_warnings)

# And with the caster's refinement cut off after one level, so that its
# fallback (walking the columns left one by one) runs in the tests; the
# bench scenes and the random test scenes never reach the real limit.
add_library(raymite_engine_shallow STATIC EXCLUDE_FROM_ALL ${ENGINE_SOURCES}
            ${PATTERNS_C} ${PATTERN_COLUMNS_C})
target_compile_definitions(raymite_engine_shallow PRIVATE RAY_REFINE_DEPTH=1)
target_include_directories(raymite_engine_shallow PUBLIC ${CMAKE_SOURCE_DIR}/include
                                                  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_engine_shallow PUBLIC m PRIVATE raymite_warnings)
