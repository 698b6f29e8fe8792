# The raymite engine inside the PicoMite firmware build (RP2350 targets).
# install.sh copies this file to graphics/raymite/; the firmware's
# CMakeLists.txt then needs one line, after the PicoMite target exists and
# next to its existing graphics/Raycaster.c entry:
#   include(${CMAKE_CURRENT_LIST_DIR}/graphics/raymite/raymite.cmake)
file(GLOB RAYMITE_ENGINE_SOURCES ${CMAKE_CURRENT_LIST_DIR}/engine/*.c)
target_sources(PicoMite PRIVATE ${RAYMITE_ENGINE_SOURCES})
# for graphics/Raycaster.c's #include "raymite/ray.h"
target_include_directories(PicoMite PRIVATE ${CMAKE_CURRENT_LIST_DIR}/include)
# ray_close: the engine's ray_close(ray_state *) would clash with the
# firmware's ray_close(void), so the engine's is renamed (Raycaster.c calls it
# ray_engine_close). ray_patterns: the engine reads the Turtle module's
# fill_patterns, the same 32 patterns, instead of carrying a second copy.
# -Os like the rest of the raycaster.
set_source_files_properties(${RAYMITE_ENGINE_SOURCES} PROPERTIES
  COMPILE_OPTIONS "-Os"
  COMPILE_DEFINITIONS "ray_close=ray_engine_close;ray_patterns=fill_patterns")
