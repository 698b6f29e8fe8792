#!/bin/sh
# Sound in the real SDL window under Xvfb: PLAY TONE and PLAY SOUND run with
# SDL's dummy audio driver (exit 0, nothing on stderr), with an audio
# driver that does not exist (silent, still no error), and with SDL's
# "disk" driver, whose file must hold the 440 Hz tone the program played
# (so the mixer really feeds the device). Skips (77) without xvfb-run or
# python3.
. "$(dirname "$0")/lib.sh"
if [ "${1:-}" != inner ]; then
    for tool in xvfb-run python3; do
        command -v $tool > /dev/null 2>&1 || { echo "SKIP: $tool is not installed"; exit 77; }
    done
    exec xvfb-run -a -s "-noreset -screen 0 1280x1024x24" sh "$0" inner
fi
dir="$OUT/window_audio"
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1
cat > tone.bas << 'BAS'
PLAY TONE 440, 440
PAUSE 600
PLAY STOP
PLAY SOUND 1, B, S, 1000
PLAY SOUND 2, L, Q, 300, 10
PAUSE 200
PRINT "done"
BAS
for drv in dummy no_such_driver disk; do
    SDL_AUDIODRIVER=$drv SDL_DISKAUDIOFILE="$dir/disk.raw" SDL_DISKAUDIODELAY=1 \
        timeout 20 "$RAYMITE" run --window tone.bas > "$drv.out" 2> "$drv.err"
    expect "$drv: exit status" 0 "$?"
    expect "$drv: output" done "$(cat "$drv.out")"
    # (SDL's disk driver announces its file on stderr itself)
    grep -v 'disk i/o audio driver\|Writing to file' "$drv.err" > "$drv.err2"
    [ -s "$drv.err2" ] && fail "$drv: stderr: $(cat "$drv.err2")"
done
# The disk driver's file: 16-bit stereo at 44.1 kHz (what raymite asks
# for). Somewhere in it a stretch of 440 Hz at the tone's level.
python3 - "$dir/disk.raw" << 'PY' || fail "disk driver: no 440 Hz tone in the device's output"
import struct, sys
d = open(sys.argv[1], "rb").read()
n = len(d) // 4
L = struct.unpack("<%dh" % (2 * n), d[:4 * n])[0::2]
best = 0
for start in range(0, max(1, n - 8820), 2205):
    seg = L[start:start + 8820]
    if len(seg) < 8820 or max(seg) < 29000:
        continue
    ups = [i for i in range(1, len(seg)) if seg[i - 1] < 0 <= seg[i]]
    if len(ups) > 2:
        f = (len(ups) - 1) / (ups[-1] - ups[0]) * 44100
        if abs(f - 440) < 2:
            best = f
print("disk driver: 440 Hz stretch found" if best else "disk driver: %d frames, no tone" % n)
sys.exit(0 if best else 1)
PY
finish
