# The drop-in check: builds a stand-in firmware tree in WORK, runs install.sh
# on it exactly as README.md tells a firmware maintainer, configures and
# builds it with the one added CMake line, and runs the image.
# cmake -DREPO=... -DWORK=... -DCC=... -DPATTERNS=fill_patterns.c -P dropin_check.cmake
set(port ${REPO}/port/picomite)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/graphics)
file(GLOB headers ${port}/test/include/*.h)
file(COPY ${headers} ${port}/test/standin.h ${port}/test/standin_internal.h
          ${port}/test/standin_core.c ${port}/test/standin_text.c
          ${port}/test/standin_eval.c ${port}/test/standin_vars.c
          ${port}/test/dropin/main.c
     DESTINATION ${WORK})
file(COPY_FILE ${PATTERNS} ${WORK}/Turtle.c)
file(COPY_FILE ${port}/test/dropin/firmware-CMakeLists.txt ${WORK}/CMakeLists.txt)

function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dropin: `${ARGN}` failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step(sh ${port}/install.sh ${WORK})
message(STATUS "${step_output}")
foreach(f graphics/Raycaster.c graphics/Raycaster.h graphics/raymite/raymite.cmake
          graphics/raymite/include/raymite/ray.h graphics/raymite/include/raymite/ray_messages.h)
  if(NOT EXISTS ${WORK}/${f})
    message(FATAL_ERROR "dropin: install.sh did not create ${f}")
  endif()
endforeach()
step(${CMAKE_COMMAND} -S ${WORK} -B ${WORK}/build -DCMAKE_C_COMPILER=${CC}
     -DCMAKE_BUILD_TYPE=Release)
step(${CMAKE_COMMAND} --build ${WORK}/build -j2)
step(${WORK}/build/PicoMite)
message(STATUS "${step_output}")
if(NOT step_output MATCHES "dropin ok")
  message(FATAL_ERROR "dropin: the image did not report success")
endif()
