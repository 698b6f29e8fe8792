#!/usr/bin/env python3
"""The browser build (build-web/) in headless Chromium, driven through
chromedriver (W3C WebDriver over HTTP, Python's standard library only) and
the DevTools protocol (key presses, screenshots) that chromedriver relays.

Checks, each against an oracle that is not the page's own output:
  pixels   ?prog=examples/demo.bas&frames=N: the canvas, and a DevTools
           screenshot of it at scale 2 (every display pixel a crisp 2 x 2
           block), equal the native headless run's --frames N --screenshot
           PNG pixel for pixel (the same engine; an independent decoder)
  keys     key codes of the manual's table (arrows 128-131, F1 145, F12
           156, Enter 13, shifted Down 161, Ctrl-A 1) reach INKEY$, and
           KEYDOWN sees a held key; examples/gameloop.bas walks forward
           on "w" presses to the hand-computed camera position
  pacing   120 FRAMEBUFFER WAITs take 2 s (60 Hz via requestAnimationFrame)
  loop     DO : LOOP keeps the page responsive (timers fire, scripts run)
           and the Stop button ends it (data-state ended, code 130); Esc
           ends a loop that does not read the keyboard
  bad      a program that does not parse, binary bytes and a 10 MB program
           give a clear message in the console panel (the statement's
           number and text and "Error : ", or the size limit), from a URL,
           from the file picker and dropped on the page, and the page runs
           the next program afterwards
  sound    PLAY TONE 440 reaches Web Audio: about a second of frames,
           not silent, 440 Hz by counting the rising zero crossings;
           PLAY WAV of a 22.05 kHz WAV written by the test reaches it
           sample for sample (the browser's decoder, at the file's rate)
           and runs its interrupt; random bytes named .wav and a MOD give
           their messages
  files    a file a program writes (OPEN ... FOR OUTPUT) survives a
           reload (IndexedDB): another program reads it back
Usage: browser_test.py BUILD_WEB RAYMITE_EXE [--fps | --bench | --shot PNG |
                                              --only test_bad,test_keys,...]
(--fps: the demo's frames a second; --bench: tests/web/bench.bas's times;
--shot: a screenshot of the page running the demo)
Exit 77 (skipped) when chromium or chromedriver is missing."""

import base64
import functools
import http.server
import json
import os
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
import zlib

FAILS = []
# The WAV the sound-file test plays: 0.5 s of 441 Hz at 22.05 kHz, mono.
WAV_N = 11025
WAV_SAMPLES = [int(16000 * __import__("math").sin(2 * 3.141592653589793 * 441 * k / 22050))
               for k in range(WAV_N)]


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        FAILS.append(what)
    return cond


# ---- PNG decoding (8-bit greyscale, RGB, palette, RGBA; no interlace) ----
def png_decode(data):
    """Returns (w, h, rows) with rows a list of lists of (r, g, b)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, plte = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, inter = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"PLTE":
            plte = chunk
        elif kind == b"IDAT":
            idat += chunk
    assert depth == 8 and inter == 0, "unsupported PNG"
    bpp = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[ctype]
    raw = zlib.decompress(idat)
    stride = w * bpp
    prev = bytearray(stride)
    rows = []
    p = 0
    for _ in range(h):
        f = raw[p]
        line = bytearray(raw[p + 1:p + 1 + stride])
        p += 1 + stride
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
        prev = line
        if ctype == 3:
            rows.append([tuple(plte[3 * v:3 * v + 3]) for v in line])
        elif ctype in (0, 4):
            rows.append([(line[i],) * 3 for i in range(0, stride, bpp)])
        else:
            rows.append([tuple(line[i:i + 3]) for i in range(0, stride, bpp)])
    return w, h, rows


# ---- a minimal WebDriver client ----
class Driver:
    def __init__(self, port):
        self.base = "http://127.0.0.1:%d" % port
        caps = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {
                "binary": shutil.which("chromium"),
                "args": ["--headless=new", "--no-sandbox", "--disable-gpu",
                         "--disable-dev-shm-usage", "--window-size=1000,820",
                         "--force-device-scale-factor=1",
                         "--autoplay-policy=no-user-gesture-required"]}}}}
        self.sid = self.call("POST", "/session", caps)["sessionId"]
        self.call("POST", "/session/%s/timeouts" % self.sid,
                  {"script": 30000, "pageLoad": 30000})

    def call(self, method, path, body=None, timeout=60):
        data = json.dumps(body).encode() if body is not None else None
        req = urllib.request.Request(self.base + path, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return json.loads(r.read())["value"]
        except urllib.error.HTTPError as e:
            raise RuntimeError("webdriver %s %s: %s" % (method, path, e.read()[:300]))

    def s(self, path):
        return "/session/%s%s" % (self.sid, path)

    def get(self, url):
        self.call("POST", self.s("/url"), {"url": url})

    def js(self, script, *args, timeout=60):
        return self.call("POST", self.s("/execute/sync"),
                         {"script": script, "args": list(args)}, timeout=timeout)

    def cdp(self, cmd, params=None):
        return self.call("POST", self.s("/goog/cdp/execute"),
                         {"cmd": cmd, "params": params or {}})

    def click(self, css):
        el = self.call("POST", self.s("/element"), {"using": "css selector", "value": css})
        eid = list(el.values())[0]
        self.call("POST", self.s("/element/%s/click" % eid), {})

    def upload(self, css, path):
        """A file chosen in <input type=file> (WebDriver's send keys)."""
        el = self.call("POST", self.s("/element"), {"using": "css selector", "value": css})
        eid = list(el.values())[0]
        self.call("POST", self.s("/element/%s/value" % eid), {"text": path})

    def quit(self):
        try:
            self.call("DELETE", self.s(""))
        except Exception:
            pass


KEYS = {  # DevTools key descriptions: key, code, Windows virtual key
    "ArrowUp": ("ArrowUp", "ArrowUp", 38), "ArrowDown": ("ArrowDown", "ArrowDown", 40),
    "ArrowLeft": ("ArrowLeft", "ArrowLeft", 37), "ArrowRight": ("ArrowRight", "ArrowRight", 39),
    "F1": ("F1", "F1", 112), "F12": ("F12", "F12", 123), "Enter": ("Enter", "Enter", 13),
    "Escape": ("Escape", "Escape", 27), "Shift": ("Shift", "ShiftLeft", 16),
    "Control": ("Control", "ControlLeft", 17),
}


def key_event(d, kind, name, modifiers=0):
    if name in KEYS:
        key, code, vk = KEYS[name]
        text = "\r" if name == "Enter" else ""
    else:  # a letter
        key, code, vk = name, "Key" + name.upper(), ord(name.upper())
        text = name if not modifiers & 2 else ""
    p = {"type": kind, "key": key, "code": code, "windowsVirtualKeyCode": vk,
         "nativeVirtualKeyCode": vk, "modifiers": modifiers}
    if kind == "keyDown" and text:
        p["text"] = text
        p["unmodifiedText"] = text
    if kind == "keyDown" and not text:
        p["type"] = "rawKeyDown"
    d.cdp("Input.dispatchKeyEvent", p)


def press(d, name, modifiers=0):
    key_event(d, "keyDown", name, modifiers)
    key_event(d, "keyUp", name, modifiers)


def wait_state(d, states, timeout=60):
    end = time.time() + timeout
    while time.time() < end:
        st = d.js("return document.body.dataset.state")
        if st in states:
            return st
        time.sleep(0.05)
    return d.js("return document.body.dataset.state")


def console_text(d):
    return d.js("return document.getElementById('console').textContent")


def canvas_rgb(d):
    b64 = d.js("""
        var c = document.getElementById('screen');
        var px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        var s = '';
        for (var i = 0; i < px.length; i += 32768)
            s += String.fromCharCode.apply(null, px.subarray(i, i + 32768));
        return [c.width, c.height, btoa(s)];""")
    w, h, raw = b64[0], b64[1], base64.b64decode(b64[2])
    return w, h, [[tuple(raw[(y * w + x) * 4:(y * w + x) * 4 + 3]) for x in range(w)]
                  for y in range(h)]


def diff_count(a, b):
    return sum(1 for ra, rb in zip(a, b) for pa, pb in zip(ra, rb) if pa != pb)


def run_page(d, site, query, states=("ended", "error"), timeout=90):
    d.get(site + "/index.html?" + query)
    return wait_state(d, states, timeout)


def load(d, site):
    d.get(site + "/index.html")
    wait_state(d, ("ended",), 30)


def run_prog(d, url, states=("ended", "error"), timeout=60):
    d.js("window.raymitePage.runUrl(arguments[0])", url)
    return wait_state(d, states, timeout)


# ---- the checks ----
def test_pixels(d, site, raymite, tmp):
    frames = 40
    ref = os.path.join(tmp, "demo.png")
    subprocess.run([raymite, "run", "--headless", "--frames", str(frames),
                    "--screenshot", ref, os.path.join(ROOT, "examples", "demo.bas")],
                   check=True, stdout=subprocess.DEVNULL)
    rw, rh, rrows = png_decode(open(ref, "rb").read())
    st = run_page(d, site, "prog=examples/demo.bas&frames=%d&scale=2" % frames)
    check(st == "ended", "demo.bas with frames=%d ends (state %s)" % (frames, st))
    check(d.js("return document.body.dataset.frames") == str(frames),
          "data-frames is %d" % frames)
    w, h, rows = canvas_rgb(d)
    check((w, h) == (rw, rh), "canvas is %dx%d like the native frame" % (rw, rh))
    n = diff_count(rows, rrows)
    check(n == 0, "canvas equals the native frame %d (%d pixels differ)" % (frames, n))
    # a real screenshot of the page: the canvas at scale 2, crisp
    rect = d.js("var r = document.getElementById('screen').getBoundingClientRect();"
                "return [r.left, r.top, r.width, r.height];")
    shot = d.cdp("Page.captureScreenshot", {"format": "png", "clip": {
        "x": rect[0], "y": rect[1], "width": rect[2], "height": rect[3], "scale": 1}})
    sw, sh, srows = png_decode(base64.b64decode(shot["data"]))
    check((sw, sh) == (2 * rw, 2 * rh), "screenshot of the canvas is %dx%d" % (sw, sh))
    bad = 0
    for y in range(min(sh, 2 * rh)):
        for x in range(min(sw, 2 * rw)):
            if srows[y][x] != rrows[y // 2][x // 2]:
                bad += 1
    check(bad == 0, "screenshot shows the native frame in 2x2 blocks (%d pixels differ)" % bad)
    # Later frames of the walk (past the door, turned, among the sprites)
    # are the native frames too. Their numbers may be one apart: the demo
    # draws on N directly once (its CLS), and a drawing on N counts as a
    # frame when a 1/60 s tick passes before the next COPY to N, which
    # depends on how long the program's setup takes in the browser's real
    # time (on the headless virtual clock it is under a tick). So page
    # frame N must equal native frame N or N - 1, the same one for both.
    offsets = []
    for later in (120, 240):
        st = run_page(d, site, "prog=examples/demo.bas&frames=%d" % later, timeout=120)
        _, _, rows = canvas_rgb(d)
        found = []
        for k in (0, 1):
            ref = os.path.join(tmp, "demo%d.png" % (later - k))
            subprocess.run([raymite, "run", "--headless", "--frames", str(later - k),
                            "--screenshot", ref, os.path.join(ROOT, "examples", "demo.bas")],
                           check=True, stdout=subprocess.DEVNULL)
            _, _, rrows = png_decode(open(ref, "rb").read())
            if diff_count(rows, rrows) == 0:
                found.append(k)
        offsets.append(found)
        check(st == "ended" and len(found) == 1,
              "page frame %d equals native frame %s (%s)" %
              (later, [later - k for k in found], st))
    check(len(offsets) == 2 and offsets[0] == offsets[1],
          "the same numbering offset at both frames (%s)" % offsets)


def test_keys(d, site):
    load(d, site)
    d.js("window.raymitePage.runUrl('tests/keys.bas')")
    wait_state(d, ("running",), 20)
    time.sleep(0.3)
    for name, mods in (("ArrowUp", 0), ("ArrowDown", 0), ("ArrowLeft", 0),
                       ("ArrowRight", 0), ("F1", 0), ("F12", 0), ("Enter", 0),
                       ("ArrowDown", 8), ("a", 2), ("x", 0)):
        press(d, name, mods)
        time.sleep(0.05)
    # hold "h": KEYDOWN(1) sees it held, then it is let go
    key_event(d, "keyDown", "h")
    time.sleep(0.3)
    key_event(d, "keyUp", "h")
    time.sleep(0.3)
    press(d, "q")
    st = wait_state(d, ("ended", "error"), 20)
    out = console_text(d)
    check(st == "ended", "keys.bas ends on q (state %s)" % st)
    want = "128 129 130 131 145 156 13 161 1 120"
    check(want in out, "key codes %s (console: %r)" % (want, out[-200:]))
    check("held 104" in out, "KEYDOWN(1) saw h held")

    # INPUT: the typed line, echoed, then the program's answer
    load(d, site)
    d.js("window.raymitePage.runUrl('tests/input.bas')")
    wait_state(d, ("running",), 20)
    time.sleep(0.3)
    for k in "bob":
        press(d, k)
    press(d, "Enter")
    st = wait_state(d, ("ended", "error"), 20)
    out = console_text(d)
    check(st == "ended" and "name? bob" in out and "hello bob!" in out,
          "INPUT reads typed keys (state %s, console %r)" % (st, out[-80:]))

    # gameloop: five presses of w from (1.5, 1.5) facing angle 0 (east):
    # x = 1.5 + 5 * 0.15 = 2.25, y stays 1.5 (the manual's RAY MOVE)
    load(d, site)
    d.js("window.raymitePage.runUrl('examples/gameloop.bas')")
    wait_state(d, ("running",), 20)
    time.sleep(0.5)
    for _ in range(5):
        press(d, "w")
        time.sleep(0.1)
    time.sleep(0.3)
    press(d, "Escape")
    st = wait_state(d, ("ended", "error"), 20)
    out = console_text(d)
    check(st == "ended", "gameloop.bas ends on Esc (state %s)" % st)
    check("camera at 2.25, 1.5" in out, "camera moved to 2.25, 1.5 (console: %r)" % out[-120:])


def test_pacing(d, site):
    # 120 FRAMEBUFFER WAITs at the device's 60 Hz: 2 s (a loaded machine may
    # miss a refresh now and then, so up to 15 % more)
    load(d, site)
    st = run_prog(d, "tests/wait.bas", ("ended", "error"), 30)
    out = console_text(d)
    import re
    m = re.search(r"waited (\d+) ms", out)
    ms = int(m.group(1)) if m else -1
    check(st == "ended" and 1950 <= ms <= 2300,
          "120 FRAMEBUFFER WAITs take %d ms (2000 at 60 Hz)" % ms)


def test_loop(d, site):
    load(d, site)
    d.js("window.raymitePage.runUrl('tests/loop.bas')")
    check(wait_state(d, ("running",), 20) == "running", "DO : LOOP runs")
    time.sleep(1.0)
    t0 = time.time()
    worst = d.js("""
        return new Promise(function (done) {
            var worst = 0, n = 0, last = performance.now();
            function tick() {
                var t = performance.now();
                worst = Math.max(worst, t - last); last = t;
                if (++n < 20) setTimeout(tick, 0); else done(worst);
            }
            setTimeout(tick, 0);
        });""", timeout=20)
    took = time.time() - t0
    # blocked, the script would not return before Stop; the bound leaves
    # room for a loaded machine (the slice is 8 ms: gaps are ~10-20 ms)
    check(worst < 250 and took < 5,
          "page responsive during DO : LOOP (worst timer gap %.1f ms, script %.2f s)" % (worst, took))
    check(d.js("return document.body.dataset.state") == "running", "still running")
    d.click("#stop")
    st = wait_state(d, ("ended", "error"), 5)
    check(st == "ended" and d.js("return document.body.dataset.code") == "130",
          "Stop ends it (state %s)" % st)
    d.js("window.raymitePage.runUrl('tests/loop.bas')")
    wait_state(d, ("running",), 20)
    time.sleep(0.5)
    press(d, "Escape")
    st = wait_state(d, ("ended", "error"), 5)
    check(st == "ended", "Esc ends a loop that does not read keys (state %s)" % st)


# What the console must say for each bad program: the statement's number
# and text as the test programs have them (syntax.bas's third line; the
# first "line" of the binary bytes) and the firmware's "Error : " report,
# or the page's size limit.
BAD = (("syntax.bas", ("[3] FOR i = 1 TO", "Error : ")),
       ("binary.bas", ("[1] ", "Error : ")),
       ("huge.bas", ("huge.bas is 10485", "bytes: programs are limited to 1048576 bytes")))


def still_usable(d, after):
    """The page runs a good program after a bad one, and Esc ends it."""
    st = run_prog(d, "examples/quickstart.bas", ("running",), 20)
    press(d, "Escape")
    st = wait_state(d, ("ended", "error"), 10)
    check(st == "ended" and d.js("return document.getElementById('run').disabled") is False,
          "the page runs quickstart.bas after %s" % after)


def test_bad(d, site):
    load(d, site)
    cases = [("tests/" + n, want) for n, want in BAD] + [("tests/missing.bas", ("cannot load",))]
    for url, want in cases:
        st = run_prog(d, url)
        out = console_text(d)
        check(st == "error" and all(w in out for w in want),
              "%s: state %s, console says %r" % (url, st, out[:120]))
        still_usable(d, url)


def test_bad_local(d, site, site_dir):
    """The same programs opened from the user's disk: the file picker, and
    a drop onto the page (a DataTransfer made in the page)."""
    load(d, site)
    for name, want in BAD:
        path = os.path.join(os.path.abspath(site_dir), "tests", name)
        d.js("document.body.dataset.state = 'test'")
        d.upload("#file", path)
        st = wait_state(d, ("error", "ended"), 60)
        out = console_text(d)
        check(st == "error" and all(w in out for w in want),
              "Open... %s: state %s, console says %r" % (name, st, out[:120]))
        still_usable(d, "Open... " + name)
    for name, want in BAD:
        d.js("document.body.dataset.state = 'test'")
        d.js("""var url = arguments[0], name = arguments[1];
                fetch(url).then(function (r) { return r.arrayBuffer(); }).then(function (b) {
                  var dt = new DataTransfer();
                  dt.items.add(new File([b], name));
                  document.body.dispatchEvent(new DragEvent('drop',
                      {dataTransfer: dt, bubbles: true, cancelable: true}));
                });""", "tests/" + name, name)
        st = wait_state(d, ("error", "ended"), 60)
        out = console_text(d)
        check(st == "error" and all(w in out for w in want),
              "drop %s: state %s, console says %r" % (name, st, out[:120]))
        still_usable(d, "drop " + name)


def test_sound(d, site):
    load(d, site)
    st = run_prog(d, "tests/tone.bas", ("ended", "error"), 30)
    stats = d.js("var s = Module.raymite.audioStats;"
                 "return [s.frames, s.peak, s.left];")
    frames, peak, left = stats
    # the span that sounds (the context may start a little late); rising
    # zero crossings from the first to the last one, over their distance
    ups = [i for i in range(1, len(left)) if left[i - 1] < 0 <= left[i]]
    hz = (len(ups) - 1) * 44100.0 / (ups[-1] - ups[0]) if len(ups) > 100 else 0
    check(st == "ended" and frames >= 44100 * 0.9 and peak > 0.05,
          "PLAY TONE reaches Web Audio (%s, %d frames, peak %.2f)" % (st, frames, peak))
    check(len(ups) > 100 and abs(hz - 440) < 5,
          "the tone is 440 Hz (%.1f Hz over %d periods)" % (hz, len(ups) - 1))


def test_sound_files(d, site, site_dir):
    """PLAY WAV in the page (the browser's own decoder): a 22.05 kHz mono
    WAV written here is heard sample for sample (each sample held for two
    frames, scaled by PLAY VOLUME 100: trunc(s * 2000 / 2048)), its end
    runs the interrupt; a WAV of random bytes is "Load failed", a MOD says
    that the browser version has no MOD player."""
    t = os.path.join(os.path.abspath(site_dir), "tests")
    load(d, site)
    d.js("var s = Module.raymite.audioStats; s.frames = 0; s.peak = 0; s.left.length = 0;")
    press(d, "Shift")  # a key: the browser starts Web Audio after a gesture
    d.js("document.body.dataset.state = 'test'")
    d.upload("#file", os.path.join(t, "wavplay.bas") + "\n" + os.path.join(t, "wavtone.wav"))
    st = wait_state(d, ("error", "ended"), 60)
    out = console_text(d)
    left = d.js("return Module.raymite.audioStats.left.slice(0)")
    check(st == "ended" and "interrupt 1" in out, "PLAY WAV in the page: %s, %r" % (st, out[-80:]))
    first = next((i for i, v in enumerate(left) if v != 0), None)
    want = []
    for k in range(WAV_N):
        v = int(WAV_SAMPLES[k] * 2000 / 2048)
        want += [v, v]
    got = left[first:first + 4000] if first is not None else []
    # the sine's first sample is 0: the first sound is sample 1
    check(first is not None and got == want[2:4002],
          "the WAV's samples reach Web Audio unchanged, each held twice (first at %s)" % first)
    for name, data, want_text in (("noise.wav", None, "Load failed"),
                                  ("song.mod", None, "MOD files cannot be played in the browser"),
                                  ("fast.wav", None, "Max 88200KHz sample rate")):
        d.js("document.body.dataset.state = 'test'")
        prog = "bad_fast.bas" if name == "fast.wav" else "bad_" + name.split(".")[1] + ".bas"
        d.upload("#file", os.path.join(t, prog) + "\n" + os.path.join(t, name))
        st = wait_state(d, ("error", "ended"), 60)
        out = console_text(d)
        check(st == "error" and want_text in out, "PLAY of %s: %s, %r" % (name, st, out[-100:]))
        still_usable(d, "PLAY of " + name)


def test_files(d, site):
    # a BASIC program writes a file (OPEN ... FOR OUTPUT); after a reload
    # another reads it back
    load(d, site)
    d.js("try { Module.FS.unlink('/sd/score.txt'); } catch (e) {}")
    st = run_prog(d, "tests/save.bas")
    check(st == "ended" and "saved" in console_text(d), "save.bas writes score.txt (%s)" % st)
    time.sleep(0.5)  # the page saves the folder when a program ends
    load(d, site)
    st = run_prog(d, "tests/load.bas")
    out = console_text(d)
    check(st == "ended" and "read: high score 4711" in out,
          "the file survives a reload (IndexedDB): %r" % out[-60:])


def measure_bench(d, site):
    for _ in range(5):
        st = run_page(d, site, "prog=tests/bench.bas", ("ended", "error"), 120)
        print("bench.bas (%s): %s" % (st, console_text(d).strip().replace("\n", ", ")))


def page_shot(d, site, path):
    run_page(d, site, "prog=examples/demo.bas&scale=2", ("running",), 30)
    time.sleep(4)
    shot = d.cdp("Page.captureScreenshot", {"format": "png"})
    with open(path, "wb") as f:
        f.write(base64.b64decode(shot["data"]))
    print("wrote", path)


def measure_fps(d, site):
    st = run_page(d, site, "prog=examples/demo.bas", ("running",), 30)
    time.sleep(1)
    f0, t0 = int(d.js("return document.body.dataset.frames")), time.time()
    time.sleep(10)
    f1, t1 = int(d.js("return document.body.dataset.frames")), time.time()
    print("demo.bas in headless Chromium: %.1f frames/s (%s)" % ((f1 - f0) / (t1 - t0), st))


ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


def write_test_programs(site_dir):
    t = os.path.join(site_dir, "tests")
    os.makedirs(t, exist_ok=True)
    src = os.path.join(ROOT, "tests", "web")
    for n in ("keys.bas", "loop.bas", "syntax.bas", "bench.bas", "input.bas", "tone.bas",
              "save.bas", "load.bas", "wait.bas"):
        shutil.copy(os.path.join(src, n), t)
    with open(os.path.join(t, "binary.bas"), "wb") as f:
        f.write(bytes((i * 7919 + 13) % 256 for i in range(5000)))
    import math
    import wave
    w = wave.open(os.path.join(t, "wavtone.wav"), "wb")
    w.setnchannels(1)
    w.setsampwidth(2)
    w.setframerate(22050)
    w.writeframes(b"".join(struct.pack("<h", v) for v in WAV_SAMPLES))
    w.close()
    with open(os.path.join(t, "wavplay.bas"), "w") as f:
        f.write('PLAY WAV "wavtone", done\nPAUSE 1500\nPRINT "interrupt"; n\nEND\n'
                'SUB done\n  n = n + 1\nEND SUB\n')
    with open(os.path.join(t, "noise.wav"), "wb") as f:
        f.write(bytes((i * 48271 + 7) % 251 for i in range(20000)))
    with open(os.path.join(t, "bad_wav.bas"), "w") as f:
        f.write('PLAY WAV "noise"\nPAUSE 100\n')
    w = wave.open(os.path.join(t, "fast.wav"), "wb")  # 96 kHz: over the device's limit
    w.setnchannels(1)
    w.setsampwidth(2)
    w.setframerate(96000)
    w.writeframes(b"\0\1" * 960)
    w.close()
    with open(os.path.join(t, "bad_fast.bas"), "w") as f:
        f.write('PLAY WAV "fast"\nPAUSE 100\n')
    with open(os.path.join(t, "song.mod"), "wb") as f:
        f.write(b"\0" * 1080 + b"M.K." + b"\0" * 1024)
    with open(os.path.join(t, "bad_mod.bas"), "w") as f:
        f.write('PLAY MODFILE "song"\nPAUSE 100\n')
    with open(os.path.join(t, "huge.bas"), "w") as f:
        line = "x = 1 ' a 10 MB program\n"
        f.write(line * (10 * 1024 * 1024 // len(line) + 1))


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    site_dir, raymite = sys.argv[1], sys.argv[2]
    if not (shutil.which("chromium") and shutil.which("chromedriver")):
        print("browser_test: chromium or chromedriver missing: skipped")
        return 77
    if not os.path.exists(os.path.join(site_dir, "raymite.wasm")):
        print("browser_test: no %s/raymite.wasm (make web)" % site_dir)
        return 1
    write_test_programs(site_dir)
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *a):
            pass
    handler = functools.partial(Quiet, directory=site_dir)
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", free_port()), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    site = "http://127.0.0.1:%d" % httpd.server_address[1]
    dport = free_port()
    drv = subprocess.Popen(["chromedriver", "--port=%d" % dport],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    d = None
    try:
        for _ in range(100):
            try:
                urllib.request.urlopen("http://127.0.0.1:%d/status" % dport, timeout=1)
                break
            except Exception:
                time.sleep(0.1)
        d = Driver(dport)
        with tempfile.TemporaryDirectory() as tmp:
            if "--fps" in sys.argv:
                measure_fps(d, site)
                return 0
            if "--shot" in sys.argv:
                page_shot(d, site, sys.argv[sys.argv.index("--shot") + 1])
                return 0
            if "--bench" in sys.argv:
                measure_bench(d, site)
                return 0
            tests = (test_pixels, test_keys, test_pacing, test_loop, test_bad, test_bad_local,
                     test_sound, test_sound_files, test_files)
            if "--only" in sys.argv:  # --only test_bad,test_keys
                names = sys.argv[sys.argv.index("--only") + 1].split(",")
                tests = [t for t in tests if t.__name__ in names]
            for t in tests:
                try:
                    if t is test_pixels:
                        t(d, site, raymite, tmp)
                    elif t in (test_bad_local, test_sound_files):
                        t(d, site, site_dir)
                    else:
                        t(d, site)
                except Exception as e:  # a check that could not run fails
                    check(False, "%s: %s" % (t.__name__, e))
    finally:
        if d:
            d.quit()
        drv.terminate()
        drv.wait()
        httpd.shutdown()
    print("browser_test: %d failed" % len(FAILS) if FAILS else "browser_test: all passed")
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main())
