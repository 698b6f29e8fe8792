#!/bin/sh
# Copies the RAY adapter and the raymite engine into a PicoMite firmware
# checkout (see README.md): graphics/Raycaster.{c,h} and graphics/raymite/.
# Usage: port/picomite/install.sh /path/to/PicoMite
set -eu
if [ $# -ne 1 ] || [ ! -f "$1/CMakeLists.txt" ] || [ ! -d "$1/graphics" ]; then
    echo "usage: $0 FIRMWARE_DIR   (a PicoMite checkout: CMakeLists.txt, graphics/)" >&2
    exit 2
fi
fw=$1
repo=$(cd "$(dirname "$0")/../.." && pwd)
dest=$fw/graphics/raymite

cp "$repo/port/picomite/Raycaster.c" "$repo/port/picomite/Raycaster.h" "$fw/graphics/"
# a previous install's engine files may have been renamed or removed since
rm -rf "$dest/engine" "$dest/include"
mkdir -p "$dest/engine" "$dest/include/raymite"
cp "$repo/port/picomite/raymite.cmake" "$dest/"
cp "$repo/include/raymite/ray.h" "$repo/include/raymite/ray_messages.h" "$dest/include/raymite/"
cp "$repo"/src/engine/*.c "$repo"/src/engine/*.h "$dest/engine/"
# the patterns by column, generated from the same data as Turtle's rows
cmake -DIN="$repo/data/fill-patterns.txt" -DOUT_COLUMNS="$dest/engine/pattern_columns.c" \
      -P "$repo/tools/gen_patterns.cmake"

line='include(${CMAKE_CURRENT_LIST_DIR}/graphics/raymite/raymite.cmake)'
if grep -qF "$line" "$fw/CMakeLists.txt"; then
    echo "raymite installed into $fw"
else
    echo "raymite copied into $fw; now add this line to its CMakeLists.txt,"
    echo "inside if(USES_RAYCASTER), after target_sources(PicoMite PRIVATE graphics/Raycaster.c):"
    echo "    $line"
fi
