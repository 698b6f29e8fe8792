#!/usr/bin/env python3
"""play_errors.py RAYMITE OUTDIR - every bad PLAY argument gives the
firmware's error (io/Audio.c's texts, the interpreter's range message),
reported at its line, and never a crash or a hang."""
import os
import subprocess
import sys

RAYMITE, OUT = sys.argv[1], sys.argv[2]
os.makedirs(OUT, exist_ok=True)

CASES = [
    ("PLAY TONE", "Argument count"),
    ("PLAY TONE 1, 2, 3, 4, 5", "Argument count"),
    ("PLAY TONE 22051, 440", "Valid is 0Hz to 20KHz"),
    ("PLAY TONE 440, -1", "Valid is 0Hz to 20KHz"),
    ("PLAY TONE 440, 440, -5", "-5 is invalid (valid is 0 to 2147483647)"),
    ('PLAY TONE "a", 440', "Expected a number"),
    ("PLAY TONE 440, 440, 100, done", "PLAY interrupts are not supported yet"),
    ("PLAY SOUND 1, B, S, 440\nPLAY TONE 440, 440", "Sound output in use for SOUND"),
    ("PLAY SOUND 1, B, S, 440\nPLAY PAUSE\nPLAY TONE 440, 440", "Sound output in use for PAUSED SOUND"),
    ("PLAY TONE 440, 440\nPLAY SOUND 1, B, S, 440", "Sound output in use for TONE"),
    ("PLAY SOUND 5, B, S, 440", "5 is invalid (valid is 1 to 4)"),
    ("PLAY SOUND 0, B, S, 440", "0 is invalid (valid is 1 to 4)"),
    ('PLAY SOUND 1, "X", S, 440', "Position must be L, R, or B"),
    ("PLAY SOUND 1, 7, S, 440", "Expected a string"),
    ("PLAY SOUND 1, B, S, 20001", "Valid is 1Hz to 20KHz"),
    ("PLAY SOUND 1, B, S, 0.5", "Valid is 1Hz to 20KHz"),
    ("PLAY SOUND 1, B, S, 440, 26", "26 is invalid (valid is 0 to 25)"),
    ("PLAY SOUND 1, B, S", "Argument count"),
    ("PLAY SOUND 1, B", "Argument count"),
    ("PLAY SOUND 1, B, U, 440", "Not loaded"),
    ('PLAY SOUND 1, B, "U", 440', "Invalid type"),
    ("PLAY PAUSE", "Nothing playing"),
    ("PLAY RESUME", "Nothing to resume"),
    ("PLAY TONE 440, 440\nPLAY RESUME", "Nothing to resume"),
    ("PLAY VOLUME 101, 0", "101 is invalid (valid is 0 to 100)"),
    ("PLAY VOLUME 50, -1", "-1 is invalid (valid is 0 to 100)"),
    ("PLAY VOLUME", "Argument count"),
    ("DIM a%(10)\nPLAY LOAD SOUND a%()", "Array size"),
    ("DIM a(1023)\nPLAY LOAD SOUND a()", "Argument 1 must be an integer array"),
    ("DIM a%(1023)\nPLAY LOAD SOUND a%()\nPLAY LOAD SOUND a%()", "Already loaded"),
    ("PLAY LOAD", "Unknown command"),
    ("PLAY NEXT", "Nothing to play"),
    ("PLAY PREVIOUS", "Nothing to play"),
    ("PLAY RELEASE", "Not playing a sample"),
    ("PLAY MODSAMPLE 1, 1", "Samples play over MOD file"),
    ("PLAY MIDI", "Only available with VS1053 audio"),
    ("PLAY MIDI CMD 1, 2", "Only available with VS1053 audio"),
    ("PLAY MIDIFILE \"x.mid\"", "Only available with VS1053 audio"),
    ("PLAY NOTE ON 1, 2, 3", "Only available with VS1053 audio"),
    ("PLAY HALT", "Only available with VS1053 audio"),
    ("PLAY CONTINUE track$", "Only available with VS1053 audio"),
    ("PLAY STREAM a%(), b%, c%", "Only available with VS1053 audio"),
    ("PLAY BOGUS", "Unknown command"),
    ("PLAY", "Unknown command"),
]

# These must run without an error (firmware-accepted forms).
GOOD = [
    "PLAY STOP",  # nothing playing: no error
    "PLAY CLOSE",
    "PLAY TONE 0, 0",
    "PLAY TONE 22050, 440, 0",
    "PLAY TONE 440",  # the manual's optional right
    "PLAY TONE 440, 440\nPLAY PAUSE\nPLAY PAUSE\nPLAY RESUME\nPLAY TONE 300, 300",
    "PLAY VOLUME 50",
    "PLAY VOLUME , 20",
    "PLAY SOUND 1, B, O",
    'PLAY SOUND 4, "m", "s", 19999.5, 0',
    "PLAY SOUND 1, l, q, 1, 1",
    "DIM a%(1023)\nPLAY LOAD SOUND a%()\nPLAY SOUND 1, R, U, 2.5",
    'PLAY SOUND 1, B, S, 440\nPLAY SOUND 1, B, "Z", 440',  # kept wave, as the device
]

fails = 0
for i, (prog, msg) in enumerate(CASES):
    path = os.path.join(OUT, "err%02d.bas" % i)
    with open(path, "w") as f:
        f.write(prog + "\n")
    r = subprocess.run([RAYMITE, "--headless", path], capture_output=True, text=True, timeout=20)
    lines = r.stderr.splitlines()
    last = prog.splitlines()[-1]
    want = ["[%d] %s" % (len(prog.splitlines()), last), "Error : " + msg]
    if r.returncode != 1 or lines != want:
        print("FAIL %r: exit %d, stderr %r, expected %r" % (prog, r.returncode, lines, want))
        fails += 1
for i, prog in enumerate(GOOD):
    path = os.path.join(OUT, "good%02d.bas" % i)
    with open(path, "w") as f:
        f.write(prog + "\nPRINT \"ok\"\n")
    r = subprocess.run([RAYMITE, "--headless", path], capture_output=True, text=True, timeout=20)
    if r.returncode != 0 or r.stdout != "ok\n":
        print("FAIL %r: exit %d, %r %r" % (prog, r.returncode, r.stdout, r.stderr))
        fails += 1
print("%d error cases, %d accepted forms, %d failures" % (len(CASES), len(GOOD), fails))
sys.exit(1 if fails else 0)
