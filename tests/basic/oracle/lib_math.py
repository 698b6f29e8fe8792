#!/usr/bin/env python3
"""Independent expected outputs for tests/basic/lib_math_*.bas: plain python
(no numpy), the maths written from the manual's definitions. Run from
tests/basic: python3 oracle/lib_math.py (rewrites the .expected files)."""
import math, cmath, struct

def num(x):
    """PRINT of a number: ten significant digits, fixed between 1e-4 and 1e6,
    a leading space for positives."""
    if isinstance(x, int):
        s = str(x)
    elif x == 0:
        s = "0"
    elif 1e-4 <= abs(x) < 1e6:
        e = math.floor(math.log10(abs(x)))
        s = "%.*f" % (max(9 - e, 0), x)
        if "." in s:
            s = s.rstrip("0").rstrip(".")
    else:
        m, e = ("%.9e" % x).split("e")
        if "." in m:
            m = m.rstrip("0").rstrip(".")
        s = m + "e" + e
    return s if s.startswith("-") else " " + s

def line(*xs):
    return "".join(num(x) for x in xs)

def pflt(x):
    """MATH V_PRINT / M_PRINT element: STR$(x, 4, 4)."""
    s = "%.4f" % x
    return s.rjust(len(s) - s.index(".") + 4) if s.index(".") < 4 else s

def vprint(v):
    if all(isinstance(x, int) for x in v):
        return ", ".join(str(x) for x in v)
    return ", ".join(pflt(x) for x in v)

def mprint(m):  # m as a list of rows
    return "\n".join(vprint(r) for r in m)

def mean(v): return sum(v) / len(v)
def median(v):
    s = sorted(v); n = len(s); h = (n - 1) // 2
    return s[h] if n % 2 else (s[h] + s[h + 1]) / 2
def sd(v):
    m = mean(v); return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))

def write(name, lines):
    with open(name + ".expected", "w") as f:
        f.write("\n".join(lines) + "\n")

# ---- lib_math_stats
a = [3, 1, 4, 1, 5]; b = [2, 7, 1, 8, 2, 8]
L = []
L.append(line(float(sum(a)), mean(a), float(median(a)), sd(a)))
L.append(line(float(sum(b)), mean(b), float(median(b)), sd(b)))
L.append(line(5.0, 4, 1.0, 1))          # max first at index 4, min first at 1
L.append(line(8.0, 3, 1.0))             # first 8 at index 3
x = [1, 2, 3]; y = [4, 5, 6]
L.append(line(math.sqrt(14), 32.0))
p = [1, 2, 3, 4, 5]; q = [2, 4, 5, 4, 5]
mp, mq = mean(p), mean(q)
r = sum((i - mp) * (j - mq) for i, j in zip(p, q)) / math.sqrt(
    sum((i - mp) ** 2 for i in p) * sum((j - mq) ** 2 for j in q))
L.append(line(r))
# t(1,1) = (10,20,30,40): row 0 = 10,20 ; row 1 = 30,40
obs = [[10, 20], [30, 40]]; tot = 100
rs = [sum(r_) for r_ in obs]; cs = [obs[0][c] + obs[1][c] for c in range(2)]
chi = sum((obs[i][j] - rs[i] * cs[j] / tot) ** 2 / (rs[i] * cs[j] / tot)
          for i in range(2) for j in range(2))
L.append(line(chi))
w = [0, 1, 2, 1, -1, -2, 3, 4]
def crossing(v, lvl=0.0, d=1, conf=1):
    for i in range(1, len(v)):
        c = (v[i-1] < lvl <= v[i]) if d == 1 else (v[i-1] > lvl >= v[i])
        if not c: continue
        if i + conf > len(v): break
        if all((v[k] >= lvl) if d == 1 else (v[k] <= lvl) for k in range(i, i + conf)):
            return i
    return -1
L.append(line(crossing(w), crossing(w, 0, -1), crossing(w, 1.5), crossing(w, 0, 1, 2)))
at = lambda yy, xx: (math.atan2(yy, xx) + 2 * math.pi) % (2 * math.pi) if math.atan2(yy, xx) < 0 else math.atan2(yy, xx)
L.append(line(at(-1, -1), at(1, 1), 3.0, math.cosh(1), math.sinh(1), math.tanh(1)))
L.append(line(at(-1, 0) * 180 / math.pi))
write("lib_math_stats", L)

# ---- lib_math_matrix
L = []
m = [[1, 2, 3], [4, 5, 6]]            # rows
L.append(mprint([[float(v) for v in r] for r in m]))
tt = [[m[r][c] for r in range(2)] for c in range(3)]
L.append(mprint([[float(v) for v in r] for r in tt]))
L.append(mprint([[0.6, -0.7], [-0.2, 0.4]]))   # inverse of [[4,7],[2,6]]
L.append(num(10.0))
from fractions import Fraction as Fr
k = [[2, 0, 1], [1, 3, 2], [1, 1, 2]]
def det3(a):
    return (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
d = det3(k)
L.append(num(float(d)))
def minor(a, r, c):
    return [[a[i][j] for j in range(3) if j != c] for i in range(3) if i != r]
inv = [[float(Fr((-1) ** (r + c) * (minor(k, c, r)[0][0] * minor(k, c, r)[1][1] - minor(k, c, r)[0][1] * minor(k, c, r)[1][0]), d))
        for c in range(3)] for r in range(3)]
L.append(mprint(inv))
prod = [[float(sum(tt[i][kk] * m[kk][j] for kk in range(2))) for j in range(3)] for i in range(3)]
L.append(mprint(prod))
L.append(vprint([float(sum(m[r][c] * [1, 2, 3][c] for c in range(3))) for r in range(2)]))
xa, ya = [1, 2, 3], [4, 5, 6]
L.append(vprint([float(xa[1] * ya[2] - xa[2] * ya[1]), float(xa[2] * ya[0] - xa[0] * ya[2]), float(xa[0] * ya[1] - xa[1] * ya[0])]))
L.append(vprint([0.6, 0.8]))
def rot(ox, oy, ang, xs, ys):
    c, s_ = math.cos(ang), math.sin(ang)
    return ([(x - ox) * c - (y - oy) * s_ + ox for x, y in zip(xs, ys)],
            [(y - oy) * c + (x - ox) * s_ + oy for x, y in zip(xs, ys)])
xo, yo = rot(0, 0, math.pi / 2, [1, 2], [0, 0])
L.append(vprint(xo)); L.append(vprint(yo))
xo, yo = rot(1, 1, math.radians(90), [1, 2], [0, 0])
L.append(vprint([round(v) for v in xo])); L.append(vprint([round(v) for v in yo]))
L.append(", ".join("%X" % v for v in [255, 16, 0]))
write("lib_math_matrix", L)

# ---- lib_math_array
L = []
L.append(vprint([2.5] * 4)); L.append(vprint([7] * 4)); L.append("abab")
d = [1.0, 2.0, 3.0, 4.0]; e = [1, -2, 3, -4]
L.append(vprint([x * 1.5 for x in d]))
L.append(vprint([x * 3 for x in e]))
rnd = lambda x: int(math.floor(x + 0.5)) if x >= 0 else -int(math.floor(-x + 0.5))
L.append(vprint([rnd(x * 0.5) for x in d]))
L.append(vprint([x - 1 for x in d]))
L.append("abcd")
L.append(vprint([x ** 2 for x in d]))
f = [1, 2, -8, 255]
L.append(vprint([x << 2 for x in f]))
L.append(vprint([x >> 1 for x in f]))
L.append(vprint([(x & (2**64 - 1)) >> 60 for x in f]))
g = [10.0, 20.0, 30.0, 40.0]
L.append(vprint([(y - x) * 0.25 + x for x, y in zip(d, g)]))
L.append(vprint([(x - 1) / 3 * 100 for x in d]))
L.append(line(1.0, 4.0))
L.append(vprint([(x - 1) / 3 * -2 + 1 for x in d]))
X = [12, 10, 6, 5]; Y = [3, 4, 3, 2]
for op in (lambda p, q: p + q, lambda p, q: p - q, lambda p, q: p * q, lambda p, q: int(p / q),
           lambda p, q: p & q, lambda p, q: p | q, lambda p, q: p ^ q):
    L.append(vprint([op(p, q) for p, q in zip(X, Y)]))
L.append(vprint([x / y for x, y in zip(d, g)]))
L.append(vprint([x * x for x in d]))
L.append(vprint([3.0] * 4))
write("lib_math_array", L)

# ---- lib_math_quat_fft
L = []
L.append(vprint([0.0, 0.6, 0.0, 0.8, 5.0]))
h = math.sqrt(0.5)
R = [math.cos(math.pi / 4), 0.0, 0.0, math.sin(math.pi / 4), 1.0]
L.append(vprint(R))
Q = [R[0], -R[1], -R[2], -R[3], R[4]]
L.append(vprint(Q))
def qm(p, q):
    return [p[0]*q[0]-p[1]*q[1]-p[2]*q[2]-p[3]*q[3], p[0]*q[1]+p[1]*q[0]+p[2]*q[3]-p[3]*q[2],
            p[0]*q[2]-p[1]*q[3]+p[2]*q[0]+p[3]*q[1], p[0]*q[3]+p[1]*q[2]-p[2]*q[1]+p[3]*q[0], p[4]*q[4]]
L.append(vprint(qm(R, Q)))
L.append(vprint(qm(qm(R, [0.0, 1.0, 0.0, 0.0, 1.0]), Q)))
roll = math.pi; c3, s3 = math.cos(roll / 2), math.sin(roll / 2)
L.append(vprint([c3, 0.0, 0.0, s3, 1.0]))
sig = [0, 0, 1, 0, 3, 0, 2, 1]; N = 8
X = [sum(sig[n] * cmath.exp(-2j * math.pi * k * n / N) for n in range(N)) for k in range(N)]
L.append(mprint([[X[k].real + 1e-9, X[k].imag + 1e-9] for k in range(N)]))
L.append(vprint([abs(z) for z in X]))
L.append(vprint([cmath.phase(z) + 1e-9 for z in X]))
L.append(vprint([v + 1e-6 for v in sig]))
write("lib_math_quat_fft", L)

# ---- lib_math_crc_cplx
def crc(data, bits, poly, init=0, xorout=0, refin=False, refout=False):
    """Bitwise CRC, most significant bit first (the usual parametrised
    model); MMBasic's CRC32 xors before reflecting, equivalent here."""
    mask = (1 << bits) - 1
    r = init
    for b in data:
        if refin:
            b = int("{:08b}".format(b)[::-1], 2)
        r ^= b << (bits - 8)
        for _ in range(8):
            r = ((r << 1) ^ poly) & mask if r & (1 << (bits - 1)) else (r << 1) & mask
    if refout:
        r = int("{:0{w}b}".format(r, w=bits)[::-1], 2)
    return r ^ xorout
cat = b"123456789"
L = []
L.append(line(crc(cat, 8, 7), crc(cat, 12, 0x80D), crc(cat, 16, 0x1021)))
L.append("%X %X" % (crc(cat, 16, 0x1021, 0xFFFF), crc(cat, 32, 0x04C11DB7, 0xFFFFFFFF, 0xFFFFFFFF, True, True)))
L.append("%X" % crc(cat, 32, 0x04C11DB7))
bb = bytes([1, 2, 3, 4])
L.append(line(crc(bb, 8, 7), crc(bb[:2], 8, 7), crc(bb, 8, 0x31)))
import base64
e = base64.b64encode(b"Hello, raymite!").decode()
L.append("%s %s %s" % (e, "Hello, raymite!", base64.b64encode(b"ab").decode()))
f32 = lambda x: struct.unpack("<f", struct.pack("<f", x))[0]
def cplx(re, im): return complex(f32(re), f32(im))
def fc(z): return complex(f32(z.real), f32(z.imag))
z = cplx(3, 4); w = cplx(1, -2)
L.append(line(3.0, 4.0, 5.0, math.sqrt(5)))
for r_ in (z * w, z + w, z - w, z / w, z.conjugate()):
    r_ = fc(r_)
    L.append(line(r_.real, r_.imag))
def s5(x): return "%.5f" % x
L.append(s5(math.atan2(-2, 1)) + " " + s5(math.atan2(4, 3)))
L.append(s5(f32(2 * math.cos(math.pi / 2))) + " " + s5(f32(2 * math.sin(math.pi / 2))))
L.append(s5(0.0) + " " + s5(2.0))
L.append(s5(-1.0))
L.append("%X" % struct.unpack("<q", struct.pack("<ff", 1.0, 2.0))[0])
# MT19937 as seeded by the firmware: mt[0] = seed, mt[i] = 6069 * mt[i-1]
def mt_seq(seed, count):
    """Python's own MT19937 (random module), loaded with the state the
    firmware's seeding makes: mt[0] = seed, mt[i] = 6069 * mt[i-1]."""
    import random
    mt = [seed & 0xFFFFFFFF]
    for i in range(1, 624):
        mt.append((6069 * mt[-1]) & 0xFFFFFFFF)
    random.setstate((3, tuple(mt) + (624,), None))
    return [random.getrandbits(32) / 4294967295.0 for _ in range(count)]
r1, r2 = mt_seq(5, 2)
L.append("%.9f %.9f" % (r1, r2))
L.append("%.9f" % r1)
write("lib_math_crc_cplx", L)
