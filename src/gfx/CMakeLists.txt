# src/gfx: 4bpp/1bpp surfaces, framebuffers, drawing, fonts, console and
# sprite buffers. Pure C (libm only); no SDL, libpng or giflib.
add_library(raymite_gfx STATIC
  colour.c modes.c surface.c display.c draw.c fw_line.c circle.c fwmath.c shapes.c text.c
  console.c font_data.c
  sprite.c sprite_engine.c spr_parse.c spr_file.c blit.c)
# issue 13's shapes and MODE 1 tiles, off the shared list
target_sources(raymite_gfx PRIVATE arc.c tiles.c bmp_save.c bmp_load.c bmp_rle.c)
# FILL, LINE AA, BEZIER, MANDELBROT (gfx_paint.h)
target_sources(raymite_gfx PRIVATE fill.c curves.c mandel.c)
# issue 14's TILEMAP and DRAW3D engines
target_sources(raymite_gfx PRIVATE tilemap.c draw3d.c blit_mem.c)
# issue 13: FRAME's character cells
target_sources(raymite_gfx PRIVATE frame.c fb_lcd.c)
# issue 13: TRIANGLE SAVE / RESTORE
target_sources(raymite_gfx PRIVATE tri_save.c dither.c)
target_include_directories(raymite_gfx PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                              ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
target_link_libraries(raymite_gfx PUBLIC m PRIVATE raymite_warnings)
