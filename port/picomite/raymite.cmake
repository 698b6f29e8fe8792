# The raymite engine inside the PicoMite firmware build (RP2350 targets).
# install.sh copies this file to graphics/raymite/; the firmware's
# CMakeLists.txt then needs one line, inside its if(USES_RAYCASTER) block
# after the existing target_sources(PicoMite PRIVATE graphics/Raycaster.c):
#   include(${CMAKE_CURRENT_LIST_DIR}/graphics/raymite/raymite.cmake)
# engine/ holds the engine's sources and pattern_columns.c, which install.sh
# generated from the same 32 patterns.
file(GLOB RAYMITE_ENGINE_SOURCES ${CMAKE_CURRENT_LIST_DIR}/engine/*.c)
target_sources(PicoMite PRIVATE ${RAYMITE_ENGINE_SOURCES})
# for graphics/Raycaster.c's #include "raymite/ray.h"
target_include_directories(PicoMite PRIVATE ${CMAKE_CURRENT_LIST_DIR}/include)
# ray_patterns: the engine reads the Turtle module's fill_patterns, the same
# 32 patterns, instead of carrying a second copy. -Os like the rest of the
# raycaster.
set_source_files_properties(${RAYMITE_ENGINE_SOURCES} PROPERTIES
  COMPILE_OPTIONS "-Os"
  COMPILE_DEFINITIONS "ray_patterns=fill_patterns")
