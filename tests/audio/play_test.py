#!/usr/bin/env python3
"""play_test.py RAYMITE OUTDIR - PLAY checked on the samples of
--record-audio. The expected figures are computed here, independently of
raymite: from the manual (frequencies, durations), from the firmware's
documented levels worked out by hand (docs/sound.md: a tone's peak is
1900 * 16 * curve(volume) / 2048, a sound's 1900 * curve(vol * 41 / 25) /
2000 * 16), and the firmware's float32 duration rule re-done in Python."""
import os
import struct
import subprocess
import sys
import wave
import math

RAYMITE, OUT = sys.argv[1], sys.argv[2]
os.makedirs(OUT, exist_ok=True)
RATE = 44100
FULL = 32767
# PLAY VOLUME's curve at the levels the tests use (the manual's logarithmic
# scale; the values are the firmware's table).
CURVE = {100: 2000, 50: 656, 41: 487, 16: 134}
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL", what)


def run(name, prog, extra=()):
    bas = os.path.join(OUT, name + ".bas")
    wav = os.path.join(OUT, name + ".wav")
    with open(bas, "w") as f:
        f.write(prog)
    if os.path.exists(wav):
        os.remove(wav)
    r = subprocess.run([RAYMITE, "--headless", "--record-audio", wav, *extra, bas],
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == 0, f"{name}: exit {r.returncode}: {r.stderr.strip()}")
    w = wave.open(wav)
    check(w.getframerate() == RATE and w.getnchannels() == 2 and w.getsampwidth() == 2,
          f"{name}: format {w.getframerate()} {w.getnchannels()} {w.getsampwidth()}")
    n = w.getnframes()
    d = struct.unpack("<%dh" % (2 * n), w.readframes(n))
    return list(d[0::2]), list(d[1::2])


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def tone_frames(hz, ms):
    """The firmware's duration: whole cycles of the left tone, in float32."""
    total = f32(f32(f32(ms) / 1000.0) * f32(RATE))
    if hz < 10:
        return int(total)
    per = f32(f32(RATE) / f32(hz))
    return int(f32(float(int(f32(total / per))) * per))


def frequency(x, lo=0, hi=None):
    """Frequency from rising zero crossings, interpolated between frames."""
    hi = len(x) if hi is None else hi
    ts = []
    for i in range(max(lo, 1), hi):
        if x[i - 1] < 0 <= x[i]:
            ts.append(i - 1 + (-x[i - 1]) / (x[i] - x[i - 1]))
    if len(ts) < 3:
        return 0.0
    return (len(ts) - 1) / (ts[-1] - ts[0]) * RATE


def level(x, lo, hi):
    return max(abs(v) for v in x[lo:hi])


def harmonic(x, hz, lo, hi):
    """Amplitude of one frequency (a single DFT bin)."""
    re = im = 0.0
    for i in range(lo, hi):
        a = 2 * math.pi * hz * i / RATE
        re += x[i] * math.cos(a)
        im += x[i] * math.sin(a)
    return 2 * math.hypot(re, im) / (hi - lo)


def nonzero(x):
    idx = [i for i, v in enumerate(x) if v != 0]
    return (idx[0], idx[-1]) if idx else (None, None)


# A tone of 440 Hz for PAUSE 1000: one second of 440 Hz on both sides.
L, R = run("tone_440", "PLAY TONE 440, 440\nPAUSE 1000\n")
check(abs(len(L) - RATE) <= 1, f"tone_440: {len(L)} frames, expected {RATE}")
f = frequency(L)
check(abs(f - 440) / 440 < 0.005, f"tone_440: {f:.3f} Hz")
print(f"tone 440 Hz measured {f:.4f} Hz (error {abs(f - 440) / 440 * 100:.4f} %)")
peak = 1900 * 16 * CURVE[100] // 2048
check(level(L, 0, len(L)) == peak, f"tone_440: peak {level(L, 0, len(L))}, expected {peak}")
check(peak >= FULL / 4, "tone_440: level below a quarter of full scale")
check(L == R, "tone_440: left and right differ")

# Duration: 250 ms of 1000 Hz, then silence.
L, R = run("tone_dur", "PLAY TONE 1000, 1000, 250\nPAUSE 500\n")
first, last = nonzero(L)
want = tone_frames(1000, 250)
played = last + 1  # frame 0 is the sine's zero
check(abs(played - want) <= 1, f"tone_dur: {played} frames, expected {want}")
check(abs(played - RATE * 0.25) <= RATE / 1000, f"tone_dur: {played} frames is not 250 ms +- 1 ms")
check(all(v == 0 for v in L[want:]), "tone_dur: not silent after the duration")

# An odd frequency: the duration is whole cycles.
L, R = run("tone_dur_odd", "PLAY TONE 300, 300, 100\nPAUSE 200\n")
first, last = nonzero(L)
want = tone_frames(300, 100)
check(abs(last + 1 - want) <= 1, f"tone_dur_odd: {last + 1} frames, expected {want}")

# Left and right separate.
L, R = run("tone_lr", "PLAY TONE 440, 880\nPAUSE 500\n")
fl, fr = frequency(L), frequency(R)
check(abs(fl - 440) / 440 < 0.005 and abs(fr - 880) / 880 < 0.005,
      f"tone_lr: {fl:.2f} / {fr:.2f} Hz")

# PLAY VOLUME 50: the curve's level once the ramp has arrived; 0 silences.
L, R = run("tone_volume", "PLAY VOLUME 50, 0\nPLAY TONE 440, 440\nPAUSE 1000\n")
want = 1900 * 16 * CURVE[50] // 2048
got = level(L, RATE // 2, RATE)
check(got == want, f"tone_volume: left peak {got}, expected {want}")
check(level(R, 2000, RATE) == 0, "tone_volume: right not silent at volume 0")
# the ramp: one step every 11 frames, from 100 down to 50 in 550 frames
check(level(L, 0, 100) > want, "tone_volume: no ramp from the old volume")

# PLAY STOP: silence from the stop on.
L, R = run("tone_stop", "PLAY TONE 440, 440\nPAUSE 200\nPLAY STOP\nPAUSE 300\n")
cut = int(0.2 * RATE) + 2
check(all(v == 0 for v in L[cut:]) and level(L, 0, cut - 10) > 0, "tone_stop: not silent after PLAY STOP")

# PLAY PAUSE / RESUME: a gap, the tone's duration unchanged.
L, R = run("tone_pause", "PLAY TONE 500, 500, 400\nPAUSE 100\nPLAY PAUSE\nPAUSE 200\n"
           "PLAY RESUME\nPAUSE 600\n")
gap = L[int(0.1 * RATE) + 2:int(0.3 * RATE) - 2]
check(all(v == 0 for v in gap), "tone_pause: not silent while paused")
first, last = nonzero(L)
check(abs((last + 1) - (tone_frames(500, 400) + int(0.2 * RATE))) <= 2,
      f"tone_pause: ends at {last + 1}")

# PLAY SOUND: a sine at volume 25 (41 on the curve).
L, R = run("sound_sine", "PLAY SOUND 1, B, S, 1000\nPAUSE 1000\n")
want = 1900 * CURVE[41] // 2000 * 16
got = level(L, RATE // 2, RATE)
check(got == want, f"sound_sine: peak {got}, expected {want}")
f = frequency(L, RATE // 2)
check(abs(f - 1000) / 1000 < 0.005, f"sound_sine: {f:.2f} Hz")

# Square vs sine by harmonic content (odd harmonics of a square: 1/3).
L, _ = run("sound_square", "PLAY SOUND 1, L, Q, 500\nPAUSE 500\n")
h1, h3 = harmonic(L, 500, 4410, 4410 + 8820), harmonic(L, 1500, 4410, 4410 + 8820)
check(0.25 < h3 / h1 < 0.42, f"sound_square: 3rd/1st harmonic {h3 / h1:.3f}")
Ls, Rs = run("sound_sine2", "PLAY SOUND 1, L, S, 500\nPAUSE 500\n")
h1, h3 = harmonic(Ls, 500, 4410, 4410 + 8820), harmonic(Ls, 1500, 4410, 4410 + 8820)
check(h3 / h1 < 0.01, f"sound_sine2: 3rd/1st harmonic {h3 / h1:.4f}")
check(all(v == 0 for v in Rs), "sound_sine2: the right side is not silent (L only)")

# A sound's own volume: 10 of 25 -> 16 on the curve.
L, _ = run("sound_volume", "PLAY SOUND 2, B, S, 440, 10\nPAUSE 500\n")
want = 1900 * CURVE[16] // 2000 * 16
got = level(L, RATE // 4, RATE // 2)
check(got == want, f"sound_volume: peak {got}, expected {want}")

# Four sounds mixed: the sum of four, no clipping.
L, R = run("sound_four", "PLAY SOUND 1, B, Q, 100\nPLAY SOUND 2, B, Q, 100\n"
           "PLAY SOUND 3, B, Q, 100\nPLAY SOUND 4, B, Q, 100\nPAUSE 500\n")
want = 4 * (1900 * CURVE[41] // 2000) * 16
got = level(L, RATE // 4, RATE // 2)
check(got == want and got < FULL, f"sound_four: peak {got}, expected {want}")

# Type O turns one sound off.
L, _ = run("sound_off", "PLAY SOUND 1, B, S, 440\nPAUSE 100\nPLAY SOUND 1, B, O\nPAUSE 200\n")
check(all(v == 0 for v in L[int(0.1 * RATE) + 2:]), "sound_off: not silent after type O")

# Noise is deterministic: the same program gives the same samples.
prog = "PLAY SOUND 1, B, N, 5\nPLAY SOUND 2, L, P, 200\nPAUSE 300\n"
a = run("noise_a", prog)
b = run("noise_b", prog)
check(a == b and level(a[0], 0, len(a[0])) > 0, "noise: two runs differ or are silent")

# --record and --record-audio together stay in step: the WAV lasts as long
# as the run's virtual time.
L, _ = run("with_gif", "FOR i = 1 TO 30\n  FRAMEBUFFER WAIT\nNEXT\n",
           ("--record", os.path.join(OUT, "with_gif.gif")))
check(abs(len(L) - RATE * 30 / 60) <= 2, f"with_gif: {len(L)} frames for 30 ticks")

# A path the capture rules refuse: a directory.
r = subprocess.run([RAYMITE, "--headless", "--record-audio", OUT, os.path.join(OUT, "tone_440.bas")],
                   capture_output=True, text=True)
check(r.returncode == 2 and "it is a directory" in r.stderr, f"dir: {r.returncode} {r.stderr}")

sys.exit(1 if failures else 0)
