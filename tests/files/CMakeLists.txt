# tests/files: one BASIC program per file command, error and escape
# attempt, run on fresh temporary drive folders by run_files_test.sh, which
# also checks that a folder beside the drives is left alone.
file(GLOB FILES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.bas)
foreach(bas ${FILES_TESTS})
  get_filename_component(name ${bas} NAME_WE)
  add_test(NAME files.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_files_test.sh
                   $<TARGET_FILE:raymite> ${bas} ${CMAKE_CURRENT_BINARY_DIR}/out)
endforeach()

add_test(NAME files.ctrl_c COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/ctrl_c.sh)
set_tests_properties(files.ctrl_c PROPERTIES ENVIRONMENT
  "RAYMITE=$<TARGET_FILE:raymite>;OUT=${CMAKE_CURRENT_BINARY_DIR}/out")

add_test(NAME files.prog_in_drive COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/prog_in_drive.sh)
set_tests_properties(files.prog_in_drive PROPERTIES ENVIRONMENT
  "RAYMITE=$<TARGET_FILE:raymite>;OUT=${CMAKE_CURRENT_BINARY_DIR}/out")

add_test(NAME files.highscore COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/highscore.sh)
set_tests_properties(files.highscore PROPERTIES ENVIRONMENT
  "RAYMITE=$<TARGET_FILE:raymite>;OUT=${CMAKE_CURRENT_BINARY_DIR}/out;EXAMPLES=${CMAKE_SOURCE_DIR}/examples")
