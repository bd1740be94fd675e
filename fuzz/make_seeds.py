#!/usr/bin/env python3
"""Writes the seed corpora of the library's fuzz targets (fuzz/corpus/<name>/seed_*).

Each seed is the byte layout its target documents (raw IEEE values, little endian), built
from the extreme inputs of issue 11: the smallest subnormal, 1e-310, 1e-170, 1e200, 1.7e308,
mixed scales, zero, NaN, inf, huge angles, out-of-range enum bytes. Run from anywhere:
    python3 fuzz/make_seeds.py
The files are committed; libFuzzer's own findings go elsewhere (.ci/fuzz.sh corpus-new).
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
INF = float("inf")
NAN = float("nan")
D = lambda *v: struct.pack("<%dd" % len(v), *v)
F = lambda *v: struct.pack("<%df" % len(v), *v)
B = lambda *v: bytes(v)

EXTREME = [5e-324, 1e-310, 1e-170, 1.0, 1e200, 1.7e308]
FEXTREME = [1.4e-45, 1e-40, 1e-25, 1.0, 1e25, 3.4e38]


def write(name, seeds):
    d = os.path.join(HERE, "corpus", name)
    os.makedirs(d, exist_ok=True)
    for i, s in enumerate(seeds):
        with open(os.path.join(d, "seed_%02d" % i), "wb") as f:
            f.write(s)


def quaternion():
    out = []
    for conv in (0, 5, 12, 23):
        body = b"".join(D(s, 0, 0, s) + D(0, s, 0, 0) + D(s, s, s, s) for s in EXTREME[:3])
        out.append(B(conv << 1) + body)
        body = b"".join(D(s, -s / 2, s / 3, 0) for s in EXTREME[3:])
        out.append(B(conv << 1) + body)
    out.append(B(0) + D(1.7e308, 5e-324, 0, 0) + D(1, 1e-310, 0, 0) + D(0, 0, 0, 0) + D(NAN, 1, 0, 0)
               + D(1, INF, 0, 0))
    out.append(B(1) + b"".join(F(s, 0, s, 0) for s in FEXTREME) + F(0, 0, 0, 0))
    out.append(B(3) + F(3.4e38, 3.4e38, 1.4e-45, 0) + F(1, 1e-40, 0, 0))
    return out


def euler():
    big = [1e22, 415051741658464911360.0, 1e300, 1.7e308, -1e200, 2.0 ** 1000, 3.6e13 + 90]
    out = [B(0, 0, 17) + b"".join(D(a, 0.5, -a) for a in big),
           B(0, 5, 5) + D(0, 1.5707963267948966, 0) + D(0, 0, 0) + D(3.141592653589793, 0, 0),
           B(0, 3, 20) + D(NAN, 0, 0) + D(0, INF, 0) + D(5e-324, 1e-310, -1e-170),
           B(1, 9, 2) + F(1e30, -3.4e38, 1e-40) + F(1.5707964, 0, 0),
           # A CI finding (YZY -> XYZ, float): the scalar distance to the lock, 5.07e-7, lies
           # 0.25 eps above the singular threshold and the batch's, 4.23e-7, below it.
           B(1, 9, 0) + struct.pack("<3I", 0x3FC90FDB, 0xFE7F0001, 0x34F22ED6)]
    return out


def matrix():
    I = [1, 0, 0, 0, 1, 0, 0, 0, 1]
    out = [B(0) + D(*[0.0] * 9),                       # zero matrix
           B(0) + D(1, 0, 0, 0, 1, 0, 0, 0, -1),      # reflection
           B(0) + D(*[v * 1.7e308 for v in I]),
           B(0) + D(*[v * 5e-324 for v in I]),
           B(0) + D(1, 0, 0, 0, 1, 0, 0, 0, 0.5),     # diag(1, 1, 0.5)
           B(0) + D(0, -1, 0, 1, 0, 0, 0, 0, 1),
           B(0) + D(NAN, 0, 0, 0, 1, 0, 0, 0, 1),
           B(1) + F(*[v * 3.4e38 for v in I])]
    # Rotation mode: direction (4 x 16 bits), scale, perturbation byte, entry byte.
    for scale in EXTREME + [2.0, -3.0]:
        out.append(B(2 | (7 << 2)) + B(0x90, 0, 0x30, 0, 0xC0, 0, 0x70, 0) + D(scale) + B(64 | 20, 4))
    out.append(B(3) + B(0xFF, 0xFF, 0x80, 0, 0x80, 0, 0x80, 0) + F(1e-40) + B(0, 0))
    return out


def classify():
    out = []
    for s in EXTREME:
        out.append(B(64 << 1) + D(s, s, s, 1e-6))
        out.append(B(10 << 1) + D(s, -s, 0, 1e-3))
    out += [B(0) + D(1e154, 1e154, 1e154, 1e-6),
            B(0) + D(1e300, 5e-324, 0, 0),
            B(0) + D(1e-170, 1e-170, 1e-180, 1e-6),
            B(0) + D(0, 0, 0, 0),
            B(0) + D(INF, 0, 0, 0),
            B(0) + D(1, 0, 0, NAN),
            B(0) + D(1, 0, 0, -1),
            B(1) + F(3.4e38, -1.4e-45, 0, 1e-3)]
    return out


def simulate():
    tame = lambda sel: B(sel & 0xFE)        # typical * sel / 128
    raw = lambda v: B(1) + D(v)
    def cmd(t0, dt, ang, frame, ax):
        return t0 + dt + ang + B(frame, ax)
    base = tame(128) + tame(128) + tame(128) + tame(64)
    out = [base + B(0, 0),
           base + B(1, 2) + cmd(tame(0), tame(128), tame(128), 0, 0) + cmd(tame(64), tame(64), tame(200), 1, 2),
           base + B(3, 1) + cmd(tame(0), tame(128), tame(128), 0, 3),          # axis 3: invalid
           base + B(0, 1) + cmd(tame(0), tame(128), tame(128), 2, 0),          # frame 2: invalid
           base + B(4, 0),                                                     # integrator 4
           tame(128) + raw(0.01) + raw(2.0) + raw(1000.0) + B(3, 0),            # gain 1000: unstable
           raw(1.7e308) + tame(128) + tame(128) + tame(64) + B(0, 0),           # speed overflow
           base + B(0, 1) + cmd(tame(0), raw(0.001), raw(1e308), 1, 2),        # rate overflow
           base + B(2, 1) + cmd(tame(0), tame(128), raw(1e100), 0, 2),         # rk4, huge rate
           base + B(0, 0) + D(1.7e308, 0, 0, 1.7e308),                         # huge initial q
           base + B(0, 0) + D(0, 5e-324, 0, 0),
           base + B(0, 0) + D(0, 0, 0, 0),                                     # zero initial q
           tame(128) + raw(1e-300) + raw(1.0) + tame(64) + B(0, 0)]             # dt 1e-300
    return out


if __name__ == "__main__":
    write("quaternion", quaternion())
    write("euler", euler())
    write("matrix", matrix())
    write("classify", classify())
    write("simulate", simulate())
