# src/platform: display, keyboard, clock, image files. The PNG writer is
# shared with the scene tool.
find_package(PNG REQUIRED)
add_library(raymite_png STATIC png_out.c)
target_include_directories(raymite_png PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_png PUBLIC PNG::PNG PRIVATE raymite_warnings)
