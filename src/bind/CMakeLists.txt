# src/bind: the BASIC commands and functions of the display, sprites, keys
# and the RAY engine, registered into an interpreter VM (bind.h).
add_library(raymite_bind STATIC
  bind.c fwfmt.c cmd_graphics.c cmd_framebuffer.c cmd_sprite.c cmd_input.c cmd_ps2.c
  ray_common.c cmd_ray.c fun_ray.c cmd_play.c files.c cmd_files.c cmd_channels.c include.c
  cmd_chain.c flash.c cmd_flash.c cmd_library.c cmd_cmm2.c cmd_context.c)
# issue 14: the sprite engine's commands and SPRITE()
target_sources(raymite_bind PRIVATE fun_sprite.c sprite_image.c cmd_blit.c cmd_gamepad.c cmd_mouse.c)
# the drawing commands of issue 13 beyond cmd_graphics.c
target_sources(raymite_bind PRIVATE cmd_shapes.c cmd_image.c cmd_display.c cmd_paint.c cmd_map.c)
# issue 14's TILEMAP (tile sets from the flash slots of flash.c) and DRAW3D
target_sources(raymite_bind PRIVATE cmd_tilemap.c cmd_draw3d.c)
# issue 13: FRAME and FRAME()
target_sources(raymite_bind PRIVATE cmd_frame.c fun_frame.c cmd_framebuffer_lcd.c)
# issue 13: DEFINEFONT's fonts
target_sources(raymite_bind PRIVATE fonts.c)
target_include_directories(raymite_bind PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raymite_bind
  PUBLIC raymite_basic raymite_gfx raymite_gui raymite_platform raymite_engine raymite_audio raymite_decode
         raymite_fs
  PRIVATE m raymite_warnings)
# issue 13: the GUI controls (src/gui), CTRLVAL(, TOUCH(, CLICK(, MSGBOX(
target_sources(raymite_bind PRIVATE cmd_gui.c fun_gui.c)
