#!/usr/bin/env python3
"""play_end.py RAYMITE OUTDIR FIXTURES - the end-of-track interrupts of
PLAY WAV, FLAC, MP3 and MODFILE on the headless virtual clock.

The expected times come from the files themselves, written here (WAV, with
Python's wave module) or by make_fixtures.c (FLAC and MP3 through
libsndfile's encoders, the MOD built byte by byte): a file of N frames at
rate r held for 44100 / r output frames each ends after N * 44100 / r
output frames. The MOD's one pass is worked out by hand: 64 rows at speed
6 and 125 BPM, a tick being 2.5 / 125 s = 882 frames, so 64 * 6 * 882 =
338,688 frames (7,680 ms). The routine reads TIMER (ms, 5 us a statement
on the virtual clock) and MM.INFO(SOUND); the recorded WAV shows where the
sound really stopped, so the interrupt is checked against both."""
import os
import struct
import subprocess
import sys
import wave

RAYMITE, OUT, FIXTURES = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(OUT, exist_ok=True)
subprocess.run([FIXTURES, OUT], check=True, stdout=subprocess.DEVNULL)
RATE = 44100
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL", what)


def write_wav(name, rate, frames):
    path = os.path.join(OUT, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    w = wave.open(path, "wb")
    w.setnchannels(len(frames[0]))
    w.setsampwidth(2)
    w.setframerate(rate)
    w.writeframes(b"".join(struct.pack("<h", v) for f in frames for v in f))
    w.close()


def tone(n, channels=2, amp=12000):
    """A square wave that is never zero, so its end shows in the WAV."""
    return [tuple(amp if (i // 20) % 2 else -amp for _ in range(channels)) for i in range(n)]


# The routine: when it ran, what the output was then, how often.
ROUTINE = """
SUB done
  n = n + 1
  IF n = 1 THEN t1 = TIMER - t0
  IF n = 1 THEN m$ = MM.INFO$(SOUND)
END SUB
"""


def run(name, body):
    bas = os.path.join(OUT, name + ".bas")
    rec = os.path.join(OUT, name + ".rec.wav")
    with open(bas, "w") as f:
        f.write(body + 'PRINT STR$(t1, 0, 4); " "; m$; " "; n\nEND\n' + ROUTINE)
    r = subprocess.run([RAYMITE, "--headless", "--record-audio", rec, bas],
                       capture_output=True, text=True, timeout=120)
    check(r.returncode == 0, f"{name}: exit {r.returncode}: {r.stdout} {r.stderr.strip()}")
    w = wave.open(rec)
    d = struct.unpack("<%dh" % (2 * w.getnframes()), w.readframes(w.getnframes()))
    left = d[0::2]
    idx = [i for i, v in enumerate(left) if v != 0]
    parts = r.stdout.split()
    t1 = float(parts[0]) if parts else -1.0
    return t1, parts[1:], (idx[0], idx[-1] + 1) if idx else (None, None), left


def expect_end(name, body, frames_played, info="OFF", count="1", slack_ms=0.03):
    """The routine ran once, at the play's last frame (TIMER within slack),
    with the output already free; the WAV holds frames_played frames."""
    t1, rest, (first, end), _ = run(name, body)
    want = frames_played * 1000.0 / RATE
    check(rest == [info, count], f"{name}: MM.INFO(SOUND) / count {rest}, expected {info} {count}")
    check(first is not None and abs((end - first) - frames_played) <= 1,
          f"{name}: sound lasts {None if first is None else end - first} frames, expected {frames_played}")
    check(abs(t1 - want) <= slack_ms, f"{name}: interrupt at {t1:.4f} ms, the end is at {want:.4f} ms")
    print(f"{name}: interrupt at {t1:.4f} ms, end of sound at {want:.4f} ms")
    return t1


# WAV at 44.1 kHz, 22,050 frames: 500 ms, not the PAUSE's 2000.
write_wav("a44.wav", RATE, tone(22050))
expect_end("wav44", 't0 = TIMER\nPLAY WAV "a44", done\nPAUSE 2000\n', 22050)

# Mono 22.05 kHz, 11,025 frames: each held twice, the same 500 ms.
write_wav("m22.wav", 22050, tone(11025, 1))
expect_end("wav22mono", 't0 = TIMER\nPLAY WAV "m22.wav", done\nPAUSE 2000\n', 22050)

# FLAC: make_fixtures' st44.flac is 22,050 frames at 44.1 kHz.
expect_end("flac", 't0 = TIMER\nPLAY FLAC "st44", done\nPAUSE 2000\n', 22050)

# MP3: 44,100 frames went into the encoder; the interrupt must come where
# the decoded sound stops (the WAV shows it), within a frame.
t1, rest, (first, end), _ = run("mp3", 't0 = TIMER\nPLAY MP3 "sine", done\nPAUSE 3000\n')
check(rest == ["OFF", "1"], f"mp3: {rest}")
check(end is not None and abs(t1 - end * 1000.0 / RATE) <= 0.05,
      f"mp3: interrupt at {t1} ms, sound ends at {None if end is None else end * 1000.0 / RATE} ms")
check(end is not None and abs(end - RATE) <= 1152 * 2, f"mp3: {end} frames for 44,100 encoded")
print(f"mp3: interrupt at {t1:.4f} ms, sound ends at frame {end}")

# The routine may start the next file at once: the output is free at the
# interrupt, and the second file follows the first without a gap.
write_wav("b44.wav", RATE, tone(4410, 2, 5000))
t1, rest, (first, end), left = run(
    "chain", 't0 = TIMER\nPLAY WAV "a44", chain\nPAUSE 1000\nEND\nSUB chain\n'
    '  done\n  PLAY WAV "b44"\nEND SUB\n')
k = next((i for i in range(len(left)) if abs(left[i]) in (4882,)), None)
check(k is not None and 22050 <= k <= 22052, f"chain: second file starts at frame {k}, expected 22050")
check(end is not None and abs(end - (22050 + 4410)) <= 2, f"chain: sound ends at {end}")

# A folder whose files share a rate: the end of the last file is known at
# once (4,410 + 8,820 frames = 300 ms).
write_wav("same/1.wav", RATE, tone(4410))
write_wav("same/2.wav", RATE, tone(8820))
expect_end("folder", 't0 = TIMER\nPLAY WAV "same", done\nPAUSE 2000\n', 13230)

# PLAY NEXT at 50 ms: the second file (200 ms) plays from there.
t1, rest, _, _ = run("folder_next", 't0 = TIMER\nPLAY WAV "same", done\nPAUSE 50\nPLAY NEXT\n'
                     'PAUSE 2000\n')
check(abs(t1 - (50 + 200)) <= 0.1 and rest == ["OFF", "1"], f"folder_next: interrupt at {t1} ms, expected 250")

# Files at different rates (44.1 kHz, then 22.05 kHz mono): the end is
# known once the last rate plays; a program that polls (PAUSE 1 in a loop)
# gets the interrupt at the end's frame: 4,410 + 2 x 2,205 = 8,820.
write_wav("mixed/1.wav", RATE, tone(4410))
write_wav("mixed/2.wav", 22050, tone(2205, 1))
expect_end("folder_rates", 't0 = TIMER\nPLAY WAV "mixed", done\nDO WHILE n = 0\n  PAUSE 1\nLOOP\n',
           8820)

# PLAY PAUSE holds the end: 500 ms of sound + 100 ms paused.
t1, rest, _, _ = run("paused", 't0 = TIMER\nPLAY WAV "a44", done\nPAUSE 200\nPLAY PAUSE\nPAUSE 100\n'
                     'PLAY RESUME\nPAUSE 2000\n')
check(abs(t1 - 600) <= 0.1 and rest == ["OFF", "1"], f"paused: interrupt at {t1} ms, expected 600")

# MODFILE with an interrupt plays the sequence once (the manual), then
# stops: sound up to 7,680 ms, silence after, the routine after the
# PAUSE in which it ended (a MOD's length is not known ahead).
t1, rest, (first, end), left = run("mod_once", 't0 = TIMER\nPLAY MODFILE "song", done\n'
                                   'PAUSE 10000\nt2 = TIMER - t0\n')
mod_end = 64 * 6 * 882
check(rest == ["OFF", "1"], f"mod_once: {rest}")
check(end is not None and mod_end - 882 * 6 <= end <= mod_end + 2,
      f"mod_once: sound ends at frame {end}, the sequence at {mod_end}")
check(all(v == 0 for v in left[mod_end + 2:]), "mod_once: not silent after one pass")
check(abs(t1 - 10000) <= 0.1, f"mod_once: interrupt at {t1} ms, expected right after the PAUSE")
# polled, the routine comes within the poll's step of the end
t1, rest, (first, end), _ = run("mod_poll", 't0 = TIMER\nPLAY MODFILE "song", done\n'
                                'DO WHILE n = 0\n  PAUSE 5\nLOOP\n')
check(end is not None and 0 <= t1 - end * 1000.0 / RATE <= 5.1,
      f"mod_poll: interrupt at {t1} ms, sound ends at {None if end is None else end * 1000.0 / RATE} ms")
print(f"mod: one pass ends at frame {end} ({mod_end} by hand), interrupt at {t1:.3f} ms when polled every 5 ms")

# Without --record-audio a long PAUSE skips the mixer ahead (at most a
# minute of a file is decoded per clock step): a 90 s file's interrupt
# must still find the output free (8 kHz, 8-bit mono: 720,000 frames).
path = os.path.join(OUT, "long8k.wav")
w = wave.open(path, "wb")
w.setnchannels(1)
w.setsampwidth(1)
w.setframerate(8000)
w.writeframes(bytes(128 + (40 if (i // 10) % 2 else -40) for i in range(720000)))
w.close()
bas = os.path.join(OUT, "long_skip.bas")
with open(bas, "w") as f:
    f.write('t0 = TIMER\nPLAY WAV "long8k", done\nPAUSE 200000\n'
            'PRINT STR$(t1, 0, 1); " "; m$; " "; n\nEND\n' + ROUTINE)
r = subprocess.run([RAYMITE, "--headless", bas], capture_output=True, text=True, timeout=60)
parts = r.stdout.split()
check(r.returncode == 0 and len(parts) == 3 and abs(float(parts[0]) - 90000) <= 0.1
      and parts[1:] == ["OFF", "1"], f"long_skip: {r.stdout!r} {r.stderr!r} (expected 90000.0 OFF 1)")

sys.exit(1 if failures else 0)
