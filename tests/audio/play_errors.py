#!/usr/bin/env python3
"""play_errors.py RAYMITE OUTDIR FIXTURES - every bad PLAY argument gives the
firmware's error (io/Audio.c's texts, the interpreter's range message),
reported at its line, and never a crash or a hang."""
import os
import subprocess
import sys

RAYMITE, OUT, FIXTURES = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(OUT, exist_ok=True)
subprocess.run([FIXTURES, OUT], check=True, stdout=subprocess.DEVNULL)

# Bad files: random bytes under each name, a truncated WAV, a MOD whose
# sample lengths run past the end of the file, an empty file, a folder.
noise = bytes((i * 7919 + 13) % 251 for i in range(6000))
for name in ("junk.wav", "junk.flac", "junk.mp3", "junk.mod"):
    open(os.path.join(OUT, name), "wb").write(noise)
with open(os.path.join(OUT, "st44.flac"), "rb") as f:
    flac = f.read()
open(os.path.join(OUT, "short.wav"), "wb").write(b"RIFF\x24\x00\x00\x00WAVEfmt \x10\x00")
open(os.path.join(OUT, "empty.wav"), "wb").write(b"")
mod = bytearray(open(os.path.join(OUT, "song.mod"), "rb").read())
for i in range(31):
    mod[20 + 30 * i + 22:20 + 30 * i + 24] = b"\xff\xff"  # 128 KB a sample
open(os.path.join(OUT, "badlen.mod"), "wb").write(bytes(mod[:1200]))
open(os.path.join(OUT, "flacnamed.wav"), "wb").write(flac)
os.makedirs(os.path.join(OUT, "album.wav"), exist_ok=True)
with open(os.path.join(OUT, "..", "outside.wav"), "wb") as f:
    f.write(b"RIFF$\x00\x00\x00WAVEfmt \x10\x00\x00\x00\x01\x00\x02\x00D\xac\x00\x00"
            b"\x10\xb1\x02\x00\x04\x00\x10\x00data\x00\x00\x00\x00")
os.makedirs(os.path.join(OUT, "music"), exist_ok=True)

CASES = [
    ("PLAY TONE", "Argument count"),
    ("PLAY TONE 1, 2, 3, 4, 5", "Argument count"),
    ("PLAY TONE 22051, 440", "Valid is 0Hz to 20KHz"),
    ("PLAY TONE 440, -1", "Valid is 0Hz to 20KHz"),
    ("PLAY TONE 440, 440, -5", "-5 is invalid (valid is 0 to 2147483647)"),
    ('PLAY TONE "a", 440', "Expected a number"),
    ("PLAY TONE 440, 440, 100, done", "Cannot find label"),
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
    ("PLAY MODSAMPLE 1", "Argument count"),  # counted before the mode
    ("PLAY MIDI", "Only available with VS1053 audio"),
    ("PLAY MIDI CMD 1, 2", "Only available with VS1053 audio"),
    ("PLAY MIDIFILE \"x.mid\"", "Only available with VS1053 audio"),
    ("PLAY NOTE ON 1, 2, 3", "Only available with VS1053 audio"),
    ("PLAY HALT", "Only available with VS1053 audio"),
    ("PLAY CONTINUE track$", "Only available with VS1053 audio"),
    ("PLAY STREAM a%(), b%, c%", "Only available with VS1053 audio"),
    ('PLAY WAV "nothere"', "Could not find the file"),
    ('PLAY FLAC "nothere.flac"', "Could not find the file"),
    ('PLAY MP3 "nothere"', "Could not find the file"),
    ('PLAY MODFILE "nothere"', "Could not find the file"),
    ('PLAY WAV "junk"', "Load failed"),
    ('PLAY FLAC "junk"', "Load failed"),
    ('PLAY MP3 "junk"', "Mp3 init"),
    ('PLAY MODFILE "junk"', "Load failed"),
    ('PLAY WAV "short"', "Load failed"),
    ('PLAY MODFILE "badlen"', "Load failed"),
    ('PLAY WAV "empty"', "Load failed"),
    ('PLAY WAV "flacnamed"', "Load failed"),
    ('PLAY FLAC "st44.wav"', "Could not find the file"),
    ('PLAY WAV "album.wav"', "Could not find the file"),  # a folder without WAVs
    ('PLAY MP3 "music"', "Could not find the file"),
    # names stay inside the drive's folder (docs/drives.md): a valid WAV
    # beside the test folder is not reachable
    ('PLAY WAV "/etc/passwd"', "Could not find the path"),
    ('PLAY WAV "../outside"', "Could not find the file"),
    ('PLAY WAV "a/../../outside.wav"', "Could not find the file"),
    ('PLAY WAV "B:../outside.wav"', "Could not find the file"),
    ('PLAY WAV "C:x.wav"', "Invalid disk"),
    ('PLAY WAV "x<y"', "Invalid character in filename"),
    ('PLAY WAV ""', "Load failed"),  # the current folder: its first WAV is empty.wav
    ('PLAY WAV 5', "Expected a string"),
    ('PLAY WAV "st44.flac", done', "Cannot find label"),
    ('PLAY FLAC "st44"\nPLAY WAV "st44.flac"', "Sound output in use for FLAC"),
    ('PLAY FLAC "st44"\nPLAY TONE 1, 1', "Sound output in use for FLAC"),
    ('PLAY FLAC "st44"\nPLAY PAUSE\nPLAY SOUND 1, B, S, 9', "Sound output in use for PAUSED FLAC"),
    ('PLAY TONE 1, 1\nPLAY MODFILE "song"', "Sound output in use"),
    ('PLAY MODFILE "song"\nPLAY MP3 "sine"', "Sound output in use for MOD"),
    ('PLAY MODFILE "song"\nPLAY MODSAMPLE 33, 1', "33 is invalid (valid is 1 to 32)"),
    ('PLAY MODFILE "song"\nPLAY MODSAMPLE 1, 5', "5 is invalid (valid is 1 to 4)"),
    ('PLAY MODFILE "song"\nPLAY MODSAMPLE 1, 1, 65', "65 is invalid (valid is 0 to 64)"),
    ('PLAY MODFILE "song"\nPLAY PAUSE\nPLAY MODSAMPLE 1, 1', "Samples play over MOD file"),
    ("DIM a%(9), b%(8)\nPLAY ARRAY a%(), b%(), 8000", "Array size mismatch"),
    ("DIM a%(9), b%(9)\nPLAY ARRAY a%(), b%(), 9.9", "Invalid frequency 10.0 - 48000.0"),
    ("DIM a%(9), b%(9)\nPLAY ARRAY a%(), b%(), 48001", "Invalid frequency 10.0 - 48000.0"),
    ("DIM a%(9), b%(9)\nPLAY ARRAY a%(), b%(), 8000, 40", "40 is invalid (valid is 0 to 39)"),
    ("DIM a%(9), b%(9)\nPLAY ARRAY a%(), b%(), 8000, 10, 9", "9 is invalid (valid is 10 to 40)"),
    ("DIM a(9), b%(9)\nPLAY ARRAY a(), b%(), 8000", "Argument 1 must be an integer array"),
    ("DIM a%(9), b%(9, 2)\nPLAY ARRAY a%(), b%(), 8000", "Argument 2 must be a 1D integer point array"),
    ("DIM a%(9), b%(9)\nPLAY ARRAY a%(), b%()", "Argument count"),
    ("DIM a%(9), b%(9)\nPLAY ARRAY a%(), b%(), 8000, 0, 40, done", "Cannot find label"),
    ("DIM w%(9)\nPLAY SAMPLE w%(), w%(), 440, 1, 1, 50", "Argument count"),
    ("DIM w%(9)\nPLAY SAMPLE w%(), w%(), 440, 1, 1, 50, 1, 1, 1", "Argument count"),
    ("DIM w%(9)\nPLAY SAMPLE w%(), w%(), 440, 1, 1, 101, 1", "101 is invalid (valid is 0 to 100)"),
    ("DIM w%(9)\nPLAY SAMPLE w%(), w%(), 440, 30001, 1, 50, 1", "30001 is invalid (valid is 0 to 30000)"),
    ("DIM w%(9)\nPLAY SAMPLE w%(), w%(), 5, 1, 1, 50, 1", "Invalid frequency 10.0 - 48000.0"),
    ("DIM w%(9)\nPLAY SAMPLE w%(), w%(), 440, 1, 1, 50, 1, 440, 1, 1, 50, -1", "-1 is invalid (valid is 0 to 30000)"),
    ("DIM w%(9)\nPLAY SAMPLE w%(), w%(), 440, 1, 1, 50, 1, done", "Cannot find label"),
    ("DIM w%(9)\nPLAY SAMPLE w%(), w%(), 440, 1, 1, 50, 1\nPLAY TONE 1, 1", "Sound output in use for SAMPLE"),
    ("PLAY TONE 1, 1\nDIM w%(9)\nPLAY SAMPLE w%(), w%(), 440, 1, 1, 50, 1", "Sound output in use for TONE"),
    ("PLAY TONE 1, 1\nPLAY RELEASE", "Not playing a sample"),
    ("PLAY TONE 1, 1\nPLAY NEXT", "Nothing to play"),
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
    'PLAY FLAC "st44.flac"\nPLAY STOP\nPLAY FLAC "st44"\nPLAY NEXT\nPLAY PREVIOUS',
    'PLAY MODFILE "song"\nPLAY MODSAMPLE 1, 4, 0\nPLAY MODSAMPLE 32, 1\nPAUSE 50',
    'PLAY TONE 440, 440\nDIM a%(9), b%(9)\nPLAY ARRAY a%(), b%(), 8000, 0, 0',  # ARRAY takes over
    'DIM w%(9)\nPLAY SAMPLE w%(), w%(), 440, 0, 0, 100, 0\nPLAY SAMPLE w%(), w%(), 880, 0, 0, 100, 0\nPLAY RELEASE',
    'PLAY MP3 "sine"\nPLAY PAUSE\nPAUSE 100\nPLAY RESUME\nPAUSE 2000000',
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
