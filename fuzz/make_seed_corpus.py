#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into fuzz/corpus/<target>/.

The seeds are small valid inputs of every kind the targets understand, plus a few broken
ones, so that fuzzing starts from inputs that reach deep into the code. Deterministic:
running it again rewrites the same bytes. Inputs that once broke a target are added to the
same folders by hand (crash-*, timeout-*), and this script leaves them alone.
"""
import math
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data):
    folder = os.path.join(HERE, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


# --- shapes: points on the surface of tubes ----------------------------------------------
def tube_points(rng, a, b, r, n):
    """n points on the lateral surface of the cylinder of radius r around segment a-b."""
    ax = [b[i] - a[i] for i in range(3)]
    length = math.sqrt(sum(c * c for c in ax))
    u = [c / length for c in ax]
    helper = [1.0, 0.0, 0.0] if abs(u[0]) < 0.9 else [0.0, 1.0, 0.0]
    e1 = [u[1] * helper[2] - u[2] * helper[1], u[2] * helper[0] - u[0] * helper[2],
          u[0] * helper[1] - u[1] * helper[0]]
    norm = math.sqrt(sum(c * c for c in e1))
    e1 = [c / norm for c in e1]
    e2 = [u[1] * e1[2] - u[2] * e1[1], u[2] * e1[0] - u[0] * e1[2], u[0] * e1[1] - u[1] * e1[0]]
    out = []
    for _ in range(n):
        t, phi = rng.random(), rng.random() * 2.0 * math.pi
        out.append(tuple(a[i] + t * ax[i] + r * (math.cos(phi) * e1[i] + math.sin(phi) * e2[i])
                         for i in range(3)))
    return out


def torus(rng, n, big=1.0, small=0.2):
    out = []
    for _ in range(n):
        t, phi = rng.random() * 2 * math.pi, rng.random() * 2 * math.pi
        rho = big + small * math.cos(phi)
        out.append((rho * math.cos(t), rho * math.sin(t), small * math.sin(phi)))
    return out


def y_shape(rng, n):
    o = (0.0, 0.0, 0.0)
    arms = [(0.0, 0.0, -1.0), (0.45, 0.0, 0.65), (-0.32, 0.0, 0.45)]
    pts = []
    for k, end in enumerate(arms):
        pts += tube_points(rng, o, end, 0.1, n // 3 + (1 if k < n % 3 else 0))
    return pts


def helix(rng, n):
    pts = []
    steps = 48
    for k in range(steps):
        t0, t1 = 6 * math.pi * k / steps, 6 * math.pi * (k + 1) / steps
        a = (0.5 * math.cos(t0), 0.5 * math.sin(t0), 0.25 * t0 / math.pi)
        b = (0.5 * math.cos(t1), 0.5 * math.sin(t1), 0.25 * t1 / math.pi)
        pts += tube_points(rng, a, b, 0.1, n // steps)
    return pts


# --- fuzz_skeleton: 13 header bytes, then points ------------------------------------------
NO_DENSITY, NO_RECENTER, GAUSSIAN, KDTREE, INT16, ORGANIZED, INDICES, EXPLICIT_H0 = (
    1, 2, 4, 8, 16, 32, 64, 128)


def header(flags, mu=0.35, ratio_byte=204, min_samples=60, seed=0, b8=112, k=5,
           threshold=0.9, stages=60, iterations=16, relaxation_code=0):
    """The paper's defaults, except fewer samples (5%, at least 60) and iterations (16), and
    the library's relaxation (relaxation_code 0; 1 to 15 give 1 to 1.99)."""
    mu_byte = round(mu / 0.6 * 255)
    t_byte = max(0, min(255, round((threshold - 1 / 3) / (2 / 3) * 257 - 1)))
    return struct.pack("<BBBBIBBBBB", flags, mu_byte, ratio_byte, min_samples % 64, seed, b8,
                       k - 1, t_byte, (stages - 1) % 64,
                       (iterations - 1) % 16 | (relaxation_code % 16) << 4)


def as_float(points):
    return b"".join(struct.pack("<3f", *p) for p in points)


def as_int16(points):
    def q(v):
        return max(-32768, min(32767, round(v * 256)))
    return b"".join(struct.pack("<3h", q(p[0]), q(p[1]), q(p[2])) for p in points)


def skeleton_corpus():
    rng = random.Random(1)
    t = "fuzz_skeleton"
    write(t, "helix_int16", header(INT16) + as_int16(helix(rng, 336)))
    write(t, "y_float", header(0, seed=3) + as_float(y_shape(rng, 300)))
    write(t, "torus_kdtree_indices",
          header(INT16 | KDTREE | INDICES, seed=9) + as_int16(torus(rng, 330)))
    write(t, "y_gaussian_no_density_no_recentering",
          header(INT16 | GAUSSIAN | NO_DENSITY | NO_RECENTER, mu=0.2) + as_int16(y_shape(rng, 300)))
    write(t, "torus_explicit_h0", header(INT16 | EXPLICIT_H0, b8=20) + as_int16(torus(rng, 300)))
    # An organized 16 x 20 "image" of a tube with NaN rows.
    nan = float("nan")
    image = tube_points(rng, (0, -1, 2), (0, 1, 2), 0.2, 320)
    image = [p if (i // 16) % 5 else (nan, nan, nan) for i, p in enumerate(image)]
    write(t, "organized_tube_with_nan_rows", header(ORGANIZED, b8=15) + as_float(image))
    inf = float("inf")
    mixed = y_shape(rng, 240)
    bad = [(nan, 0, 0), (0, inf, 0), (0, 0, -inf), (nan, nan, nan), (1e38, -1e38, 1e38)]
    mixed = [bad[i % 5] if i % 6 == 0 else p for i, p in enumerate(mixed)]
    write(t, "y_with_nan_inf_huge", header(0) + as_float(mixed))
    line = [(i / 200.0, 0.5 * i / 200.0, 0.0) for i in range(200)]
    write(t, "line", header(INT16) + as_int16(line))
    plane = [(i / 15.0, j / 15.0, 0.0) for i in range(16) for j in range(16)]
    write(t, "plane", header(INT16) + as_int16(plane))
    corners = [(0, 0, 0), (1, 0, 0), (0, 1, 0)] * 100
    write(t, "duplicates", header(INT16) + as_int16(corners))
    write(t, "three_points", header(0) + as_float([(0, 0, 0), (1, 0, 0), (0, 1, 0)]))
    write(t, "header_only", header(0))
    write(t, "invalid_mu", header(INT16, mu=0.55) + as_int16(torus(rng, 100)))
    write(t, "helix_paper_step", header(INT16, relaxation_code=1) + as_int16(helix(rng, 336)))
    write(t, "y_relaxation_1_99", header(INT16, seed=5, relaxation_code=15) + as_int16(y_shape(rng, 300)))
    write(t, "empty", b"")


# --- fuzz_readers: a format byte, then the file --------------------------------------------
PCD, PLY, XYZ, TXT, CSV = b"0", b"1", b"2", b"3", b"4"


def pcd_header(n, data, fields="x y z", size="4 4 4", typ="F F F", count="1 1 1", width=None):
    return ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS %s\nSIZE %s\n"
            "TYPE %s\nCOUNT %s\nWIDTH %d\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\n"
            "DATA %s\n" % (fields, size, typ, count, n if width is None else width, n, data)
            ).encode()


def binary_compressed(points):
    """PCL's binary_compressed data: the fields one after the other (all x, all y, all z),
    LZF-compressed, after the compressed and uncompressed sizes. LZF with literal runs only
    (a control byte below 32 followed by that many plus one bytes) is valid LZF."""
    raw = b"".join(struct.pack("<%df" % len(points), *[p[c] for p in points]) for c in range(3))
    lzf = b"".join(bytes([len(raw[i:i + 32]) - 1]) + raw[i:i + 32] for i in range(0, len(raw), 32))
    return struct.pack("<II", len(lzf), len(raw)) + lzf


def lzf_compress(raw):
    """A greedy LZF compressor (back references of 3 to 264 bytes up to 8192 bytes back,
    literal runs of up to 32 bytes between them), so that a seed reaches the references of
    the decompressor too. Slow, for small inputs only."""
    out, literal, i = bytearray(), bytearray(), 0

    def flush():
        for k in range(0, len(literal), 32):
            chunk = literal[k:k + 32]
            out.append(len(chunk) - 1)
            out.extend(chunk)
        literal.clear()

    while i < len(raw):
        best_length, best_distance = 0, 0
        for start in range(max(0, i - 8192), i):
            length = 0
            while length < 264 and i + length < len(raw) and raw[start + length] == raw[i + length]:
                length += 1
            if length > best_length:
                best_length, best_distance = length, i - start
        if best_length < 3:
            literal.append(raw[i])
            i += 1
            continue
        flush()
        length, distance = best_length - 2, best_distance - 1
        if length < 7:
            out.append((length << 5) | (distance >> 8))
        else:
            out.append((7 << 5) | (distance >> 8))
            out.append(length - 7)
        out.append(distance & 0xff)
        i += best_length
    flush()
    return bytes(out)


def readers_corpus():
    rng = random.Random(2)
    t = "fuzz_readers"
    pts = [(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) for _ in range(6)]
    ascii_rows = "".join("%g %g %g\n" % p for p in pts)
    write(t, "pcd_ascii", PCD + pcd_header(6, "ascii") + ascii_rows.encode())
    write(t, "pcd_binary", PCD + pcd_header(6, "binary") + as_float(pts))
    write(t, "pcd_binary_rgb_double",
          PCD + pcd_header(3, "binary", "x y z rgb", "8 8 8 4", "F F F U", "1 1 1 1")
          + b"".join(struct.pack("<3dI", *p, 0xff00ff) for p in pts[:3]))
    organized = pcd_header(6, "ascii").replace(b"WIDTH 6\nHEIGHT 1", b"WIDTH 3\nHEIGHT 2")
    rows = "".join("%g %g %g\n" % p for p in pts[:5]) + "nan nan nan\n"
    write(t, "pcd_organized_nan", PCD + organized + rows.encode())
    write(t, "pcd_binary_compressed", PCD + pcd_header(6, "binary_compressed")
          + binary_compressed(pts))
    # An organized scan whose rows repeat: compressed with back references, some overlapping.
    grid = [(0.25 * (i % 4), 0.0, 1.0) for i in range(40)]
    raw = b"".join(struct.pack("<%df" % len(grid), *[p[c] for p in grid]) for c in range(3))
    lzf = lzf_compress(raw)
    write(t, "pcd_binary_compressed_references",
          PCD + pcd_header(40, "binary_compressed", width=8).replace(b"HEIGHT 1", b"HEIGHT 5")
          + struct.pack("<II", len(lzf), len(raw)) + lzf)
    write(t, "pcd_truncated", PCD + pcd_header(6, "binary") + as_float(pts)[:40])
    write(t, "pcd_huge_width", PCD + pcd_header(4000000000, "binary") + as_float(pts))
    write(t, "ply_ascii", PLY + ("ply\nformat ascii 1.0\ncomment seed\nelement vertex 6\n"
                                 "property float x\nproperty float y\nproperty float z\n"
                                 "element face 1\nproperty list uchar int vertex_indices\n"
                                 "end_header\n" + ascii_rows + "3 0 1 2\n").encode())
    write(t, "ply_binary_le_double", PLY + (
        b"ply\nformat binary_little_endian 1.0\nelement vertex 6\nproperty double x\n"
        b"property double y\nproperty double z\nproperty uchar red\nend_header\n")
        + b"".join(struct.pack("<3dB", *p, 7) for p in pts))
    write(t, "ply_binary_be_float", PLY + (
        b"ply\nformat binary_big_endian 1.0\nelement vertex 6\nproperty float x\n"
        b"property float y\nproperty float z\nend_header\n")
        + b"".join(struct.pack(">3f", *p) for p in pts))
    write(t, "ply_truncated", PLY + (
        b"ply\nformat binary_little_endian 1.0\nelement vertex 600\nproperty float x\n"
        b"property float y\nproperty float z\nend_header\n") + as_float(pts))
    write(t, "xyz_comments", XYZ + ("# a scan\n\n" + ascii_rows + "1 2 3 4 5\n").encode())
    write(t, "txt_tabs", TXT + ascii_rows.replace(" ", "\t").encode())
    write(t, "csv_header", CSV + ("x,y,z\n" + ascii_rows.replace(" ", ",")).encode())
    write(t, "csv_nan_inf", CSV + b"nan,1,2\n1,inf,2\n-inf,0,0\n0.5,1,1\n")
    write(t, "csv_out_of_float_range", CSV + b"0,0,0\n1e39,0,0\n")
    write(t, "text_garbage", XYZ + b"1 2\nthree four five\n\x00\xff\n")
    write(t, "empty_ply", PLY)


if __name__ == "__main__":
    skeleton_corpus()
    readers_corpus()
