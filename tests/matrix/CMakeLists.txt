# tests/matrix: the bad-input matrix. One CTest test per table (*.tab):
# run_matrix.sh generates a program per row (gen.awk, lib.bas), runs them
# headless and asserts every outcome (check.awk); see docs/hostile-input.md.
# In the sanitizer build the rows run without LeakSanitizer: its scan at
# exit cost 60 ms a process, half of a row, and leaks are what
# limits.leak_soak and the rest of the suite check (ASan and UBSan stay on).
file(GLOB MATRIX_TABLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.tab)
foreach(tab ${MATRIX_TABLES})
  get_filename_component(name ${tab} NAME_WE)
  add_test(NAME matrix.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_matrix.sh
                   $<TARGET_FILE:raymite> ${tab} ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(matrix.${name} PROPERTIES TIMEOUT 600)
  if(RAYMITE_SANITIZE)
    set_tests_properties(matrix.${name} PROPERTIES
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endforeach()
