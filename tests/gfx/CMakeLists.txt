# tests/gfx: cmocka tests of src/gfx and src/platform.
find_library(CMOCKA_LIB cmocka REQUIRED)
function(raymite_gfx_test name)
  add_executable(${name} ${name}.c ${ARGN})
  target_link_libraries(${name} PRIVATE raymite_gfx ${CMOCKA_LIB}
                        raymite_warnings)
  add_test(NAME gfx_${name} COMMAND ${name})
endfunction()

raymite_gfx_test(test_colour)
raymite_gfx_test(test_display)
raymite_gfx_test(test_draw)
raymite_gfx_test(test_text)
raymite_gfx_test(test_sprite)

# Platform tests link the platform (and giflib/libpng to decode outputs).
find_package(GIF REQUIRED)
find_package(PNG REQUIRED)
function(raymite_plat_test name)
  raymite_gfx_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE raymite_platform GIF::GIF PNG::PNG)
endfunction()
raymite_plat_test(test_keyscript)
raymite_plat_test(test_headless)
