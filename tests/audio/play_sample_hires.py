#!/usr/bin/env python3
"""play_sample_hires.py RAYMITE OUTDIR - PLAY SAMPLE above 22,050 Hz,
checked by spectrum (a hand DFT) against an independent model of the
device.

The manual (docs/PLAY_SAMPLE_User_Manual.md) says the output rate is
44,100 Hz, "raised automatically if the requested frequency exceeds the
Nyquist limit"; the firmware raises it to 2.5 x the pitch and steps
through the cycle with a 16.16 phase accumulator. The model here makes
the device's samples at that rate; what a listener (or a 44.1 kHz
recording) gets from them is their content below 20 kHz. So:

- a square cycle of 100 samples at 25 kHz: the device runs at 62,500 Hz
  and steps 40 samples a tick, so its output repeats every 5 samples: DC,
  12.5 kHz and 25 kHz. The WAV must hold the DC and the 12.5 kHz of the
  model (same amplitude) and nothing else, in particular not the 19.1 kHz
  that 25 kHz folds to at 44.1 kHz;
- a sine cycle at 30 kHz (75,000 Hz, again 40 a tick) is a pure 30 kHz
  tone: inaudible, so the WAV must be silent, not a 14.1 kHz alias."""
import cmath
import math
import os
import struct
import subprocess
import sys
import wave

RAYMITE, OUT = sys.argv[1], sys.argv[2]
os.makedirs(OUT, exist_ok=True)
RATE = 44100
FULL = 32000
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL", what)


def run(name, prog):
    bas = os.path.join(OUT, name + ".bas")
    wav = os.path.join(OUT, name + ".wav")
    with open(bas, "w") as f:
        f.write(prog)
    r = subprocess.run([RAYMITE, "--headless", "--record-audio", wav, bas],
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == 0, f"{name}: exit {r.returncode} {r.stdout} {r.stderr}")
    w = wave.open(wav)
    d = struct.unpack("<%dh" % (2 * w.getnframes()), w.readframes(w.getnframes()))
    return list(d[0::2]), list(d[1::2])


def bin_amp(x, hz, rate):
    """Complex amplitude of one frequency over x (a whole number of its
    cycles: the bin is exact)."""
    n = len(x)
    acc = sum(v * cmath.exp(-2j * math.pi * hz * i / rate) for i, v in enumerate(x))
    return 2 * acc / n


def vol100(v):
    return v * 2000 / 2048  # PLAY VOLUME 100's scaling of the output


CYCLE = 100
square = [FULL if i < 50 else -FULL for i in range(CYCLE)]
sine = [round(FULL * math.sin(2 * math.pi * i / CYCLE)) for i in range(CYCLE)]


def device(cycle, hz, n):
    """The device's samples at its raised rate, envelope at full (attack 0,
    sustain 100): the 16.16 phase accumulator of the manual's note."""
    rate = hz * 2.5
    inc = int(len(cycle) * hz / rate * 65536)
    ph, out = 0, []
    for _ in range(n):
        out.append(cycle[(ph >> 16) % len(cycle)])
        ph = (ph + inc) % (len(cycle) << 16)
    return rate, out


def fill(name, values):
    return "DIM %s(%d)\n" % (name, len(values) - 1) + "".join(
        "%s(%d) = %d\n" % (name, i, v) for i, v in enumerate(values))


# ---- square at 25 kHz ----------------------------------------------------
rate, dev = device(square, 25000, 6250)  # 0.1 s at 62,500 Hz
check(rate == 62500, f"model rate {rate}")
dc_dev = vol100(sum(dev) / len(dev))
a_dev = abs(bin_amp(dev, 12500, rate)) * 2000 / 2048
L, R = run("square25k", fill("w%", square) +
           "PLAY SAMPLE w%(), w%(), 25000, 0, 0, 100, 0\nPAUSE 300\n")
win = L[4410:8820]  # 0.1-0.2 s: 1,250 cycles of 12.5 kHz
dc = sum(win) / len(win)
c = bin_amp(win, 12500, RATE)
check(abs(dc - dc_dev) <= 0.005 * FULL, f"square25k: DC {dc:.1f}, model {dc_dev:.1f}")
check(abs(abs(c) - a_dev) <= 0.005 * a_dev, f"square25k: 12.5 kHz {abs(c):.1f}, model {a_dev:.1f}")
resid = [v - dc - (c * cmath.exp(2j * math.pi * 12500 * i / RATE)).real for i, v in enumerate(win)]
rms = math.sqrt(sum(r * r for r in resid) / len(resid))
alias = abs(bin_amp(win, 19100, RATE))
check(rms <= 0.003 * FULL, f"square25k: {rms:.1f} RMS beyond the model's DC and 12.5 kHz")
check(alias <= 0.001 * FULL, f"square25k: {alias:.1f} at 19.1 kHz (the fold of 25 kHz)")
check(L == R, "square25k: sides differ")
print(f"square 25 kHz: DC {dc:.1f} (model {dc_dev:.1f}), 12.5 kHz {abs(c):.1f} "
      f"(model {a_dev:.1f}), rest {rms:.2f} RMS, 19.1 kHz {alias:.2f}")

# ---- sine at 30 kHz: nothing audible ---------------------------------------
L, R = run("sine30k", fill("w%", sine) + "PLAY SAMPLE w%(), w%(), 30000, 0, 0, 100, 0\nPAUSE 300\n")
win = L[4410:8820]
rms = math.sqrt(sum(v * v for v in win) / len(win))
alias = abs(bin_amp(win, 14100, RATE))
check(rms <= 0.003 * FULL, f"sine30k: {rms:.1f} RMS (a 30 kHz tone is not audible)")
check(alias <= 0.001 * FULL, f"sine30k: {alias:.1f} at 14.1 kHz (the fold of 30 kHz)")
print(f"sine 30 kHz: {rms:.2f} RMS, 14.1 kHz {alias:.2f} (a 44.1 kHz phase step would give "
      f"{vol100(FULL):.0f} at 14.1 kHz)")

# ---- left 1 kHz, right 30 kHz: both at 75 kHz ------------------------------
L, R = run("mixed", fill("w%", sine) +
           "PLAY SAMPLE w%(), w%(), 1000, 0, 0, 100, 0, 30000, 0, 0, 100, 0\nPAUSE 300\n")
win = L[4410:8820]
a1 = abs(bin_amp(win, 1000, RATE))
check(abs(a1 - vol100(FULL)) <= 0.01 * FULL, f"mixed: left 1 kHz at {a1:.0f}, expected {vol100(FULL):.0f}")
rms_r = math.sqrt(sum(v * v for v in R[4410:8820]) / 4410)
check(rms_r <= 0.003 * FULL, f"mixed: right {rms_r:.1f} RMS")

# ---- the envelope keeps time at the raised rate ----------------------------
# decay 20 ms to sustain 0 at 62,500 Hz (62 ticks a ms: 1,240 ticks =
# 19.84 ms), heard 0.5 ms late through the low-pass: silent from 21 ms.
L, R = run("decay", fill("w%", square) + "PLAY SAMPLE w%(), w%(), 25000, 0, 20, 0, 0\nPAUSE 100\n")
ms = RATE / 1000
check(max(abs(v) for v in L[int(2 * ms):int(15 * ms)]) > 1000, "decay: silent too early")
check(all(v == 0 for v in L[int(21 * ms):]), "decay: still sounding 21 ms after the start")

sys.exit(1 if failures else 0)
