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
raymite_gfx_test(test_robust)

# Platform tests link the platform (and giflib/libpng to decode outputs).
find_package(GIF REQUIRED)
find_package(PNG REQUIRED)
function(raymite_plat_test name)
  raymite_gfx_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE raymite_platform GIF::GIF PNG::PNG)
endfunction()
raymite_plat_test(test_keyscript)
raymite_plat_test(test_headless)
raymite_plat_test(test_pngout)

# The window under a virtual X server. SDL and the X libraries are not
# sanitizer-clean, hence the label.
find_package(SDL2 REQUIRED)
find_program(XVFB_RUN xvfb-run)
add_executable(test_sdl test_sdl.c)
target_link_libraries(test_sdl PRIVATE raymite_platform SDL2::SDL2
                      ${CMOCKA_LIB} raymite_warnings)
if(XVFB_RUN)
  # -noreset: Xvfb otherwise resets when its last client disconnects, and
  # the test's second window, opened right after the first one closed, can
  # catch the server mid-reset (about 1 run in 15) and fall back to
  # headless. RESOURCE_LOCK: two `xvfb-run -a` started together can pick
  # the same display number, and one of them fails.
  add_test(NAME gfx_test_sdl COMMAND ${XVFB_RUN} -a
           -s "-noreset -screen 0 1280x1024x24" $<TARGET_FILE:test_sdl>)
  set_tests_properties(gfx_test_sdl PROPERTIES LABELS no-sanitize
                       RESOURCE_LOCK xvfb)
endif()
