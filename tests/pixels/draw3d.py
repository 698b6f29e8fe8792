#!/usr/bin/env python3
"""DRAW3D: objects (a cube of quads as the main manual's Appendix J defines
it, a wire tetrahedron of triangles, a pentagonal prism whose ends are
5-gons, a lit triangle) are rotated by quaternions, shown, written, hidden
and restored through two cameras (one moved and panned), and the
screenshot is compared pixel for pixel with this script's model:

- rotation: v' = q v q* on each vertex (lengths kept for a unit q);
- the main manual's camera: a point (x, y, z) in the world projects to
  screen x = W/2 + (x - cx) * vp / (z - cz) - panx, and y upwards, with the
  firmware's rounding: x = trunc(x + round((x - cx)(vp - z)/(z - cz)) + W/2
  - cx - panx), y = H - 1 - round(y + (y - cy)(vp - z)/(z - cz)) - H/2 + cy
  + pany (vertices whose value lies within 0.002 of a rounding edge are
  refused, so float and double cannot disagree);
- a face is shown when the normal (p2 - p1) x (p0 - p1) of its first three
  vertices points against the ray from the camera to p1; faces are painted
  farthest centroid first; a face is drawn as the firmware's DrawPolygon
  draws it, with fwdraw's LINE / TRIANGLE / POLYGON models;
- lighting: colour * (|L . N| * ambient + ambient) per channel, L the unit
  vector from the light to the face's p1.
SHOW clears the box of the previous SHOW, HIDE clears it, both to black.
Then DRAW3D() values and DIAGNOSE's text, and the error texts.

usage: draw3d.py RAYMITE
"""
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fwdraw  # noqa: E402
from run_pixels import decode_png  # noqa: E402

W, H = 320, 240
RED, GREEN, BLUE, YELLOW, CYAN, MAGENTA, WHITE = (0xFF0000, 0x00FF00, 0x0000FF, 0xFFFF00,
                                                  0x00FFFF, 0xFF00FF, 0xFFFFFF)

CUBE = {
    "v": [(-1, 1, -1), (1, 1, -1), (1, -1, -1), (-1, -1, -1),
          (-1, 1, 1), (1, 1, 1), (1, -1, 1), (-1, -1, 1)],
    "faces": [(0, 1, 2, 3), (1, 5, 6, 2), (0, 4, 5, 1), (5, 4, 7, 6), (2, 6, 7, 3), (0, 3, 7, 4)],
    "colours": [BLUE, GREEN, YELLOW, CYAN, RED, MAGENTA, WHITE],
    "edge": [6] * 6,
    "fill": [0, 1, 2, 3, 4, 5],
    "scale": 40,
}
TETRA = {
    "v": [(0, 1.5, 0), (-1.3, -0.75, -0.9), (1.3, -0.75, -0.9), (0, -0.75, 1.4)],
    "faces": [(0, 2, 1), (0, 3, 2), (0, 1, 3), (1, 2, 3)],
    "colours": [WHITE, YELLOW],
    "edge": [0, 1, 0, 1],
    "fill": None,
    "scale": 30,
}
PRISM = {
    "v": [(math.cos(2 * math.pi * k / 5 + 0.3), math.sin(2 * math.pi * k / 5 + 0.3), zz)
          for zz in (-0.6, 0.6) for k in range(5)],
    "faces": [(0, 1, 2, 3, 4), (9, 8, 7, 6, 5)] + [(k, 5 + k, 5 + (k + 1) % 5, (k + 1) % 5)
                                                    for k in range(5)],
    "colours": [RED, GREEN, BLUE, YELLOW, CYAN, MAGENTA, WHITE],
    "edge": [6] * 7,
    "fill": [0, 1, 2, 3, 4, 5, 0],
    "scale": 35,
}
TRI = {
    "v": [(-1, -1, 0), (0, 1, 0), (1, -1, 0)],
    "faces": [(0, 1, 2)],
    "colours": [0xC08040, 0x40C0FF],
    "edge": [1],
    "fill": [0],
    "scale": 30,
}


def unit_q(angle, ax, ay, az):
    n = math.sqrt(ax * ax + ay * ay + az * az)
    s = math.sin(angle / 2)
    return (math.cos(angle / 2), s * ax / n, s * ay / n, s * az / n, 1.0)


def qmul(a, b):
    w1, x1, y1, z1, m1 = a
    w2, x2, y2, z2, m2 = b
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, m1 * m2)


def rotate(q, p):
    conj = (q[0], -q[1], -q[2], -q[3], q[4])
    r = qmul(qmul(q, (0.0, p[0], p[1], p[2], 1.0)), conj)
    return (r[1], r[2], r[3])


class Camera:
    def __init__(self, vp, x=0, y=0, panx=0, pany=0):
        self.vp, self.x, self.y, self.panx, self.pany = vp, x, y, panx, pany


def near_edge(v, half):
    """v within 0.002 of where round (half=True) or trunc changes."""
    f = abs(v) - math.floor(abs(v))
    return abs(f - 0.5) < 0.002 if half else (f < 0.002 or f > 0.998)


def project(cam, p):
    x, y, z = p
    ct = z
    t = (cam.vp - z) / ct
    a = (x - cam.x) * t
    b = y + (y - cam.y) * t
    if near_edge(a, True) or near_edge(b, True):
        raise ValueError("vertex %r too near a rounding edge" % (p,))
    sx = x + fwdraw.roundf(a) + W // 2 - cam.x - cam.panx
    if near_edge(sx, False):
        raise ValueError("vertex %r too near a truncation edge" % (p,))
    return int(sx), H - fwdraw.roundf(b) - 1 - (H // 2 - cam.y - cam.pany)


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(u, v):
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def dot(u, v):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def norm(u):
    n = math.sqrt(dot(u, u))
    return (u[0] / n, u[1] / n, u[2] / n)


class Obj:
    def __init__(self, spec, q=None):
        self.spec = spec
        s = spec["scale"]
        self.base = [(x * s, y * s, z * s) for x, y, z in spec["v"]]
        self.rot = list(self.base)
        self.box = None  # the box of the last SHOW
        self.flags = [0] * len(spec["faces"])
        self.light, self.ambient = (0, 0, 0), 0.0
        if q:
            self.rotate(q)

    def rotate(self, q):
        self.rot = [rotate(q, p) for p in self.base]

    def faces_drawn(self, cam, pos, nonormals=0):
        """(face, screen points, line, fill) in painting order, and the box."""
        pts = [(p[0] + pos[0], p[1] + pos[1], p[2] + pos[2]) for p in self.rot]
        faces = self.spec["faces"]
        depth = []
        for f, fv in enumerate(faces):
            c = [sum(pts[i][k] for i in fv) / len(fv) for k in range(3)]
            depth.append((-((c[0] - cam.x) ** 2 + (c[1] - cam.y) ** 2 + c[2] ** 2), f))
        depth.sort()  # farthest first; equal depths keep face order
        out, box = [], None
        last_l = None
        for f, fv in enumerate(faces):
            last_l = norm(sub(pts[fv[1]], self.light))
        for _, f in depth:
            fv = faces[f]
            p0, p1, p2 = pts[fv[0]], pts[fv[1]], pts[fv[2]]
            n = norm(cross(sub(p2, p1), sub(p0, p1)))
            ray = norm(sub(p1, (cam.x, cam.y, 0)))
            d = dot(ray, n)
            if self.flags[f] & 4:
                d = -d
            if not (nonormals or d < 0):
                continue
            sp = [project(cam, pts[i]) for i in fv]
            for x, y in sp:
                box = (x, y, x, y) if box is None else (min(box[0], x), min(box[1], y),
                                                         max(box[2], x), max(box[3], y))
            cols = self.spec["colours"]
            line = cols[self.spec["edge"][f]]
            fill = cols[self.spec["fill"][f]] if self.spec["fill"] else None
            if self.flags[f] & 8:
                r = abs(dot(last_l, n)) * self.ambient + self.ambient
                lit = lambda c: (fwdraw.roundf((c >> 16 & 255) * r) << 16 |
                                 fwdraw.roundf((c >> 8 & 255) * r) << 8 |
                                 fwdraw.roundf((c & 255) * r))
                fill, line = lit(fill), lit(line)
            out.append((f, sp, line, fill))
        return out, box


def paint(scr, faces):
    for _, sp, c, f in faces:
        n = len(sp)
        if f is None:
            for i in range(n):
                j = (i + 1) % n
                scr.line(sp[i][0], sp[i][1], sp[j][0], sp[j][1], 1, c)
        elif n == 3:
            scr.triangle(*sp[0], *sp[1], *sp[2], c, f)
        elif n == 4:
            scr.triangle(*sp[0], *sp[1], *sp[2], f, f)
            scr.triangle(*sp[0], *sp[2], *sp[3], f, f)
            if f != c:
                for a, b in ((0, 1), (1, 2), (2, 3), (0, 3)):
                    scr.line(*sp[a], *sp[b], 1, c)
        else:
            scr.polygon([p[0] for p in sp], [p[1] for p in sp], c, f)


def clear(scr, box):
    if box:
        scr.rect(box[0], box[1], box[2], box[3], 0)


def dim_lines(name, spec):
    """DIM statements for spec as the main manual writes them (vertices(2, n));
    one-element lists get a spare 0 (DIM a(0) is "Dimensions")."""
    v = spec["v"]
    s = spec["scale"]
    L = ["DIM FLOAT %s_v(2, %d)" % (name, len(v) - 1)]
    for i, (x, y, z) in enumerate(v):
        L.append("%s_v(0,%d) = %r * %d : %s_v(1,%d) = %r * %d : %s_v(2,%d) = %r * %d"
                 % (name, i, x, s, name, i, y, s, name, i, z, s))
    faces = spec["faces"]

    def lst(vals):
        vals = list(vals) + (["0"] if len(vals) == 1 else [])
        return "%d) = (%s)" % (len(vals) - 1, ", ".join(vals))
    L.append("DIM INTEGER %s_fc(%s" % (name, lst([str(len(f)) for f in faces])))
    flat = [i for f in faces for i in f]
    L.append("DIM INTEGER %s_f(%d) = (%s)" % (name, len(flat) - 1, ", ".join(map(str, flat))))
    L.append("DIM INTEGER %s_c(%d) = (%s)" % (name, len(spec["colours"]) - 1,
                                             ", ".join("&H%06X" % c for c in spec["colours"])))
    L.append("DIM INTEGER %s_e(%s" % (name, lst([str(v) for v in spec["edge"]])))
    if spec["fill"]:
        L.append("DIM INTEGER %s_l(%s" % (name, lst([str(v) for v in spec["fill"]])))
    return L


def create(n, name, spec, cam):
    fill = ", %s_l()" % name if spec["fill"] else ""
    return "DRAW3D CREATE %d, %d, %d, %d, %s_v(), %s_fc(), %s_f(), %s_c(), %s_e()%s" % (
        n, len(spec["v"]), len(spec["faces"]), cam, name, name, name, name, name, fill)


def quat_lines(name, q):
    return ["DIM FLOAT %s(4) = (%r, %r, %r, %r, %r)" % ((name,) + q)]


def run(exe, d, lines, shot=None):
    bas = os.path.join(d, "prog.bas")
    with open(bas, "w") as f:
        f.write("\n".join(lines) + "\n")
    args = [exe, "--headless"] + (["--screenshot", shot] if shot else []) + [bas]
    r = subprocess.run(args, capture_output=True, text=True, timeout=60)
    if "Sanitizer" in r.stderr or "runtime error" in r.stderr:
        print("sanitizer report for", lines[-1], r.stderr[:2000])
        SAN.append(1)
    return r


SAN = []


def main():
    exe = sys.argv[1]
    bad = 0
    cam1 = Camera(300)
    cam2 = Camera(250, 30, -20, 12, -9)
    q1 = unit_q(0.7, 1, 2, 0.5)
    q2 = unit_q(-1.1, 0.3, -1, 0.8)
    q3 = unit_q(2.0, 0, 1, 0)
    scr = fwdraw.Screen(W, H)
    L = ["MODE 2", "OPTION BASE 0"]
    for name, spec in (("cu", CUBE), ("te", TETRA), ("pr", PRISM), ("tr", TRI)):
        L += dim_lines(name, spec)
    L += quat_lines("q1", q1) + quat_lines("q2", q2) + quat_lines("q3", q3)
    L += ["DRAW3D CAMERA 1, 300", "DRAW3D CAMERA 2, 250, 30, -20, 12, -9",
          create(1, "cu", CUBE, 1), create(2, "te", TETRA, 2), create(3, "pr", PRISM, 1),
          create(4, "tr", TRI, 1), create(5, "cu", CUBE, 2)]
    cube, tet, pri, tri, cube2 = Obj(CUBE), Obj(TETRA), Obj(PRISM), Obj(TRI), Obj(CUBE)
    # a grey band first, so the boxes SHOW and HIDE clear show
    L.append("BOX 0, 150, 320, 90, 0, , RGB(GREY)")
    scr.rect(0, 150, 319, 239, 0x808080)
    # 1: the cube rotated, shown at the left
    L += ["DRAW3D ROTATE q1(), 1", "DRAW3D SHOW 1, -90, 40, 420"]
    cube.rotate(q1)
    fs, cube.box = cube.faces_drawn(cam1, (-90, 40, 420))
    paint(scr, fs)
    # 2: the tetrahedron, wireframe through the panned camera, WRITE
    L += ["DRAW3D ROTATE q2(), 2", "DRAW3D WRITE 2, 60, 50, 300"]
    tet.rotate(q2)
    fs, _ = tet.faces_drawn(cam2, (60, 50, 300))
    paint(scr, fs)
    # 3: the prism (5-gon ends) shown in the grey band, then moved: SHOW
    #    clears its first box
    L += ["DRAW3D ROTATE q3(), 3", "DRAW3D SHOW 3, 90, -60, 380", "DRAW3D SHOW 3, 60, -70, 400"]
    pri.rotate(q3)
    fs, pri.box = pri.faces_drawn(cam1, (90, -60, 380))
    paint(scr, fs)
    clear(scr, pri.box)
    fs, pri.box = pri.faces_drawn(cam1, (60, -70, 400))
    paint(scr, fs)
    # 4: a lit triangle (flags 8), ambient 60 %
    L += ["DRAW3D LIGHT 4, -200, 300, -100, 60", "DRAW3D SET FLAGS 4, 8, 0, 1",
          "DRAW3D ROTATE q1(), 4", "DRAW3D SHOW 4, -120, -70, 300"]
    tri.light, tri.ambient, tri.flags = (-200, 300, -100), 0.6, [8]
    tri.rotate(q1)
    fs, tri.box = tri.faces_drawn(cam1, (-120, -70, 300))
    paint(scr, fs)
    # 5: a second cube with every face drawn (no culling), painter's order;
    #    face 3 hidden by flag 1; then HIDE / RESTORE round trip of object 1
    L += ["DRAW3D SET FLAGS 5, 1, 3, 1", "DRAW3D ROTATE q2(), 5",
          "DRAW3D SHOW 5, -40, -80, 350, 1", "DRAW3D HIDE 5", "DRAW3D RESTORE 5"]
    cube2.flags[3] = 1
    cube2.rotate(q2)
    fs, cube2.box = cube2.faces_drawn(cam2, (-40, -80, 350), nonormals=1)
    fs = [x for x in fs if x[0] != 3]
    paint(scr, fs)
    clear(scr, cube2.box)
    fs, cube2.box = cube2.faces_drawn(cam2, (-40, -80, 350), nonormals=1)
    fs = [x for x in fs if x[0] != 3]
    paint(scr, fs)
    L.append("END")
    with tempfile.TemporaryDirectory() as d:
        png = os.path.join(d, "shot.png")
        r = run(exe, d, L, png)
        if r.returncode != 0:
            print("draw run failed:", r.stdout, r.stderr)
            return 1
        w, h, got = decode_png(png)
        bad += functions(exe, d)
        bad += errors(exe, d)
    want = scr.px
    diffs = [(x, y) for y in range(H) for x in range(W) if got[y][x] != want[y][x]]
    if (w, h) != (W, H) or diffs:
        x, y = diffs[0] if diffs else (0, 0)
        print("draw3d: %d pixels differ, first at (%d, %d): got %d want %d"
              % (len(diffs), x, y, got[y][x], want[y][x]))
        bad += 1
    bad += len(SAN)
    print("draw3d: %s" % ("FAIL" if bad else "ok"))
    return 1 if bad else 0


def functions(exe, d):
    cam = Camera(300)
    cube = Obj(CUBE)
    q = unit_q(0.7, 1, 2, 0.5)
    cube.rotate(q)
    pos = (-90, 40, 420)
    fs, box = cube.faces_drawn(cam, pos)
    pts = [(p[0] + pos[0], p[1] + pos[1], p[2] + pos[2]) for p in cube.rot]
    dist = 0
    for fv in CUBE["faces"]:
        c = [sum(pts[i][k] for i in fv) / 4 for k in range(3)]
        dist += math.sqrt(c[0] ** 2 + c[1] ** 2 + c[2] ** 2)
    dist /= 6
    L = ["MODE 2"] + dim_lines("cu", CUBE) + quat_lines("q1", q) + [
        "DRAW3D CAMERA 1, 300", create(1, "cu", CUBE, 1), "DRAW3D ROTATE q1(), 1",
        "PRINT DRAW3D(XMIN 1); DRAW3D(X 1)",
        "DRAW3D SHOW 1, -90, 40, 420",
        "PRINT DRAW3D(XMIN 1); DRAW3D(YMIN 1); DRAW3D(XMAX 1); DRAW3D(YMAX 1)",
        "PRINT DRAW3D(X 1); DRAW3D(Y 1); DRAW3D(Z 1)",
        "PRINT STR$(DRAW3D(DISTANCE 1), 0, 2)",
        "DRAW3D WRITE 1, 0, 0, 500",
        "PRINT DRAW3D(XMIN 1); DRAW3D(XMAX 1); DRAW3D(Z 1)",
        "DRAW3D RESET 1", "DRAW3D ROTATE q1(), 1",  # from the reset: q applied twice
        "DRAW3D SHOW 1, -90, 40, 420",
        "PRINT DRAW3D(XMIN 1); DRAW3D(YMIN 1); DRAW3D(XMAX 1); DRAW3D(YMAX 1)",
        "DRAW3D CLOSE 1",
        "ON ERROR SKIP", "PRINT DRAW3D(X 1)", "PRINT MM.ERRMSG$",
    ]
    mm = lambda *v: "".join((" " if x >= 0 else "") + str(x) for x in v).strip()
    cube2 = Obj(CUBE)
    cube2.rotate(qmul(q, q))
    _, box2 = cube2.faces_drawn(cam, pos)
    want = [mm(32767, -32767), mm(*box), mm(-90, 40, 420), "%.2f" % dist,
            mm(32767, -32767, 500), mm(*box2)]
    r = run(exe, d, L)
    got = [ln.strip() for ln in r.stdout.splitlines()]
    bad = 0
    if got[:len(want)] != want or len(got) != len(want) + 1 or \
            not got[-1].endswith("Object 1 does not exist"):
        print("functions: got", got, "want", want, r.stderr)
        bad += 1
    # DIAGNOSE: one face per line, farthest first, with the model's numbers
    tri = Obj(TRI)
    L = ["MODE 2"] + dim_lines("tr", TRI) + [
        "DRAW3D CAMERA 1, 300", create(1, "tr", TRI, 1), "DRAW3D DIAGNOSE 1, 10, 20, 300"]
    r = run(exe, d, L)
    pts = [(p[0] + 10, p[1] + 20, p[2] + 300) for p in tri.base]
    c = [sum(p[k] for p in pts) / 3 for k in range(3)]
    dd = math.sqrt(c[0] ** 2 + c[1] ** 2 + c[2] ** 2)
    n = norm(cross(sub(pts[2], pts[1]), sub(pts[0], pts[1])))
    dt = dot(norm(pts[1]), n)
    txt = lambda v: "%*s%s" % (max(0, 4 - len(("%.4f" % v).split(".")[0])), "", "%.4f" % v)
    line = "Face 0 at distance %s dot product is %s so the face is %s" % (
        txt(dd), txt(dt), "Hidden" if dt > 0 else "Showing")
    got = r.stdout.rstrip("\n")
    # the device works in float, the model in double: the 4th decimal may differ
    import re
    num = re.compile(r"-?\d+\.\d{4}")
    same = (num.sub("#", got) == num.sub("#", line) and
            all(abs(float(a) - float(b)) < 0.0006
                for a, b in zip(num.findall(got), num.findall(line))) and
            [len(x) for x in got.split(" ")] == [len(x) for x in line.split(" ")])
    if not same:
        print("diagnose: got %r want %r" % (r.stdout, line), r.stderr)
        bad += 1
    return bad


ERRORS = [
    (["DRAW3D SHOW 1, 0, 0, 100"], "Object 1 does not exist"),
    (["DRAW3D SHOW 9, 0, 0, 100"], "9 is invalid (valid is 1 to 8)"),
    (["DRAW3D SHOW 1, 0, 0"], "Argument count"),
    (["DRAW3D SHOW 1, 40000, 0, 100"], "40000 is invalid (valid is -32766 to 32766)"),
    (["DRAW3D SHOW 1, 0, 0, 100, 2"], "2 is invalid (valid is 0 to 1)"),
    (["DRAW3D SHOW 1, 0, 0, 100, 0, 3"], "3 is invalid (valid is 0 to 2)"),
    (["DRAW3D SHOW 1, 0, 0, 100, 0, 0, 0"], "Invalid syntax"),
    (["DRAW3D CAMERA 4, 300"], "4 is invalid (valid is 1 to 3)"),
    (["DRAW3D CAMERA 1"], "Argument count"),
    (["DRAW3D CAMERA 1, 300, 40000"], "Valid is -32766 to 32766"),
    (["DRAW3D FROB 1"], "Invalid syntax"),
    (["DRAW3D HIDE"], "Argument count"),
    (["DRAW3D CLOSE 2"], "Object 2 does not exist"),
    (["DRAW3D RESET 3"], "Object 3 does not exist"),
    (["DRAW3D LIGHT 1, 0, 0, 0, 50"], "Object 1 does not exist"),
    (["DRAW3D LIGHT 1, 0, 0, 0"], "Argument count"),
    (["DIM FLOAT q(3)", "DRAW3D ROTATE q(), 1"],
     "Argument 1 must be a 5 element floating point array"),
    (["PRINT DRAW3D(XMIN 1)"], "Object 1 does not exist"),
    (["PRINT DRAW3D(WIDTH 1)"], "Invalid syntax"),
]
CUBE_DIMS = dim_lines("cu", CUBE)
MADE = CUBE_DIMS + ["DRAW3D CAMERA 1, 300", create(1, "cu", CUBE, 1)]
ERRORS += [
    (MADE + [create(1, "cu", CUBE, 1)], "Object already exists"),
    (CUBE_DIMS + ["DRAW3D CREATE 1, 2, 6, 1, cu_v(), cu_fc(), cu_f(), cu_c(), cu_e()"],
     "3D object must have a minimum of 3 vertices"),
    (CUBE_DIMS + ["DRAW3D CREATE 1, 8, 0, 1, cu_v(), cu_fc(), cu_f(), cu_c(), cu_e()"],
     "3D object must have a minimum of 1 face"),
    (CUBE_DIMS + ["DRAW3D CREATE 1, 8, 6, 1, cu_v(), cu_fc(), cu_f(), cu_c()"],
     "Argument count"),
    (CUBE_DIMS + ["DRAW3D CREATE 1, 9, 6, 1, cu_v(), cu_fc(), cu_f(), cu_c(), cu_e()"],
     "Vertex array too small"),
    (CUBE_DIMS + ["DRAW3D CREATE 1, 8, 7, 1, cu_v(), cu_fc(), cu_f(), cu_c(), cu_e()"],
     "Vertex count array too small"),
    (CUBE_DIMS + ["cu_fc(0) = 2", "DRAW3D CREATE 1, 8, 6, 1, cu_v(), cu_fc(), cu_f(), cu_c(), cu_e()"],
     "Vertex count less than 3 for face 0"),
    (CUBE_DIMS + ["cu_fc(5) = 6", "DRAW3D CREATE 1, 8, 6, 1, cu_v(), cu_fc(), cu_f(), cu_c(), cu_e()"],
     "Face/vertex array too small"),
    (CUBE_DIMS + ["cu_f(7) = 8", "DRAW3D CREATE 1, 8, 6, 1, cu_v(), cu_fc(), cu_f(), cu_c(), cu_e()"],
     "Vertex index 8 is invalid (valid is 0 to 7)"),
    (CUBE_DIMS + ["cu_e(2) = 7", "DRAW3D CREATE 1, 8, 6, 1, cu_v(), cu_fc(), cu_f(), cu_c(), cu_e()"],
     "Edge colour Index 7"),
    (CUBE_DIMS + ["cu_l(4) = -1", create(1, "cu", CUBE, 1)], "Fill colour Index -1"),
    (CUBE_DIMS + ["DRAW3D CREATE 1, 8, 6, 1, cu_fc(), cu_fc(), cu_f(), cu_c(), cu_e()"],
     "Argument 5 must be a floating point array"),
    (CUBE_DIMS + ["DRAW3D CREATE 1, 8, 6, 1, cu_v(), cu_v(), cu_f(), cu_c(), cu_e()"],
     "Argument 6 must be an integer array"),
    (CUBE_DIMS + ["DIM e2(1)", "DRAW3D CREATE 1, 8, 6, 1, cu_v(), cu_fc(), cu_f(), cu_c(), e2()"],
     "Argument 9 must be an integer array"),
    (CUBE_DIMS + ["DIM INTEGER e2(1)", "DRAW3D CREATE 1, 8, 6, 1, cu_v(), cu_fc(), cu_f(), cu_c(), e2()"],
     "Line colour  array too small"),
    (CUBE_DIMS + [create(1, "cu", CUBE, 1), "DRAW3D SHOW 1, 0, 0, 300"],
     "Camera position not defined"),
    (MADE + ["DRAW3D SHOW 1, 0, 0, 300", "DRAW3D RESTORE 1"], "Object 1 is not hidden"),
    (MADE + ["DRAW3D SET FLAGS 1, 8, 5, 2"], "Invalid syntax"),
    (MADE + ["DRAW3D SET FLAGS 1, 8, -1, 1"], "Invalid syntax"),
    (MADE + ["DRAW3D SET FLAGS 1, 8, 0"], "Invalid syntax"),
    (MADE + ["DRAW3D SET FLAGS 1, 256, 0, 1"], "256 is invalid (valid is 0 to 255)"),
]


def errors(exe, d):
    bad = 0
    for lines, msg in ERRORS:
        r = run(exe, d, ["MODE 2"] + lines)
        if "Error : " + msg not in r.stdout + r.stderr:
            print("error case %r: want %r, got %r %r" % (lines[-1], msg, r.stdout, r.stderr))
            bad += 1
    # degenerate objects draw nothing wrong and never fail: every vertex at
    # the origin (NaN normals), a camera inside the object, z = 0, NaN vertices
    lines = ["MODE 2"] + CUBE_DIMS + [
        "DIM FLOAT z(2, 7)", "DIM FLOAT nanv(2, 7)", "FOR i = 0 TO 7 : FOR k = 0 TO 2 : nanv(k, i) = cu_v(k, i) : NEXT : NEXT",
        "nanv(1, 3) = 1E300 : nanv(0, 3) = -1E300",
        "DRAW3D CAMERA 1, 300",
        "DRAW3D CREATE 1, 8, 6, 1, z(), cu_fc(), cu_f(), cu_c(), cu_e(), cu_l()",
        "DRAW3D SHOW 1, 0, 0, 300",
        create(2, "cu", CUBE, 1), "DRAW3D SHOW 2, 0, 0, 0", "DRAW3D SHOW 2, 0, 0, 10, 1",
        "DRAW3D SHOW 2, 0, 0, -400, 1, 1", "DRAW3D SHOW 2, 0, 0, 5, 0, 2",
        "DRAW3D CREATE 3, 8, 6, 1, nanv(), cu_fc(), cu_f(), cu_c(), cu_e(), cu_l()",
        "DRAW3D SHOW 3, 0, 0, 300, 1", "DRAW3D DIAGNOSE 3, 0, 0, 300",
        "DRAW3D SHOW 2, 32766, -32766, 2000000000, 1, 2",
        "DRAW3D CLOSE ALL", 'PRINT "survived"']
    r = run(exe, d, lines)
    if not r.stdout.rstrip().endswith("survived") or r.returncode != 0:
        print("degenerate objects:", r.stdout[-300:], r.stderr)
        bad += 1
    return bad


if __name__ == "__main__":
    sys.exit(main())
