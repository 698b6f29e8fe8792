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
