#!/bin/sh
# build-firmware.sh — builds the real PicoMite firmware twice, as it is and
# with raymite's drop-in installed (install.sh + the one CMake line of
# README.md), and reports the compiler diagnostics of raymite's files and
# the size difference. Works on copies: the firmware checkout is never
# changed. Downloads nothing.
#
#   port/picomite/build-firmware.sh [-j N] [-w WORKDIR] [-c VARIANT]
#       FIRMWARE_DIR [PICO_SDK_DIR [TINYUSB_DIR]]
#
# PICO_SDK_DIR defaults to $PICO_SDK_PATH, TINYUSB_DIR to $PICO_TINYUSB_PATH
# and then to PICO_SDK_DIR/lib/tinyusb. VARIANT is the firmware's COMPILE
# (default VGARP2350), WORKDIR defaults to ${TMPDIR:-/tmp}/raymite-firmware.
# Exit status: 0 built both (diagnostics, if any, are printed), 1 a build
# failed, 2 something is missing or wrong with the arguments.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
jobs=2
work="${TMPDIR:-/tmp}/raymite-firmware"
variant=VGARP2350

usage() {
    sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2
}

while getopts j:w:c:h opt; do
    case $opt in
    j) jobs=$OPTARG ;;
    w) work=$OPTARG ;;
    c) variant=$OPTARG ;;
    *) usage ;;
    esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] && [ $# -le 3 ] || usage

firmware=$1
sdk=${2:-${PICO_SDK_PATH:-}}
tinyusb=${3:-${PICO_TINYUSB_PATH:-}}
[ -n "$tinyusb" ] || tinyusb="$sdk/lib/tinyusb"

missing=0
need() { # need WHAT HINT: report a missing prerequisite
    echo "build-firmware: missing: $1${2:+ ($2)}" >&2
    missing=1
}

# ---- tools -------------------------------------------------------------------
command -v arm-none-eabi-gcc >/dev/null 2>&1 ||
    need "arm-none-eabi-gcc" "Debian: gcc-arm-none-eabi"
command -v arm-none-eabi-size >/dev/null 2>&1 ||
    need "arm-none-eabi-size" "Debian: binutils-arm-none-eabi"
if command -v arm-none-eabi-gcc >/dev/null 2>&1; then
    libc=$(arm-none-eabi-gcc -mcpu=cortex-m33 -mthumb -print-file-name=libc.a)
    [ -f "$libc" ] || need "newlib for arm-none-eabi (libc.a)" "Debian: libnewlib-arm-none-eabi"
    if command -v arm-none-eabi-g++ >/dev/null 2>&1; then
        libstdcxx=$(arm-none-eabi-g++ -mcpu=cortex-m33 -mthumb -print-file-name=libstdc++.a)
        [ -f "$libstdcxx" ] ||
            need "libstdc++ for arm-none-eabi" "Debian: libstdc++-arm-none-eabi-newlib"
    else
        need "arm-none-eabi-g++" "Debian: gcc-arm-none-eabi"
    fi
fi
command -v cmake >/dev/null 2>&1 || need "cmake (3.13 or later)" "Debian: cmake"
if command -v ninja >/dev/null 2>&1; then
    generator=Ninja
elif command -v make >/dev/null 2>&1; then
    generator="Unix Makefiles"
else
    need "ninja or make" "Debian: ninja-build or make"
fi
command -v c++ >/dev/null 2>&1 ||
    need "a host C++ compiler, for the SDK's pioasm" "Debian: g++"
command -v python3 >/dev/null 2>&1 || need "python3 (the Pico SDK's build scripts)" "Debian: python3"

# ---- sources -----------------------------------------------------------------
if [ ! -f "$firmware/CMakeLists.txt" ] || [ ! -f "$firmware/AllCommands.h" ]; then
    need "a PicoMite firmware checkout at '$firmware'" "CMakeLists.txt and AllCommands.h"
elif ! grep -q 'target_sources(PicoMite PRIVATE graphics/Raycaster.c)' "$firmware/CMakeLists.txt"; then
    need "the firmware's 'target_sources(PicoMite PRIVATE graphics/Raycaster.c)' line" \
        "a firmware without the raycaster (before 6.03?)"
fi
if [ -z "$sdk" ]; then
    need "the Pico SDK" "give PICO_SDK_DIR or set PICO_SDK_PATH"
elif [ ! -f "$sdk/pico_sdk_init.cmake" ]; then
    need "the Pico SDK at '$sdk'" "no pico_sdk_init.cmake"
fi
[ -f "$tinyusb/src/tusb.h" ] ||
    need "TinyUSB at '$tinyusb'" "give TINYUSB_DIR, set PICO_TINYUSB_PATH, or fill the SDK's lib/tinyusb submodule"
[ $missing -eq 0 ] || exit 2

firmware=$(cd "$firmware" && pwd)
sdk=$(cd "$sdk" && pwd)
tinyusb=$(cd "$tinyusb" && pwd)
mkdir -p "$work"
work=$(cd "$work" && pwd)
case "$work/" in
"$firmware"/*) echo "build-firmware: WORKDIR must not be inside the firmware checkout" >&2; exit 2 ;;
esac

version_of() { # the first match of a sed expression in a file, or "?"
    v=$(sed -n "$2" "$1" 2>/dev/null | head -1)
    echo "${v:-?}"
}
sdk_version=$(
    a=$(sed -n 's/^[[:space:]]*set(PICO_SDK_VERSION_MAJOR \([0-9]*\)).*/\1/p' "$sdk/pico_sdk_version.cmake")
    b=$(sed -n 's/^[[:space:]]*set(PICO_SDK_VERSION_MINOR \([0-9]*\)).*/\1/p' "$sdk/pico_sdk_version.cmake")
    c=$(sed -n 's/^[[:space:]]*set(PICO_SDK_VERSION_REVISION \([0-9]*\)).*/\1/p' "$sdk/pico_sdk_version.cmake")
    echo "$a.$b.$c")
tusb_version=$(
    a=$(sed -n 's/^#define TUSB_VERSION_MAJOR *\([0-9]*\).*/\1/p' "$tinyusb/src/tusb_option.h")
    b=$(sed -n 's/^#define TUSB_VERSION_MINOR *\([0-9]*\).*/\1/p' "$tinyusb/src/tusb_option.h")
    c=$(sed -n 's/^#define TUSB_VERSION_REVISION *\([0-9]*\).*/\1/p' "$tinyusb/src/tusb_option.h")
    echo "$a.$b.$c")
fw_version=$(version_of "$firmware/Version.h" 's/^#define VERSION *"\([^"]*\)".*/\1/p')

echo "build-firmware: firmware $firmware (VERSION $fw_version), variant $variant"
echo "build-firmware: Pico SDK $sdk ($sdk_version), TinyUSB $tinyusb ($tusb_version)"
echo "build-firmware: $(arm-none-eabi-gcc --version | head -1)"
echo "build-firmware: work directory $work"

# ---- the two trees -------------------------------------------------------------
# A copy of the firmware without its VCS data and build directories.
copy_tree() {
    rm -rf "$2"
    mkdir -p "$2"
    (cd "$1" && tar -cf - --exclude=./.git --exclude='./build*' .) | (cd "$2" && tar -xf -)
}

# The one edit a Linux build needs, made in both copies alike: the
# firmware's PRE_LINK step (cmake/relocate_gpio_irq_to_ram.cmake) looks for
# the SDK's gpio object under its Windows name (gpio.c.obj) and stops the
# build when it finds none; on Linux the object is gpio.c.o.
linux_fix() {
    f="$1/cmake/relocate_gpio_irq_to_ram.cmake"
    [ -f "$f" ] || return 0
    if grep -q 'gpio\\\\.c\\\\.obj\$' "$f"; then
        sed -i -e 's|"${OBJ_ROOT}/\*\.obj"|"${OBJ_ROOT}/*.o*"|' \
            -e 's|gpio\\\\\.c\\\\\.obj\$|gpio\\\\.c\\\\.o(bj)?$|' "$f"
        grep -q 'gpio\\\\.c\\\\.o(bj)?\$' "$f" || {
            echo "build-firmware: could not adapt $f to Linux object names" >&2
            exit 2
        }
        echo "build-firmware: $(basename "$1"): cmake/relocate_gpio_irq_to_ram.cmake made to accept .o objects (Linux)"
    fi
}

copy_tree "$firmware" "$work/original"
copy_tree "$firmware" "$work/raymite"
linux_fix "$work/original"
linux_fix "$work/raymite"

# The drop-in, exactly as README.md says: install.sh, then the include line
# inside if(USES_RAYCASTER), after the firmware's own Raycaster.c line.
sh "$here/install.sh" "$work/raymite" >"$work/install.log" 2>&1 || {
    cat "$work/install.log" >&2
    echo "build-firmware: install.sh failed" >&2
    exit 1
}
line='target_sources(PicoMite PRIVATE graphics/Raycaster.c)'
count=$(grep -c "^[[:space:]]*target_sources(PicoMite PRIVATE graphics/Raycaster.c)" "$work/raymite/CMakeLists.txt" || true)
if [ "$count" != 1 ]; then
    echo "build-firmware: expected one '$line' in the firmware's CMakeLists.txt, found $count" >&2
    exit 2
fi
awk -v line="$line" '
    { print }
    index($0, line) { match($0, /^[[:space:]]*/)
                      print substr($0, 1, RLENGTH) "include(${CMAKE_CURRENT_LIST_DIR}/graphics/raymite/raymite.cmake)" }
' "$work/raymite/CMakeLists.txt" >"$work/CMakeLists.txt.new"
mv "$work/CMakeLists.txt.new" "$work/raymite/CMakeLists.txt"

# ---- build ---------------------------------------------------------------------
build() { # build NAME: configure and build $work/NAME, log in $work/NAME.log
    tree="$work/$1"
    log="$work/$1.log"
    echo "build-firmware: building $1 (log: $log) ..."
    if ! cmake -S "$tree" -B "$tree/build" -G "$generator" \
            -DCOMPILE="$variant" -DPICO_SDK_PATH="$sdk" -DPICO_TINYUSB_PATH="$tinyusb" \
            -DPICO_NO_PICOTOOL=1 -DFETCHCONTENT_FULLY_DISCONNECTED=ON \
            >"$log" 2>&1 ||
       ! cmake --build "$tree/build" -j "$jobs" >>"$log" 2>&1; then
        tail -40 "$log" >&2
        echo "build-firmware: the $1 build failed" >&2
        return 1
    fi
}

status=0
build original || status=1
build raymite || status=1

# ---- report --------------------------------------------------------------------
echo
echo "== compiler diagnostics from raymite's files (graphics/Raycaster.[ch], graphics/raymite/)"
if grep -E '(graphics/Raycaster\.[ch]|graphics/raymite/)[^ ]*:[0-9]+(:[0-9]+)?: (warning|error|note)' \
        "$work/raymite.log" >"$work/raymite-diagnostics.txt"; then
    cat "$work/raymite-diagnostics.txt"
else
    echo "none"
fi

if [ $status -ne 0 ]; then
    exit 1
fi

elf_o="$work/original/build/PicoMite.elf"
elf_r="$work/raymite/build/PicoMite.elf"
echo
echo "== sizes (arm-none-eabi-size, bytes)"
arm-none-eabi-size "$elf_o" "$elf_r" | sed "s|$work/||"
arm-none-eabi-size "$elf_o" "$elf_r" | awk 'NR == 2 { t = $1; d = $2; b = $3 }
    NR == 3 { printf "difference: text %+d, data %+d, bss %+d\n", $1 - t, $2 - d, $3 - b }'

echo
echo "== raymite's objects in the drop-in build (text data bss)"
find "$work/raymite/build" -name '*.o' \( -path '*graphics/Raycaster.c.o' -o -path '*graphics/raymite/*' \) |
    sort | xargs arm-none-eabi-size | awk 'NR == 1 { next }
    { n = split($6, p, "/"); printf "%8d %6d %6d  %s\n", $1, $2, $3, p[n]; t += $1 }
    END { printf "%8d total text\n", t }'
