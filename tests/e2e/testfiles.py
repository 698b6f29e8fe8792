"""testfiles.py NAME RAYMITE OUTDIR MAKE_FIXTURES - one game or demo of the
firmware's own Testfiles/ run headless with scripted keys (docs/games.md).

The programs are the firmware's, so they are not copied into this tree:
each is read from the firmware's git repository named by $FIRMWARE_GIT (a
bare clone of UKTailwind/PicoMite; CMake's RAYMITE_FIRMWARE_GIT) into a
fresh folder, which becomes drive B: (the program's own files beside it)
and, with a second folder, drive A:. Without that repository the test is
skipped (exit status 77), saying so.

Every run: exit status 0, nothing on stderr but --report's line, no
"Error" in stdout, and for the endless games the frame count reached
(`--frames 600`, the report saying "--frames reached"). Then a check of
what the program itself does, worked out from its source, not from
raymite's output: a score it prints after a scripted route, pixels of a
frame computed independently (example.bas's walls by a DDA written here),
a message drawn at the end of a route through the level."""
import math
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import png_read  # noqa: E402

NAME, RAYMITE, OUT, FIXTURES = sys.argv[1:5]
GIT = os.environ.get("FIRMWARE_GIT", "")
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def check(cond, msg):
    if not cond:
        fail(msg)
    return cond


def firmware_file(path):
    r = subprocess.run(["git", "-C", GIT, "show", "HEAD:" + path],
                       capture_output=True)
    return r.stdout if r.returncode == 0 else None


def setup(prog):
    """A fresh folder with Testfiles/<prog> in it; None (skip) without the
    repository."""
    if not GIT or not os.path.isdir(GIT):
        return None
    text = firmware_file("Testfiles/" + prog)
    if text is None:
        return None
    d = os.path.join(OUT, NAME)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(os.path.join(d, "A"))
    with open(os.path.join(d, prog), "wb") as f:
        f.write(text)
    return d


def run(d, prog, keys="", frames=0, shot=None, extra=(), tag="run"):
    """Runs prog in d; returns (stdout, report dict). Checks the exit
    status, stderr and stdout for errors."""
    cmd = [RAYMITE, "--headless", "--report", "--seed", "1",
           "--drive", "A=" + os.path.join(d, "A"), "--timeout", "100"]
    if frames:
        cmd += ["--frames", str(frames)]
    # a program that should end but waits for ever stops within seconds
    # of wall time, and the check of why it ended fails
    cmd += ["--seconds", "600"]
    if keys:
        cmd += ["--keys", keys]
    if shot:
        cmd += ["--screenshot", os.path.join(d, shot)]
    cmd += list(extra) + [prog]
    r = subprocess.run(cmd, cwd=d, capture_output=True, text=True,
                       errors="replace")
    out, err = r.stdout, r.stderr
    check(r.returncode == 0, f"{tag}: exit status {r.returncode}\n{out[-800:]}\n{err}")
    m = re.search(r"raymite: report: (\d+) frames, (\d+) statements, "
                  r"([0-9.]+) s clock, (.*)", err)
    rep = {"frames": -1, "statements": 0, "clock": 0.0, "why": "?"}
    if check(m, f"{tag}: no report line on stderr: {err!r}"):
        rep = {"frames": int(m.group(1)), "statements": int(m.group(2)),
               "clock": float(m.group(3)), "why": m.group(4)}
    other = [ln for ln in err.splitlines() if not ln.startswith("raymite: report:")]
    check(not other, f"{tag}: stderr: {other}")
    check("Error" not in out, f"{tag}: an error in stdout: {out[-800:]}")
    print(f"{tag}: {rep['frames']} frames, {rep['statements']} statements, "
          f"{rep['clock']} s clock, {rep['why']}")
    return out, rep


def reaches_600(d, prog, keys, **kw):
    out, rep = run(d, prog, keys, frames=600, tag="600 frames", **kw)
    check(rep["frames"] == 600 and rep["why"] == "--frames reached",
          f"600 frames: the run ended after {rep['frames']} frames ({rep['why']})")
    return out, rep


def keys_at(tick, names, step=0):
    """Key items: names pressed from tick on, `step` ticks apart (0: all
    queued at the same tick, one INKEY$ each)."""
    return " ".join(f"{tick + i * step}:{k}" for i, k in enumerate(names))


def final_score(out):
    m = re.search(r"Final score:\s*(-?\d+)", out)
    return int(m.group(1)) if m else None


# ---------------------------------------------------------------- programs

def breakout(d):
    # SPACE at the title, SPACE launches the ball; the paddle keeps still.
    keys = "1:SPACE 3:SPACE"
    reaches_600(d, "Breakout.bas", keys)
    # The ball leaves the paddle upwards into eight full-width rows of
    # bricks (the program's map), so by the time Q quits at least one
    # brick (1 point each) is gone.
    out, rep = run(d, "Breakout.bas", keys + " 20:Q", tag="quit")
    check(rep["why"] == "the program ended", f"quit: {rep['why']}")
    check("Thanks for playing!" in out, "quit: no 'Thanks for playing!'")
    s = final_score(out)
    check(s is not None and s >= 1, f"quit: final score {s}, expected >= 1")
    check(rep["frames"] >= 600, f"quit: only {rep['frames']} frames before Q")


def platform(d):
    # From the start (x 32) 42 steps of 2 px right put the player on the
    # ladder (tile column 7), 60 climbs of 1.5 px reach its top, 12 steps
    # left walk onto the brick ledge and take its coin (100 points).
    route = (["SPACE"] + ["RIGHT"] * 42 + ["UP"] * 60 + ["LEFT"] * 12)
    keys = keys_at(1, route[:1]) + " " + keys_at(3, route[1:])
    reaches_600(d, "Platform.bas", keys)
    out, rep = run(d, "Platform.bas", keys + " 30:Q", tag="quit")
    check(rep["why"] == "the program ended", f"quit: {rep['why']}")
    s = final_score(out)
    check(s == 100, f"quit: final score {s}, expected 100 (one coin)")


def example(d):
    # Each D turns the view by 0.1 rad and redraws once: 600 of them, a
    # redraw (one frame) each, 4 ticks apart. The first frame is the
    # program's CLS RGB(cyan) on N, the second its first view, so the
    # 600th shows the view after 598 turns.
    n = 600
    reaches_600(d, "example.bas", keys_at(2, ["D"] * n, 4), shot="last.png")
    w, h, px = png_read.read(os.path.join(d, "last.png"))
    check((w, h) == (320, 240), f"size {w}x{h}")
    # That frame computed here from the program's map and formulas: the
    # wall's extent and shade in every column.
    src = open(os.path.join(d, "example.bas"), encoding="latin-1").read()
    rows = re.findall(r'^Data "([01]+)"', src, re.M)
    grid = [[int(c) for c in r + "1"] for r in rows]
    pxp, pyp, dx, dy, plx, ply, rot = 26.5, 45.5, 1.0, 0.5, 0.0, 0.66, 0.1
    for _ in range(598):
        odx = dx
        dx = dx * math.cos(rot) - dy * math.sin(rot)
        dy = odx * math.sin(rot) + dy * math.cos(rot)
        opx = plx
        plx = plx * math.cos(rot) - ply * math.sin(rot)
        ply = opx * math.sin(rot) + ply * math.cos(rot)
    scrw, scrh = 320 * .75, 240 * .75
    checked = 0
    for x in range(0, int(scrw), 2):
        cam = 2 * x / scrw - 1
        rdx, rdy = dx + plx * cam, dy + ply * cam
        mx, my = int(pxp), int(pyp)
        ddx = 1e30 if rdx == 0 else abs(1 / rdx)
        ddy = 1e30 if rdy == 0 else abs(1 / rdy)
        sx, sdx = (-1, (pxp - mx) * ddx) if rdx < 0 else (1, (mx + 1 - pxp) * ddx)
        sy, sdy = (-1, (pyp - my) * ddy) if rdy < 0 else (1, (my + 1 - pyp) * ddy)
        while True:
            if sdx < sdy:
                sdx += ddx; mx += sx; side = 0
            else:
                sdy += ddy; my += sy; side = 1
            if grid[my][mx] > 0:
                break
        dist = max(sdx - ddx if side == 0 else sdy - ddy, 0.1)
        lh = int(scrh / dist)
        ys = scrh / 2 - lh / 2
        top, bot = math.ceil(ys) + 1, math.floor(ys + lh) - 2
        for xx in (x, x + 1):
            if bot >= top:
                for y in (top, (top + bot) // 2, bot):
                    if 0 <= y < scrh:
                        r, g, b = px(xx, y)
                        want = "bright" if side == 0 else "dark"
                        got = ("bright" if (r, g, b) == (0, 255, 0) else
                               "dark" if r == 0 and b == 0 and 0 < g < 255 else
                               f"{r:02X}{g:02X}{b:02X}")
                        checked += 1
                        check(got == want, f"column {xx} row {y}: {got} wall, "
                              f"expected {want} (height {lh})")
            if top - 3 >= 0:
                r, g, b = px(xx, top - 3)
                check(b > 0 and r == 0, f"column {xx} row {top - 3}: "
                      f"{r:02X}{g:02X}{b:02X} is not the ceiling")
    check(checked > 200, f"only {checked} wall pixels checked")


def bginterrupt(d):
    # 600 frames: RIGHT / LEFT in turn, a redraw each, the player kept in
    # the top-left corner away from every obstacle and coin.
    wiggle = ["RIGHT", "LEFT"] * 300
    reaches_600(d, "bginterrupt_demo.bas", keys_at(2, wiggle, 1))
    # A route worked out from the program's coordinates (5 px a key, the
    # player 20 x 20 from (20, 20)): coins at (95,60), (200,60), (150,145),
    # (95,165), (200,165) and the goal at (150,195), never touching a red
    # box: 5 x 10 + 50 = 100 points, "YOU WIN!" drawn in green.
    route = (["RIGHT"] * 15 + ["DOWN"] * 8 + ["RIGHT"] * 21 + ["DOWN"] * 17 +
             ["LEFT"] * 10 + ["LEFT"] * 11 + ["DOWN"] * 4 + ["RIGHT"] * 21 +
             ["LEFT"] * 10 + ["DOWN"] * 6)
    out, rep = run(d, "bginterrupt_demo.bas", keys_at(2, route, 1),
                   shot="end.png", tag="route")
    check(rep["why"] == "the program ended", f"route: {rep['why']}")
    w, h, px = png_read.read(os.path.join(d, "end.png"))
    box = [px(x, y) for x in range(102, 218) for y in range(102, 138)]
    green = sum(1 for c in box if c == (0, 255, 0))
    red = sum(1 for c in box if c == (255, 0, 0))
    check(green > 50 and red == 0,
          f"route: {green} green and {red} red pixels in the end box, "
          "expected YOU WIN! in green")


def brownian(d):
    # 64 sprites moving and bouncing; the loop prints TIMER (the ms the
    # frame took) after each FRAMEBUFFER COPY, so 599 lines come before
    # the 600th copy ends the run, each a positive number.
    out, rep = reaches_600(d, "brownian_bg_demo.bas", "", shot="last.png")
    check(rep["statements"] > 600 * 64 * 5, "fewer statements than 64 sprites a frame take")
    nums = [ln for ln in out.splitlines() if ln.strip()]
    check(len(nums) == 599, f"{len(nums)} TIMER lines, expected 599")
    check(all(re.fullmatch(r"\s*[0-9.]+", ln) and float(ln) > 0 for ln in nums),
          "a TIMER line that is not a positive number")
    # (Its MODE 2 is commented out: in MODE 1, 640 x 480 with one bit a
    # pixel, every colour it uses is foreground, so its frames are white.)
    _, _, a = png_read.read(os.path.join(d, "last.png"))
    check(a(320, 240) == (255, 255, 255), f"centre pixel {a(320, 240)}")


def raycaster(d):
    out, rep = reaches_600(d, "raycaster_demo.bas", "")
    # ESC after those frames (the clock then past their 30 s) ends it
    t = int(rep["clock"] * 60) + 30
    out, rep2 = run(d, "raycaster_demo.bas", f"{t}:ESC", tag="esc")
    check(rep2["why"] == "the program ended", f"esc: {rep2['why']}")
    check("Raycaster demo ended." in out, "esc: no 'Raycaster demo ended.'")
    check(rep2["frames"] >= 600, f"esc: {rep2['frames']} frames")


def demo(d):
    # demo.bas starts with PLAY MODFILE "b:mario.mod", which Testfiles/
    # does not have: our own small MOD (tests/audio/make_fixtures.c) is
    # put there in its place.
    if FIXTURES == "none":
        print("SKIP: no MOD fixture tool (tests/audio not built)")
        sys.exit(77)
    fx = os.path.join(d, "fx")
    os.makedirs(fx)
    r = subprocess.run([FIXTURES, fx], capture_output=True, text=True)
    if not check(r.returncode == 0, f"fixtures: {r.stdout}{r.stderr}"):
        return
    shutil.copy(os.path.join(fx, "song.mod"), os.path.join(d, "mario.mod"))
    reaches_600(d, "demo.bas", "", shot="last.png")
    run(d, "demo.bas", "", frames=300, shot="mid.png", tag="300 frames")
    _, _, a = png_read.read(os.path.join(d, "last.png"))
    _, _, b = png_read.read(os.path.join(d, "mid.png"))
    moved = sum(1 for x in range(320) for y in range(240) if a(x, y) != b(x, y))
    check(moved > 50, f"only {moved} pixels differ between frames 300 and 600")


def mandelbrot(d):
    # a demo that ends by itself after its views
    out, rep = run(d, "MandelbrotTest.bas", "", tag="to the end")
    check("Mandelbrot demo complete!" in out, "no 'Mandelbrot demo complete!'")
    check(rep["why"] == "the program ended", rep["why"])
    check(rep["frames"] >= 5, f"{rep['frames']} frames")


def play_sample(d):
    # a sound demo: no frames, the tune to its end, sound in the WAV
    wav = os.path.join(d, "out.wav")
    out, rep = run(d, "play_sample_demo.bas", "", extra=["--record-audio", wav],
                   tag="to the end")
    check("Tune complete." in out, "no 'Tune complete.'")
    check(rep["why"] == "the program ended", rep["why"])
    data = open(wav, "rb").read()[44:]
    loud = sum(1 for i in range(0, len(data) - 1, 200)
               if abs(int.from_bytes(data[i:i + 2], "little", signed=True)) > 500)
    check(loud > 100, f"only {loud} loud samples in the WAV")


def tilemap(d):
    # TILEMAP's own test program: every test passes, to its end. Q every
    # second answers its "press a key" waits and quits its interactive
    # demos (arrow keys, Q = quit).
    out, rep = run(d, "TilemapTest.bas", keys_at(60, ["Q"] * 40, 60), tag="to the end")
    check(rep["why"] == "the program ended", rep["why"])
    check("FAIL" not in out, "a FAIL line: " + "; ".join(
        ln for ln in out.splitlines() if "FAIL" in ln))
    check(out.count("PASS") >= 10, f"{out.count('PASS')} PASS lines")


PROGRAMS = {
    "Breakout": ("Breakout.bas", breakout),
    "Platform": ("Platform.bas", platform),
    "example": ("example.bas", example),
    "bginterrupt_demo": ("bginterrupt_demo.bas", bginterrupt),
    "brownian_bg_demo": ("brownian_bg_demo.bas", brownian),
    "raycaster_demo": ("raycaster_demo.bas", raycaster),
    "demo": ("demo.bas", demo),
    "MandelbrotTest": ("MandelbrotTest.bas", mandelbrot),
    "play_sample_demo": ("play_sample_demo.bas", play_sample),
    "TilemapTest": ("TilemapTest.bas", tilemap),
}

prog, fn = PROGRAMS[NAME]
d = setup(prog)
if d is None:
    print(f"SKIP: Testfiles/{prog} not found: set RAYMITE_FIRMWARE_GIT (CMake) "
          f"or FIRMWARE_GIT to a clone of the firmware (now {GIT!r})")
    sys.exit(77)
fn(d)
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("ok")
