# tests/limits: limits that must hold under hostile programs - runaway
# recursion, allocation and string growth, Ctrl-C and --timeout, capture
# files that cannot be written, no stray files, memory under load.
# NAME.bas programs use tests/basic's runner and file formats.
file(GLOB LIMIT_BAS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.bas)
foreach(bas ${LIMIT_BAS})
  get_filename_component(name ${bas} NAME_WE)
  if(name MATCHES "^soak")
    continue()
  endif()
  add_test(NAME limits.${name}
           COMMAND sh ${CMAKE_SOURCE_DIR}/tests/basic/run_bas_test.sh
                   $<TARGET_FILE:raymite> ${bas} ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(limits.${name} PROPERTIES TIMEOUT 120)
endforeach()

# The peak resident set size of a command (scripts/soak).
add_executable(limits_peakrss peakrss.c)
target_link_libraries(limits_peakrss PRIVATE raymite_warnings)

# 1000 frames of the soak program: in the sanitizer build under
# LeakSanitizer (part of ASan; any leak fails the run), in the normal build
# under valgrind's leak checker (definite, indirect and possible leaks and
# memory errors fail it).
if(RAYMITE_SANITIZE)
  add_test(NAME limits.leak_soak
           COMMAND $<TARGET_FILE:raymite> --headless --frames 1000
                   ${CMAKE_CURRENT_SOURCE_DIR}/soak.bas)
  set_tests_properties(limits.leak_soak PROPERTIES TIMEOUT 300
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1")
else()
  find_program(VALGRIND valgrind)
  if(VALGRIND)
    add_test(NAME limits.leak_soak
             COMMAND ${VALGRIND} -q --leak-check=full
                     --errors-for-leak-kinds=definite,indirect,possible
                     --error-exitcode=99
                     $<TARGET_FILE:raymite> --headless --frames 1000
                     ${CMAKE_CURRENT_SOURCE_DIR}/soak.bas)
    set_tests_properties(limits.leak_soak PROPERTIES TIMEOUT 300)
  endif()
endif()

# Shell tests: Ctrl-C and --timeout promptness headless (both builds: the
# 2 s limit is on the stop itself, which ASan does not slow much), capture
# files that cannot be written and no stray files (files.sh), and the same
# promptness in a real window under Xvfb (SDL and the X libraries are not
# sanitizer-clean; concurrent xvfb-run -a races for a display number, hence
# the lock the other Xvfb tests take too).
set(LIMITS_ENV "RAYMITE=$<TARGET_FILE:raymite>;EXAMPLES=${CMAKE_SOURCE_DIR}/examples;OUT=${CMAKE_CURRENT_BINARY_DIR}/out")
foreach(t interrupt files)
  add_test(NAME limits.${t} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
  set_tests_properties(limits.${t} PROPERTIES ENVIRONMENT "${LIMITS_ENV}"
                       TIMEOUT 120)
endforeach()
add_test(NAME limits.interrupt_window
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_window.sh)
set_tests_properties(limits.interrupt_window PROPERTIES
                     ENVIRONMENT "${LIMITS_ENV}" TIMEOUT 120
                     LABELS no-sanitize SKIP_RETURN_CODE 77
                     RESOURCE_LOCK xvfb)
