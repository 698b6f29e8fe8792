# tests/console: the prompt. NAME.in piped into raymite with no program,
# stdout compared with NAME.expected (run_session.sh); the terminal driven
# through tmux (tty.sh).
file(GLOB SESSIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.in)
foreach(in ${SESSIONS})
  get_filename_component(name ${in} NAME_WE)
  add_test(NAME console.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_session.sh
                   $<TARGET_FILE:raymite> ${in} ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(console.${name} PROPERTIES TIMEOUT 60)
endforeach()

add_test(NAME console.tty COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tty.sh
                                  $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.tty PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)

add_test(NAME console.edit COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/edit.sh
                                   $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.edit PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77)

add_test(NAME console.hostile COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/hostile.sh
                                      $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.hostile PROPERTIES TIMEOUT 120)

add_test(NAME console.colour COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/colour.sh
                                     $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.colour PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)

add_test(NAME console.listnames COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/listnames.sh
                                        $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.listnames PROPERTIES TIMEOUT 60)

add_test(NAME console.fkeys COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fkeys.sh
                                    $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.fkeys PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77)

add_test(NAME console.continue_tty COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/continue_tty.sh
                                           $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.continue_tty PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)

add_test(NAME console.fm COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fm.sh
                                 $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.fm PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77)

add_test(NAME console.edit_keys COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/edit_keys.sh
                                        $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.edit_keys PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77)

add_test(NAME console.autorun COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/autorun.sh
                                      $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.autorun PROPERTIES TIMEOUT 60)

add_test(NAME console.noecho COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/noecho.sh
                                     $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.noecho PROPERTIES TIMEOUT 60)

add_test(NAME console.edit_scroll COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/edit_scroll.sh
                                          $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.edit_scroll PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77)

add_test(NAME console.ray_cycle COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/ray_cycle.sh
                                        $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.ray_cycle PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77)

add_test(NAME console.edit_file COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/edit_file.sh
                                        $<TARGET_FILE:raymite> ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(console.edit_file PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77)
