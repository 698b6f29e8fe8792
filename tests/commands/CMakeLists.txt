# tests/commands: docs/commands.md checked against the interpreter's real
# registrations (raymite --list-names) and the test files it names.
add_test(NAME commands.table
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_table.sh $<TARGET_FILE:raymite>
                 ${CMAKE_SOURCE_DIR}/docs/commands.md ${CMAKE_SOURCE_DIR})
