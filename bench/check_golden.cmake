# CTest helper: renders one scene with raymite-scene and compares its frame
# checksum with the scene's line in golden.txt (`NAME CHECKSUM`).
# Usage: cmake -DTOOL=... -DSCENE=... -DNAME=... -DGOLDEN=... -P check_golden.cmake
execute_process(COMMAND ${TOOL} ${SCENE} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "raymite-scene ${SCENE} failed (${rc}): ${err}")
endif()
if(NOT out MATCHES "checksum=([0-9a-f]+)")
  message(FATAL_ERROR "no checksum in: ${out}")
endif()
set(got ${CMAKE_MATCH_1})
file(STRINGS ${GOLDEN} lines REGEX "^${NAME} ")
if(NOT lines MATCHES "^${NAME} ([0-9a-f]+)")
  message(FATAL_ERROR "${GOLDEN} has no line for ${NAME} (got ${got}; "
                      "see docs/bench.md to refresh)")
endif()
if(NOT got STREQUAL CMAKE_MATCH_1)
  message(FATAL_ERROR "${NAME}: checksum ${got}, golden ${CMAKE_MATCH_1}: "
                      "the frames changed (docs/bench.md says how to "
                      "refresh golden.txt when that is intended)")
endif()
message(STATUS "${NAME}: checksum ${got} matches")
