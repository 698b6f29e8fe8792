# tests/bind: one BASIC program per RAY command and function, per graphics,
# framebuffer, sprite and input command, and per error message, with its
# expected output (NAME.expected, NAME.err, NAME.args), run headless by
# tests/basic's runner; and cmocka tests of the binding API.
file(GLOB BIND_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.bas)
foreach(bas ${BIND_TESTS})
  get_filename_component(name ${bas} NAME_WE)
  add_test(NAME bind.${name}
           COMMAND sh ${CMAKE_SOURCE_DIR}/tests/basic/run_bas_test.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/headless.sh ${bas}
                   ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(bind.${name} PROPERTIES
                       ENVIRONMENT "RAYMITE=$<TARGET_FILE:raymite>")
endforeach()

find_library(CMOCKA_LIB cmocka REQUIRED)
add_executable(bind_test_api test_api.c)
target_link_libraries(bind_test_api PRIVATE raymite_bind ${CMOCKA_LIB} raymite_warnings)
add_test(NAME bind.test_api COMMAND bind_test_api)
