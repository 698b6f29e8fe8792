# tests/matrix: the bad-input matrix. One CTest test per table (*.tab):
# run_matrix.sh generates a program per row (gen.awk, lib.bas) and asserts
# its outcome headless; see docs/hostile-input.md.
file(GLOB MATRIX_TABLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.tab)
foreach(tab ${MATRIX_TABLES})
  get_filename_component(name ${tab} NAME_WE)
  add_test(NAME matrix.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_matrix.sh
                   $<TARGET_FILE:raymite> ${tab} ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(matrix.${name} PROPERTIES TIMEOUT 600)
endforeach()
