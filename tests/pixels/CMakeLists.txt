# tests/pixels: drawing commands run through raymite and compared pixel for
# pixel with fwdraw.py, an independent model of the firmware's drawing
# (see README.md here). One test per command family.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(fam line circle box shapes text paint)
    add_test(NAME pixels.${fam}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pixels.py
                     $<TARGET_FILE:raymite> ${fam})
    set_tests_properties(pixels.${fam} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
# SAVE IMAGE byte for byte against save_image.py's model of the firmware's BMP
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.save_image
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/save_image.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.save_image PROPERTIES TIMEOUT 120)
endif()
# LOAD BMP pixel for pixel against load_bmp.py's BMP files and model
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.load_bmp
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/load_bmp.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.load_bmp PROPERTIES TIMEOUT 120)
endif()
# the editions' display modes, sizes, colour formats and errors (editions.py)
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.editions
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/editions.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.editions PROPERTIES TIMEOUT 300)
endif()
# TILEMAP (and FLASH LOAD IMAGE's slots) against tilemap.py's per-pixel model,
# its functions against hand-worked values, its error texts
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.tilemap
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tilemap.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.tilemap PROPERTIES TIMEOUT 120)
endif()
# DRAW3D against draw3d.py's model of the manual's camera and painter's order
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.draw3d
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/draw3d.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.draw3d PROPERTIES TIMEOUT 120)
endif()
# LOAD PNG pixel for pixel against load_png.py's files and model
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.load_png
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/load_png.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.load_png PROPERTIES TIMEOUT 120)
endif()
# FRAME's cells, serial stream, FRAME() values and screen against frame.py's
# model of FRAME_User_Manual.md
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.frame
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/frame.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.frame PROPERTIES TIMEOUT 120)
endif()
# SPRITE LOADPNG: the buffer's bytes (through SPRITE(A)) and the shown
# pixels against sprite_loadpng.py's model of the firmware's loader
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.sprite_loadpng
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sprite_loadpng.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.sprite_loadpng PROPERTIES TIMEOUT 120)
endif()
# BLIT MEMORY / COMPRESSED / FLASH against blit_mem.py's per-pixel model of
# the manual's formats, and their error texts
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.blit_mem
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/blit_mem.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.blit_mem PROPERTIES TIMEOUT 120)
endif()
# LOAD JPG pixel for pixel against load_jpg.py's encoder and model
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.load_jpg
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/load_jpg.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.load_jpg PROPERTIES TIMEOUT 120)
endif()
# FRAMEBUFFER on the LCD editions (COPY, MERGE, R, SYNC) against fb_lcd.py's
# model of the manual's non-VGA entry
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.fb_lcd
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fb_lcd.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.fb_lcd PROPERTIES TIMEOUT 120)
endif()
# SPRITE SHOW / MOVE / HIDE at even and odd x, all flips, edges, against
# sprite_paths.py's model (the engine's byte-wide paths and the general one)
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.sprite_paths
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sprite_paths.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.sprite_paths PROPERTIES TIMEOUT 120)
endif()
# the GUI controls against gui.py's model of the firmware's control shapes
if(Python3_Interpreter_FOUND)
  add_test(NAME pixels.gui
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gui.py
                   $<TARGET_FILE:raymite>)
  set_tests_properties(pixels.gui PROPERTIES TIMEOUT 120)
endif()
