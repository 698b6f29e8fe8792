#!/usr/bin/env python3
"""tests/pixels/editions.py RAYMITE: the editions (--edition vga | hdmi |
picocalc, --resolution) and their display modes.

Where the expectations come from (none from raymite's output):
- sizes: the main manual's "Graphics Functions / Supported Hardware" tables
  and the MODE entries (VGA MODE 1-3, HDMI MODE 1-5 at each OPTION
  RESOLUTION), typed in below by hand; 800x480 and 1024x600 from the
  firmware's graphics/Screens.h sizes; the start-up font of each mode
  (font 7 = 6 pixels wide in the half-size modes, font 1 = 8 otherwise,
  font 3 = 16 at HDMI 1280x720 / 1024x768) from the firmware's setmode().
- colours: the firmware's conversions, written here as plain bit rules:
  RGB332 keeps the top 3 bits of red and green and 2 of blue, RGB555 the
  top 5 of each, RGB565 5/6/5; PIXEL() reads the kept bits back with the
  low bits 0 (graphics/Draw.c ReadBuffer256 / ReadBuffer555, the ST7796S
  read-back in SPI-LCD.c); the screen shows RGB332 through the HDMI
  build's default map (levels 00 24 49 6D 92 B6 DB FF and 00 55 AA FF),
  RGB555 / RGB565 with each field's bits repeated into the low ones.
- shapes: fwdraw.py's model of the firmware's drawing, storing the format's
  values instead of RGB121.
- errors: the firmware's texts (cmd_mode's range, setmode()'s `Mode not
  available in this resolution`, SSD1963.c's `Invalid Display` for MODE on
  an SPI panel, cmd_resolution's `Invalid resolution`).
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fwdraw  # noqa: E402
from run_pixels import decode_png_rgb  # noqa: E402

LEV3 = [0x00, 0x24, 0x49, 0x6D, 0x92, 0xB6, 0xDB, 0xFF]
LEV2 = [0x00, 0x55, 0xAA, 0xFF]
PAL16 = [(0, 0, 0), (0, 0, 255), (0, 0x55, 0), (0, 0x55, 255), (0, 0xAA, 0),
         (0, 0xAA, 255), (0, 255, 0), (0, 255, 255), (255, 0, 0), (255, 0, 255),
         (255, 0x55, 0), (255, 0x55, 255), (255, 0xAA, 0), (255, 0xAA, 255),
         (255, 255, 0), (255, 255, 255)]


def split(c):
    return (c >> 16) & 255, (c >> 8) & 255, c & 255


def join(r, g, b):
    return (r << 16) | (g << 8) | b


def rep(v, bits):  # a field of `bits` bits widened to 8 by repetition
    out, have = 0, 0
    while have < 8:
        out = (out << bits) | v
        have += bits
    return out >> (have - 8)


FORMATS = {
    # name: (store, read back, show)
    "332": (lambda c: (split(c)[0] >> 5, split(c)[1] >> 5, split(c)[2] >> 6),
            lambda t: join(t[0] << 5, t[1] << 5, t[2] << 6),
            lambda t: join(LEV3[t[0]], LEV3[t[1]], LEV2[t[2]])),
    "555": (lambda c: (split(c)[0] >> 3, split(c)[1] >> 3, split(c)[2] >> 3),
            lambda t: join(t[0] << 3, t[1] << 3, t[2] << 3),
            lambda t: join(rep(t[0], 5), rep(t[1], 5), rep(t[2], 5))),
    "565": (lambda c: (split(c)[0] >> 3, split(c)[1] >> 2, split(c)[2] >> 3),
            lambda t: join(t[0] << 3, t[1] << 2, t[2] << 3),
            lambda t: join(rep(t[0], 5), rep(t[1], 6), rep(t[2], 5))),
    "121": (fwdraw.rgb121, None, lambda v: join(*PAL16[v])),
}

# (edition args, mode, MM.HRES, MM.VRES, MM.INFO(FONTWIDTH)) from the manual
SIZES = []
for res, half, full3 in [((640, 480), (320, 240), None), ((720, 400), (360, 200), None),
                         ((800, 600), (400, 300), None), ((848, 480), (424, 240), None)]:
    for ed in ("vga", "hdmi"):
        a = ["--edition", ed, "--resolution", "%dx%d" % res]
        SIZES += [(a, 1, res[0], res[1], 8), (a, 2, half[0], half[1], 6),
                  (a, 3, res[0], res[1], 8)]
        if ed == "hdmi":
            SIZES.append((a, 5, half[0], half[1], 6))
            if res in ((640, 480), (720, 400)):
                SIZES.append((a, 4, half[0], half[1], 6))
for res, quarter, half, f1 in [((1280, 720), (320, 180), (640, 360), 16),
                               ((1024, 768), (256, 192), (512, 384), 16),
                               ((1024, 600), (256, 150), (512, 300), 8),
                               ((800, 480), (400, 240), (800, 480), 8)]:
    a = ["--edition", "hdmi", "--resolution", "%dx%d" % res]
    SIZES += [(a, 1, res[0], res[1], f1), (a, 2, quarter[0], quarter[1], 6),
              (a, 3, half[0], half[1], 8), (a, 5, quarter[0], quarter[1], 6)]

ERRORS = [
    (["--edition", "vga"], "MODE 4", "Error : 4 is invalid (valid is 1 to 3)"),
    (["--edition", "hdmi"], "MODE 6", "Error : 6 is invalid (valid is 1 to 5)"),
    (["--edition", "hdmi", "--resolution", "800x600"], "MODE 4",
     "Error : Mode not available in this resolution"),
    (["--edition", "hdmi", "--resolution", "1280x720"], "MODE 4",
     "Error : Mode not available in this resolution"),
    (["--edition", "picocalc"], "MODE 1", "Error : Invalid Display"),
    (["--edition", "vga"], "RESOLUTION 640", "Error : Unknown command"),
    (["--edition", "hdmi"], "RESOLUTION 999", "Error : Invalid resolution"),
    (["--edition", "hdmi"], "RESOLUTION 800, 315000", "Error : Invalid syntax"),
    (["--edition", "hdmi"], "RESOLUTION 640, 300000", "Error : Invalid speed"),
    (["--edition", "picocalc"], "FRAMEBUFFER WRITE L",
     "Error : Layer buffer not created"),
]

COLOURS = [0xFFFFFF, 0x000000, 0x123456, 0x89ABCD, 0xFF8000, 0x07E0F8, 0xFEFDFC,
           0x010203, 0x808080, 0x3F7FBF]


def run(exe, args, text, tmp, shot=None):
    bas = os.path.join(tmp, "t.bas")
    with open(bas, "w") as f:
        f.write(text)
    cmd = [exe, "--headless"] + args + ([ "--screenshot", shot] if shot else []) + [bas]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    return r.returncode, r.stdout + r.stderr


def shapes(s):
    """The drawing both sides do: fwdraw.Screen s, and the BASIC lines."""
    s.rect(0, 0, s.w - 1, s.h - 1, 0x204060)
    s.box(10, 10, 60, 30, 3, 0xFF8000, 0x3F7FBF)
    s.circle(150, 70, 40, 2, 1.0, 0x00FF00, 0x89ABCD)
    s.line(5, 150, 300, 100, 1, 0xFEFDFC)
    s.line(20, 120, 200, 170, 4, 0x123456)
    s.circle(300, 200, 30, 1, 1.0, 0xFFFFFF, -1)
    return ["CLS &H204060", "BOX 10, 10, 60, 30, 3, &HFF8000, &H3F7FBF",
            "CIRCLE 150, 70, 40, 2, 1, &H00FF00, &H89ABCD",
            "LINE 5, 150, 300, 100, 1, &HFEFDFC", "LINE 20, 120, 200, 170, 4, &H123456",
            "CIRCLE 300, 200, 30, 1, 1, &HFFFFFF"]


def main():
    exe = sys.argv[1]
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        # sizes and fonts per mode and resolution
        for args, mode, w, h, fw in SIZES:
            rc, out = run(exe, args, "MODE %d\nPRINT MM.HRES; MM.VRES; MM.INFO(FONTWIDTH)\n" % mode, tmp)
            want = " %d %d %d" % (w, h, fw)
            if rc != 0 or out.strip("\n").split("\n")[-1] != want:
                bad += 1
                print("size %s MODE %d: got %r want %r" % (" ".join(args), mode, out, want))
        # the start-up display of each edition (no MODE)
        for args, want in [([], "PicoMiteVGA 640 480"), (["--edition", "hdmi"], "PicoMiteHDMI 640 480"),
                           (["--edition", "picocalc"], "PicoMite 320 320"),
                           (["--edition", "lcd", "--resolution", "480x320"], "PicoMite 480 320")]:
            rc, out = run(exe, args, 'PRINT MM.DEVICE$ + " " + STR$(MM.HRES) + " " + STR$(MM.VRES)\n'
                          'IF MM.INFO(DEVICE) <> MM.DEVICE$ THEN ERROR "device"\n', tmp)
            if rc != 0 or out.split("\n")[-2] != want:
                bad += 1
                print("boot %s: got %r want %r" % (args, out, want))
        # RESOLUTION switches live (HDMI) and starts MODE 1
        rc, out = run(exe, ["--edition", "hdmi"],
                      "MODE 3\nRESOLUTION 1280x720\nPRINT MM.HRES; MM.VRES\nMODE 2\n"
                      "PRINT MM.HRES; MM.VRES\nRESOLUTION 640, 378000\nPRINT MM.HRES\n", tmp)
        if out.split("\n")[-4:] != [" 1280 720", " 320 180", " 640", ""]:
            bad += 1
            print("RESOLUTION: got %r" % out)
        for args, line, want in ERRORS:
            rc, out = run(exe, args, line + "\n", tmp)
            if want not in out:
                bad += 1
                print("error %s / %s: got %r want %r" % (args, line, out, want))
        # bad options: a usage error (exit 2), no run
        for args, want in [(["--edition", "ega"], "--edition needs vga, hdmi, picocalc or lcd"),
                           (["--resolution", "1024x768"], "not a resolution of the vga edition"),
                           (["--edition", "hdmi", "--resolution", "640x481"], "not a resolution of the hdmi"),
                           (["--resolution", "12"], "--resolution needs WIDTHxHEIGHT"),
                           (["--edition", "lcd", "--resolution", "99999x2"], "not a resolution of the lcd edition")]:
            rc, out = run(exe, args, 'PRINT "ran"\n', tmp)
            if rc != 2 or want not in out or "ran" in out:
                bad += 1
                print("options %s: exit %d %r, want exit 2 and %r" % (args, rc, out, want))
        # PIXEL() read-back of each format
        for args, mode, fmt in [(["--edition", "hdmi"], 5, "332"), (["--edition", "hdmi"], 4, "555"),
                                (["--edition", "picocalc"], 0, "565")]:
            prog = ("MODE %d\n" % mode if mode else "") + "".join(
                "PIXEL %d, 3, &H%06X\nPRINT PIXEL(%d, 3)\n" % (i, c, i) for i, c in enumerate(COLOURS))
            rc, out = run(exe, args, prog, tmp)
            store, read, _ = FORMATS[fmt]
            want = [" %d" % read(store(c)) for c in COLOURS]
            got = [l for l in out.split("\n") if l][-len(COLOURS):]
            if got != want:
                bad += 1
                print("PIXEL() %s: got %s want %s" % (fmt, got, want))
        # shapes, compared pixel for pixel with the model
        for args, mode, fmt, w, h in [(["--edition", "hdmi"], 5, "332", 320, 240),
                                      (["--edition", "hdmi"], 4, "555", 320, 240),
                                      (["--edition", "picocalc"], 0, "565", 320, 320),
                                      (["--edition", "hdmi", "--resolution", "720x400"], 5, "332", 360, 200),
                                      (["--edition", "hdmi"], 2, "121", 320, 240)]:
            store, _, show = FORMATS[fmt]
            s = fwdraw.Screen(w, h, conv=store)
            lines = shapes(s)
            png = os.path.join(tmp, "s.png")
            rc, out = run(exe, args, ("MODE %d\n" % mode if mode else "") + "\n".join(lines) + "\n",
                          tmp, shot=png)
            if rc != 0:
                bad += 1
                print("shapes %s: exit %d %s" % (fmt, rc, out))
                continue
            gw, gh, got = decode_png_rgb(png)
            diff = [(x, y, got[y][x], show(s.px[y][x])) for y in range(h) for x in range(w)
                    if (gw, gh) != (w, h) or got[y][x] != show(s.px[y][x])]
            if diff:
                bad += 1
                print("shapes %s %s: %d pixels differ; first %s" % (fmt, args, len(diff),
                      ", ".join("(%d,%d) got %06X want %06X" % d for d in diff[:6])))
        # a MODE 5 layer: stored values equal to its transparent index show N
        s = fwdraw.Screen(320, 240, conv=FORMATS["332"][0])
        s.rect(0, 0, 319, 239, 0x0000FF)
        s.rect(20, 20, 59, 49, 0xFF0000)
        png = os.path.join(tmp, "l.png")
        rc, out = run(exe, ["--edition", "hdmi"],
                      "MODE 5\nFRAMEBUFFER LAYER 0\nFRAMEBUFFER WRITE L\nBOX 20, 20, 40, 30, 1, "
                      "&HFF0000, &HFF0000\nFRAMEBUFFER WRITE N\nCLS &H0000FF\nPAUSE 20\n", tmp, shot=png)
        gw, gh, got = decode_png_rgb(png)
        show = FORMATS["332"][2]
        nd = sum(1 for y in range(240) for x in range(320) if got[y][x] != show(s.px[y][x]))
        if rc != 0 or nd:
            bad += 1
            print("MODE 5 layer: exit %d, %d pixels differ %s" % (rc, nd, out))
    print("editions: %d problem(s)" % bad)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
