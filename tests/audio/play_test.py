#!/usr/bin/env python3
"""play_test.py RAYMITE OUTDIR FIXTURES - PLAY checked on the samples of
--record-audio. The expected figures are computed here, independently of
raymite: from the manual (frequencies, durations), from the firmware's
documented levels worked out by hand (docs/sound.md: a tone's peak is
1900 * 16 * curve(volume) / 2048, a sound's 1900 * curve(vol * 41 / 25) /
2000 * 16), and the firmware's float32 duration rule re-done in Python.
FIXTURES (make_fixtures.c) writes a FLAC and an MP3 with libsndfile's
encoders, a MOD, and libxmp's own render of that MOD's first second.
Files play through PLAY VOLUME 100, which scales a sample s to
trunc(s * 2000 / 2048), as the device's I2S output does."""
import os
import struct
import subprocess
import sys
import wave
import math

RAYMITE, OUT, FIXTURES = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(OUT, exist_ok=True)
subprocess.run([FIXTURES, OUT], check=True, stdout=subprocess.DEVNULL)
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

def vol100(v):
    return int(v * 2000 / 2048)  # C's truncation toward zero


def pattern(i, side):
    return (i * 37) % 60000 - 30000 if side == 0 else -((i * 53) % 60000 - 30000)


def write_wav(name, rate, frames):
    w = wave.open(os.path.join(OUT, name), "wb")
    w.setnchannels(len(frames[0]))
    w.setsampwidth(2)
    w.setframerate(rate)
    w.writeframes(b"".join(struct.pack("<h", v) for f in frames for v in f))
    w.close()


# PLAY WAV at 44.1 kHz: frame for frame, bit-exact after the volume.
write_wav("st44.wav", RATE, [(pattern(i, 0), pattern(i, 1)) for i in range(RATE // 2)])
L, R = run("wav_exact", 'PLAY WAV "st44"\nPAUSE 600\n')
bad = [i for i in range(RATE // 2) if L[i] != vol100(pattern(i, 0)) or R[i] != vol100(pattern(i, 1))]
check(not bad, f"wav_exact: {len(bad)} frames differ, first {bad[:3]}")
check(all(v == 0 for v in L[RATE // 2:]), "wav_exact: not silent after the end")

# The same samples as FLAC (written by libsndfile's encoder).
L, R = run("flac_exact", 'PLAY FLAC "st44.flac"\nPAUSE 600\n')
bad = [i for i in range(RATE // 2) if L[i] != vol100(pattern(i, 0)) or R[i] != vol100(pattern(i, 1))]
check(not bad, f"flac_exact: {len(bad)} frames differ")

# A folder on B: plays its WAVs in turn, in name order, each at its rate;
# PLAY NEXT moves on at once.
os.makedirs(os.path.join(OUT, "album"), exist_ok=True)
write_wav("album/1.wav", RATE, [(pattern(i, 0), pattern(i, 1)) for i in range(4410)])
write_wav("album/2.wav", 22050, [(1000 + i,) for i in range(2205)])
write_wav("album/3.txt", RATE, [(5, 5)] * 100)  # not a .wav: not played
L, R = run("wav_folder", 'PLAY WAV "album"\nPAUSE 500\n')
ok1 = all(L[i] == vol100(pattern(i, 0)) for i in range(4410))
ok2 = all(L[4410 + k] == vol100(1000 + k // 2) for k in range(4410))
check(ok1 and ok2 and all(v == 0 for v in L[8820:]), f"wav_folder: tracks {ok1} {ok2}")
L, R = run("wav_next", 'PLAY WAV "album"\nPAUSE 50\nPLAY NEXT\nPAUSE 50\nPLAY PREVIOUS\nPAUSE 200\n')
def find(x, want, lo):
    for i in range(lo, len(x) - len(want)):
        if x[i:i + len(want)] == want:
            return i
    return -1
i2 = find(L, [vol100(1000 + k // 2) for k in range(40)], 0)
j1 = find(L, [vol100(pattern(k, 0)) for k in range(100)], max(i2, 1))
check(abs(i2 - 2205) <= 3 and abs(j1 - 4410) <= 4, f"wav_next: 2.wav at {i2} (50 ms), 1.wav again at {j1} (100 ms)")

# MM.INFO(SOUND) and MM.INFO(TRACK): the firmware's words for the mode, the
# playing file with its drive (the name as given, its extension added).
prog = ('PRINT MM.INFO(SOUND); " "; MM.INFO$(TRACK)\nPLAY TONE 440, 440\nPRINT MM.INFO(SOUND)\n'
        'PLAY PAUSE\nPRINT MM.INFO$(SOUND)\nPLAY STOP\nPLAY WAV "album"\n'
        'PRINT MM.INFO(SOUND); " "; MM.INFO(TRACK)\nPLAY NEXT\nPRINT MM.INFO(TRACK)\nPLAY PAUSE\n'
        'PRINT MM.INFO(SOUND); " "; MM.INFO(TRACK)\nPLAY STOP\nPLAY MODFILE "song"\n'
        'PRINT MM.INFO(TRACK); " "; MM.INFO(SOUND)\nDIM w%(9)\nPLAY STOP\n'
        'PLAY SAMPLE w%(), w%(), 440, 0, 0, 100, 0\nPRINT MM.INFO(SOUND)\n')
bas = os.path.join(OUT, "info.bas")
open(bas, "w").write(prog)
r = subprocess.run([RAYMITE, "--headless", bas], capture_output=True, text=True, timeout=30)
want = ("OFF OFF\nTONE\nPAUSED TONE\nWAV B:/album/1.wav\nB:/album/2.wav\nPAUSED WAV OFF\n"
        "B:/song.MOD MOD\nSAMPLE\n")
check(r.stdout == want and r.returncode == 0, f"mm_info: {r.stdout!r} {r.stderr!r}")

# A mono 22.05 kHz WAV: both sides, each sample held for two frames.
write_wav("mono22.wav", 22050, [(int(20000 * math.sin(2 * math.pi * 1000 * i / 22050)),)
                                for i in range(22050)])
L, R = run("wav_mono22", 'PLAY WAV "mono22"\nPAUSE 1100\n')
f = frequency(L, 0, RATE)
check(abs(f - 1000) / 1000 < 0.005 and L == R, f"wav_mono22: {f:.2f} Hz, sides equal {L == R}")
first, last = nonzero(L)
check(abs(last + 1 - RATE) <= 2, f"wav_mono22: lasts {last + 1} frames, expected {RATE}")
check(all(L[2 * k] == L[2 * k + 1] for k in range(RATE // 2)), "wav_mono22: samples not held in pairs")

# MP3 (lossy): the pitch and the level of a 440 Hz sine of amplitude 20000.
L, R = run("mp3_sine", 'PLAY MP3 "sine"\nPAUSE 1200\n')
f = frequency(L, 4410, RATE - 4410)
lv = level(L, 4410, RATE - 4410)
check(abs(f - 440) / 440 < 0.005, f"mp3_sine: {f:.2f} Hz")
check(abs(lv - vol100(20000)) < 0.05 * 20000, f"mp3_sine: level {lv}")

# MODFILE: the first second is libxmp's own render, scaled by the volume.
ref = open(os.path.join(OUT, "song_ref.raw"), "rb").read()
ref = struct.unpack("<%dh" % (len(ref) // 2), ref)
L, R = run("mod_first_second", 'PLAY MODFILE "song"\nPAUSE 1000\nPLAY STOP\n')
best = 0
for off in range(0, 4):
    same = sum(1 for k in range(RATE - 10) if L[off + k] == vol100(ref[2 * k]) and
               R[off + k] == vol100(ref[2 * k + 1]))
    best = max(best, same)
check(best == RATE - 10, f"mod_first_second: {best} of {RATE - 10} frames equal libxmp's render")
check(level(L, 0, RATE) > 1000, "mod_first_second: silent")

# A MOD loops for ever: still playing after its 7.68 s (64 rows, speed 6).
L, R = run("mod_loop", 'PLAY MODFILE "song.mod"\nPAUSE 9000\n')
check(level(L, int(8.0 * RATE), int(8.5 * RATE)) > 1000, "mod_loop: silent after the first pass")

# MODSAMPLE plays an instrument over the music on an effect channel.
L, R = run("mod_effect", 'PLAY MODFILE "song"\nPAUSE 100\nPLAY MODSAMPLE 1, 1, 64\nPAUSE 200\n')
L0, _ = run("mod_noeffect", 'PLAY MODFILE "song"\nPAUSE 300\n')
check(L[:int(0.1 * RATE)] == L0[:int(0.1 * RATE)] and L[int(0.1 * RATE) + 50:] != L0[int(0.1 * RATE) + 50:],
      "mod_effect: MODSAMPLE changed nothing, or changed what came before it")

# PLAY ARRAY: packed 16-bit samples (four an element), at 44.1 kHz frame
# for frame; at 22.05 kHz each held twice; start and end positions.
# (the arrays are filled by the program itself, which takes virtual time:
# the play starts where the first sample appears)
vals = [((k * 977) % 50000) - 25000 for k in range(4000)]
neg = [-v - 1 for v in vals]  # -x - 1 of an element inverts each packed sample
init = """DIM a%(999), b%(999)
FOR e = 0 TO 999
  x% = 0
  FOR j = 3 TO 0 STEP -1
    v% = (((4 * e + j) * 977) MOD 50000) - 25000
    IF j = 3 THEN x% = v% ELSE x% = x% * 65536 + (v% AND &HFFFF)
  NEXT
  a%(e) = x%
  b%(e) = -x% - 1
NEXT
"""
L, R = run("array_exact", init + "PLAY ARRAY a%(), b%(), 44100\nPAUSE 200\n")
s0, _ = nonzero(L)
bad = [i for i in range(4000) if L[s0 + i] != vol100(vals[i]) or R[s0 + i] != vol100(neg[i])]
check(not bad, f"array_exact: {len(bad)} frames differ, first {bad[:3]}")
check(all(v == 0 for v in L[s0 + 4000:]), "array_exact: not silent after the last sample")
L, R = run("array_half", init + "PLAY ARRAY a%(), b%(), 22050, 100, 300\nPAUSE 200\n")
s0, _ = nonzero(L)
bad = [k for k in range(400) if L[s0 + k] != vol100(vals[100 + k // 2])]
check(not bad and all(v == 0 for v in L[s0 + 400:]), f"array_half: {len(bad)} frames differ")

# PLAY SAMPLE: a square cycle under ADSR (docs/PLAY_SAMPLE_User_Manual.md):
# attack 10 ms to full, decay 10 ms to sustain 50 (the volume curve: 656 of
# 2000), held, PLAY RELEASE at 100 ms fades in 20 ms, then silence.
cyc = "DIM w%(99)\nFOR i = 0 TO 99: w%(i) = IIF(i < 50, 32000, -32000): NEXT\n".replace(
    "IIF(i < 50, 32000, -32000)", "32000 - 64000 * (i >= 50)")
L, R = run("sample_adsr", cyc + "PLAY SAMPLE w%(), w%(), 441, 10, 10, 50, 20\nPAUSE 100\n"
           "PLAY RELEASE\nPAUSE 100\n")
ms = RATE // 1000
peak = level(L, 0, 30 * ms)
check(abs(peak - vol100(32000)) <= 2 * 32000 // 2000 + 1, f"sample_adsr: peak {peak}")
where = next(i for i in range(len(L)) if abs(L[i]) >= peak - 16)
check(abs(where - 10 * ms) <= ms, f"sample_adsr: attack ends at frame {where}, not 10 ms")
sus = level(L, 40 * ms, 95 * ms)
want = vol100(32000 * 656 // 2000)
check(abs(sus - want) <= 32, f"sample_adsr: sustain {sus}, expected {want}")
check(all(v == 0 for v in L[int(0.1 * RATE) + 21 * ms:]), "sample_adsr: not silent 20 ms after RELEASE")
check(level(L, int(0.1 * RATE) + 2 * ms, int(0.1 * RATE) + 15 * ms) > 0, "sample_adsr: release cut at once")
f = frequency(L, 40 * ms, 95 * ms)
check(abs(f - 441) / 441 < 0.005, f"sample_adsr: {f:.2f} Hz")
# sustain 0: the note dies after attack + decay by itself
L, R = run("sample_pluck", cyc + "PLAY SAMPLE w%(), w%(), 441, 0, 50, 0, 0\nPAUSE 200\n")
check(level(L, 0, 10 * ms) > 0 and all(v == 0 for v in L[51 * ms:]), "sample_pluck: does not die after decay")

# The demo has footsteps (noise at volume 10) and the door's hum (a 55 Hz
# saw at 12): heard, and never louder than the two together can be.
demo = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "demo.bas")
wav = os.path.join(OUT, "demo.wav")
r = subprocess.run([RAYMITE, "--headless", "--frames", "400", "--record-audio", wav, demo],
                   capture_output=True, text=True, timeout=120)
w = wave.open(wav)
d = struct.unpack("<%dh" % (2 * w.getnframes()), w.readframes(w.getnframes()))
bound = (1899 * 241 // 2000 + 1899 * 241 // 2000) * 16  # both at most at the boot volume 25
check(r.returncode == 0 and any(d) and max(abs(v) for v in d) <= bound,
      f"demo: exit {r.returncode}, heard {any(d)}, peak {max(abs(v) for v in d)}")
# The two sounds by their shape, in 50 ms blocks: footsteps are noise
# (a new random level every few frames: hundreds of zero crossings), the
# door's 55 Hz saw has about 5 crossings and a strong 55 Hz component.
dl = d[0::2]
steps = hum = 0
for b in range(len(dl) // 2205):
    x = dl[b * 2205:(b + 1) * 2205]
    if not any(x):
        continue
    zc = sum(1 for i in range(1, len(x)) if (x[i - 1] < 0) != (x[i] < 0))
    if zc > 100:
        steps += 1
    elif zc <= 8 and harmonic(list(x), 55, 0, len(x)) > 1000:
        hum += 1
check(steps >= 20 and hum >= 5, f"demo: {steps} blocks of footsteps, {hum} of the door's 55 Hz hum")
print(f"demo: {steps} 50-ms blocks of footsteps, {hum} of the door's hum in 400 frames")

sys.exit(1 if failures else 0)
