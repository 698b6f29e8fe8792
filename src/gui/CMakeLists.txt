# src/gui: the GUI controls (gui.h) drawn into gfx surfaces. Pure C.
add_library(raymite_gui STATIC gui.c gui_draw.c gui_slider.c gui_gauge.c gui_listbox.c gui_number.c gui_keypad.c gui_fmtbox.c)
target_include_directories(raymite_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_gui PUBLIC raymite_gfx PRIVATE raymite_warnings)
