# tests/basic: one CTest test per NAME.bas (expected output beside it, see
# run_bas_test.sh), the CLI checks, and cmocka unit tests of the number
# formatter and the extension API.
file(GLOB BAS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.bas)
foreach(bas ${BAS_TESTS})
  get_filename_component(name ${bas} NAME_WE)
  add_test(NAME basic.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_bas_test.sh
                   $<TARGET_FILE:raymite> ${bas} ${CMAKE_CURRENT_BINARY_DIR}/out)
endforeach()

add_test(NAME basic.cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
                                 $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)

find_library(CMOCKA_LIB cmocka REQUIRED)
foreach(t test_format test_ext)
  add_executable(basic_${t} ${t}.c)
  target_include_directories(basic_${t} PRIVATE ${CMAKE_SOURCE_DIR}/src/basic)
  target_link_libraries(basic_${t} PRIVATE raymite_basic ${CMOCKA_LIB} raymite_warnings)
  add_test(NAME basic.${t} COMMAND basic_${t})
endforeach()
