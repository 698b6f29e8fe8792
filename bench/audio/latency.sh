#!/bin/sh
# bench/audio/latency.sh RAYMITE - the time from a PLAY to the SDL audio
# device's buffer in a window run: Xvfb, SDL's dummy audio driver (which
# asks for a buffer each buffer period, as a sound card does), and
# latency_shim.c preloaded to log when each PLAY TONE released the audio
# lock and when the next callback had filled SDL's buffer with the tone.
# 40 PLAYs at offsets that drift against the 11.6 ms buffer period.
# Prints min / median / max in ms. Needs xvfb-run, cc and SDL2's headers.
set -eu
RAYMITE=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cc -O2 -shared -fPIC -o "$dir/shim.so" "$here/latency_shim.c" $(pkg-config --cflags sdl2) -ldl
cat > "$dir/lat.bas" << 'BAS'
FOR i = 1 TO 40
  PAUSE 30 + (i * 7) MOD 13
  PLAY TONE 440, 440
  PAUSE 40
  PLAY STOP
NEXT
BAS
LATENCY_LOG="$dir/log" LD_PRELOAD="$dir/shim.so" SDL_AUDIODRIVER=dummy \
    xvfb-run -a -s "-screen 0 1024x768x24" "$RAYMITE" run --window "$dir/lat.bas"
python3 - "$dir/log" << 'PY'
import sys
last_unlock, silent, lat, bufs = None, True, [], set()
for line in open(sys.argv[1]):
    f = line.split()
    if f[0] == "unlock":
        last_unlock = float(f[1])
    else:
        t, first, n = float(f[1]), int(f[2]), int(f[3])
        bufs.add(n)
        if first >= 0 and silent and last_unlock is not None:
            lat.append(t - last_unlock)
        silent = first < 0
print("all:", " ".join("%.1f" % x for x in lat))
lat.sort()
print("PLAY -> SDL buffer: %d plays, min %.2f ms, median %.2f ms, max %.2f ms (buffers of %s frames)"
      % (len(lat), lat[0], lat[len(lat) // 2], lat[-1], sorted(bufs)))
PY
