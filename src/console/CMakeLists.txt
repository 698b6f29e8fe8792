# src/console: the prompt - immediate mode, the program in memory and the
# commands that work on it, the terminal's line editor.
add_library(raymite_console STATIC console.c program.c lineedit.c files.c keywords.c editor.c edscreen.c colour.c listcmd.c vars.c help.c state.c options.c flashmem.c fm.c beautify.c calc.c)
target_include_directories(raymite_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_SOURCE_DIR}/src/cli)
target_link_libraries(raymite_console PUBLIC raymite_bind raymite_basic PRIVATE raymite_warnings)
