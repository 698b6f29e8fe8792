#!/usr/bin/env python3
"""Independent model of MATH SENSORFUSION for tests/basic/lib_math_fusion:
prints the expected output. Written from the filters' published
descriptions, not from raymite's C: Madgwick's step is the gradient of
1/2 |f(q)|^2 taken by central differences (f: the predicted gravity and
field in the sensor frame minus the normalised readings, the field
reference held fixed during the step), Mahony's error is built from
quaternion products. Facts of the firmware kept: the field reference of
Madgwick's filter is (|h_xy|, hz) used with the "0.5 -" terms (half the
field), Mahony's integral adds the raw error, Mahony's vector part is
integrated with the updated scalar part, dt = whole ms since the last call
(at most 1 s), a zero reading or zero gradient changes nothing."""
import math

q = [1.0, 0.0, 0.0, 0.0]
eint = [0.0, 0.0, 0.0]
last_ms = 0


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]


def conj(a):
    return [a[0], -a[1], -a[2], -a[3]]


def to_earth(qq, v):   # q (0,v) q*
    return qmul(qmul(qq, [0.0] + list(v)), conj(qq))[1:]


def to_sensor(qq, v):  # q* (0,v) q
    return qmul(qmul(conj(qq), [0.0] + list(v)), qq)[1:]


def norm3(v):
    n = math.sqrt(sum(c * c for c in v))
    return None if n == 0 else [c / n for c in v]


def cross(u, v):
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def store(qq):
    global q
    n = math.sqrt(sum(c * c for c in qq))
    q = [1.0, 0.0, 0.0, 0.0] if (n == 0 or not math.isfinite(n)) else [c / n for c in qq]


def madgwick(a, g, m, beta, dt):
    a = norm3(a)
    if a is None:
        return False
    if m is not None:
        m = norm3(m)
        if m is None:
            return False
        h = to_earth(q, m)
        bx, bz = math.hypot(h[0], h[1]), h[2]

    def f(p):
        w, x, y, z = p
        r = [2 * (x * z - w * y) - a[0], 2 * (w * x + y * z) - a[1], 2 * (0.5 - x * x - y * y) - a[2]]
        if m is not None:
            r += [bx * (0.5 - y * y - z * z) + bz * (x * z - w * y) - m[0],
                  bx * (x * y - w * z) + bz * (w * x + y * z) - m[1],
                  bx * (w * y + x * z) + bz * (0.5 - x * x - y * y) - m[2]]
        return 0.5 * sum(c * c for c in r)

    eps = 1e-6
    s = []
    for i in range(4):
        hi = list(q); hi[i] += eps
        lo = list(q); lo[i] -= eps
        s.append((f(hi) - f(lo)) / (2 * eps))
    n = math.sqrt(sum(c * c for c in s))
    if n < 1e-12:
        return False
    d = qmul(q, [0.0] + list(g))
    store([q[i] + (0.5 * d[i] - beta * s[i] / n) * dt for i in range(4)])
    return True


def mahony(a, g, m, kp, ki, dt):
    global eint
    a = norm3(a)
    if a is None:
        return False
    v = to_sensor(q, [0.0, 0.0, 1.0])
    e = cross(a, v)
    if m is not None:
        m = norm3(m)
        if m is None:
            return False
        h = to_earth(q, m)
        wv = to_sensor(q, [math.hypot(h[0], h[1]), 0.0, h[2]])
        e = [e[i] + c for i, c in enumerate(cross(m, wv))]
    eint = [eint[i] + e[i] if ki > 0 else 0.0 for i in range(3)]
    gg = [g[i] + kp * e[i] + ki * eint[i] for i in range(3)]
    w, x, y, z = q
    hdt = 0.5 * dt
    nw = w + (-x * gg[0] - y * gg[1] - z * gg[2]) * hdt
    # the vector part with the updated scalar part, as the firmware
    nv = qmul([nw, x, y, z], [0.0] + gg)
    store([nw, x + nv[1] * hdt, y + nv[2] * hdt, z + nv[3] * hdt])
    return True


def angles(unit):
    w, x, y, z = q
    sp = max(-1.0, min(1.0, 2 * (w * y - z * x)))
    return (math.asin(sp) * unit, math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)) * unit,
            math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)) * unit)


out = {"p": 99.0, "r": 99.0, "y": 99.0}


def call(kind, now_ms, a, g, m, p1=None, p2=None, unit=1.0):
    global last_ms
    dt = min(1.0, (now_ms - last_ms) / 1000.0)
    last_ms = now_ms
    g = [c / unit for c in g]
    if kind == "MADGWICK":
        ok = madgwick(a, g, m, 0.5 if p1 is None else p1, dt)
    else:
        ok = mahony(a, g, m, 10.0 if p1 is None else p1, 0.0 if p2 is None else p2, dt)
    if ok:
        out["p"], out["r"], out["y"] = angles(unit)
    print("%.6f %.6f %.6f" % (out["p"], out["r"], out["y"]))


D = 180 / math.pi
t = 0
# the program's calls: (kind, pause before, a, g, m, p1, p2, unit)
calls = [
    ("MADGWICK", 100, (0, 0, 1), (0, 0, 0.5), None, None, None, 1.0),
    ("MADGWICK", 100, (0.1, 0.2, 0.97), (0.3, -0.2, 0.5), None, None, None, 1.0),
    ("MADGWICK", 50, (0.1, 0.2, 0.97), (0.3, -0.2, 0.5), None, 0.1, None, 1.0),
    ("MADGWICK", 200, (0.05, -0.1, 1.02), (0.1, 0.0, -0.4), (21000, -3000, 42000), None, None, 1.0),
    ("MADGWICK", 20, (0.05, -0.1, 1.02), (0.1, 0.0, -0.4), (21000, -3000, 42000), 0.05, None, 1.0),
    ("MAHONY", 100, (0.1, 0.2, 0.97), (0.3, -0.2, 0.5), None, None, None, 1.0),
    ("MAHONY", 100, (0.1, 0.2, 0.97), (0.3, -0.2, 0.5), None, 2.0, None, 1.0),
    ("MAHONY", 30, (0.05, -0.1, 1.02), (0.1, 0.0, -0.4), (21000, -3000, 42000), 5.0, 0.5, 1.0),
    ("MAHONY", 30, (0.05, -0.1, 1.02), (0.1, 0.0, -0.4), (21000, -3000, 42000), 5.0, 0.5, 1.0),
    ("MAHONY", 2500, (0, 0, 0), (1, 1, 1), None, None, None, 1.0),
    ("MAHONY", 40, (0.2, 0.0, 0.9), (20.0, -10.0, 5.0), None, 1.0, None, D),
]
for kind, pause, a, g, m, p1, p2, unit in calls:
    t += pause
    call(kind, t, a, g, m, p1, p2, unit)
print("Invalid command")
print("Incorrect number of parameters")
print("Argument count")
print("Invalid variable")
