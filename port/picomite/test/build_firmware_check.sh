#!/bin/sh
# build-firmware.sh says what is missing and stops (exit 2) before it builds
# anything: no arguments, no firmware checkout, a firmware without the
# raycaster line, no SDK, no TinyUSB, no cross compiler. The real build is
# run by hand (README.md); this only checks the refusals.
# Usage: build_firmware_check.sh REPO WORKDIR
set -u
repo=$1
work=$2
script="$repo/port/picomite/build-firmware.sh"
fails=0
rm -rf "$work"
mkdir -p "$work/fw/graphics" "$work/sdk" "$work/tusb/src" "$work/bin"

check() { # check NAME EXPECTED-TEXT COMMAND...: exit 2 and the text on stderr
    name=$1 want=$2
    shift 2
    "$@" >"$work/out" 2>"$work/err"
    rc=$?
    if [ $rc -ne 2 ]; then
        echo "FAIL: $name: exit status $rc, expected 2"; fails=$((fails + 1))
    fi
    if ! grep -qF -- "$want" "$work/err"; then
        echo "FAIL: $name: stderr lacks '$want':"; sed 's/^/    /' "$work/err"; fails=$((fails + 1))
    fi
    if [ -e "$work/fw/build" ] || [ -e "$work/w/original" ]; then
        echo "FAIL: $name: something was built or copied"; fails=$((fails + 1))
    fi
}

check "no arguments" "FIRMWARE_DIR" sh "$script"
check "no firmware" "missing: a PicoMite firmware checkout at '$work/none'" \
    env -u PICO_SDK_PATH -u PICO_TINYUSB_PATH sh "$script" -w "$work/w" "$work/none" "$work/sdk" "$work/tusb"
echo 'project(PicoMite C)' >"$work/fw/CMakeLists.txt"
: >"$work/fw/AllCommands.h"
check "no raycaster line" "missing: the firmware's 'target_sources(PicoMite PRIVATE graphics/Raycaster.c)' line" \
    sh "$script" -w "$work/w" "$work/fw" "$work/sdk" "$work/tusb"
echo 'target_sources(PicoMite PRIVATE graphics/Raycaster.c)' >>"$work/fw/CMakeLists.txt"
check "no SDK given" "missing: the Pico SDK (give PICO_SDK_DIR or set PICO_SDK_PATH)" \
    env -u PICO_SDK_PATH -u PICO_TINYUSB_PATH sh "$script" -w "$work/w" "$work/fw"
check "not an SDK" "missing: the Pico SDK at '$work/sdk' (no pico_sdk_init.cmake)" \
    sh "$script" -w "$work/w" "$work/fw" "$work/sdk" "$work/tusb"
: >"$work/sdk/pico_sdk_init.cmake"
check "no TinyUSB" "missing: TinyUSB at '$work/sdk/lib/tinyusb'" \
    env -u PICO_TINYUSB_PATH sh "$script" -w "$work/w" "$work/fw" "$work/sdk"
# a PATH with the shell tools but no arm-none-eabi-gcc
for t in sh sed grep awk tar cat mkdir rm dirname head env cmake; do
    p=$(command -v "$t") && ln -sf "$p" "$work/bin/$t"
done
: >"$work/tusb/src/tusb.h"
check "no cross compiler" "missing: arm-none-eabi-gcc (Debian: gcc-arm-none-eabi)" \
    env PATH="$work/bin" sh "$script" -w "$work/w" "$work/fw" "$work/sdk" "$work/tusb"

if [ $fails -ne 0 ]; then
    echo "$fails check(s) failed"
    exit 1
fi
echo "build-firmware refusals ok"
