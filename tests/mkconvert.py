#!/usr/bin/python3
"""mkconvert.py: volume files for tests/test_convert.sh, and checks of what `nimbus convert`
wrote, read back with pyopenvdb and nibabel (Debian's /usr/bin/python3 with python3-openvdb,
python3-nibabel, python3-numpy).

  mkconvert.py make DIR       writes into DIR
      blob.vdb      float grid "density": two Gaussian blobs in [0, 1] (below 1e-3 inactive,
                    background 0) on index box [3, 30] x [-4, 19] x [6, 25], voxel sizes
                    0.05, 0.08, 0.065, rotated 35 degrees about (1, 2, 0.5), offset;
                    a second grid "heat" (the same voxels halved)
      oblique.nii.gz 24 x 20 x 16 float32 values in [0, 180] (background 0), an affine that
                    flips x and is rotated 20 degrees about (0.3, 1, 0.2), offset, in mm
      linear.vdb    grid "ramp": 1 + 0.1 i + 0.2 j + 0.3 k on index box [2, 12] x [1, 9]
                    x [0, 6], every voxel active, a rotated and offset transform
  mkconvert.py range FILE     prints "MIN MAX" of the file's values, background included
  mkconvert.py same A B TOL   exits 0 when every voxel of A (active voxels of a VDB grid,
                    all voxels of a NIfTI file; FILE:GRID names a VDB grid) has, at the same world position, a voxel of
                    B within TOL of its value, and every voxel of B not at a voxel of A
                    holds A's background (A's voxels and B's must coincide in world space)
  mkconvert.py linear FILE NX NY NZ   exits 0 when FILE (NIfTI or VDB) has NX x NY x NZ
                    voxels, each equal to linear.vdb's field at its world position (1e-5)
  mkconvert.py df3 FILE VDB LO HI BITS   exits 0 when the df3 file holds VDB's voxels
                    (its active box padded by one background voxel on every side) as
                    round(clamp((v - LO) / (HI - LO)) (2^BITS - 1))
"""
import struct
import sys

import numpy as np

BLOB_LO = (3, -4, 6)
BLOB_N = (28, 24, 20)
LIN_LO = (2, 1, 0)
LIN_N = (11, 9, 7)


def rotation(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    x, y, z = axis
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                     [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
                     [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]])


def vdb_matrix(a):
    """OpenVDB's 4x4 row-vector matrix for the column-vector 3x4 affine a."""
    return [[a[0][0], a[1][0], a[2][0], 0], [a[0][1], a[1][1], a[2][1], 0],
            [a[0][2], a[1][2], a[2][2], 0], [a[0][3], a[1][3], a[2][3], 1]]


def blob_affine():
    r = rotation((1, 2, 0.5), np.radians(35)) @ np.diag([0.05, 0.08, 0.065])
    return np.hstack([r, [[0.3], [-0.2], [0.5]]])


def blob_values():
    i, j, k = np.meshgrid(*[np.arange(n, dtype=float) for n in BLOB_N], indexing="ij")
    p = np.stack([i, j, k], -1)
    f = np.exp(-np.sum(((p - (12, 11, 9)) / (6, 5, 4.5)) ** 2, -1))
    f += 0.45 * np.exp(-np.sum(((p - (19, 14, 12)) / (3.5, 3, 3)) ** 2, -1))
    f *= 0.95 / f.max()
    return np.where(f >= 1e-3, f, 0).astype(np.float32)


def lin_affine():
    r = rotation((0.2, 0.4, 1), np.radians(-25)) @ np.diag([0.1, 0.12, 0.15])
    return np.hstack([r, [[-0.4], [0.1], [0.25]]])


def make(out):
    import pyopenvdb as vdb
    import nibabel as nib

    grids = []
    for name, scale in (("density", 1.0), ("heat", 0.5)):
        g = vdb.FloatGrid()
        g.background = 0.0
        g.copyFromArray(blob_values() * np.float32(scale), ijk=BLOB_LO, tolerance=0)
        g.transform = vdb.createLinearTransform(vdb_matrix(blob_affine()))
        g.name = name
        grids.append(g)
    vdb.write(out + "/blob.vdb", grids=grids)

    i, j, k = np.meshgrid(*[np.arange(n, dtype=float) for n in (24, 20, 16)], indexing="ij")
    p = np.stack([i, j, k], -1)
    f = 180 * np.exp(-np.sum(((p - (9, 9, 7)) / (5, 4.5, 4)) ** 2, -1))
    f += 60 * np.exp(-np.sum(((p - (15, 12, 9)) / (3, 3, 2.5)) ** 2, -1))
    f = np.where(f >= 0.2, np.minimum(f, 180), 0).astype(np.float32)
    a = np.eye(4)
    a[:3, :3] = rotation((0.3, 1, 0.2), np.radians(20)) @ np.diag([-1.5, 1.2, 1.8])
    a[:3, 3] = (20, -12, 6)
    img = nib.Nifti1Image(f, a)
    img.set_sform(a, code=1)
    img.set_qform(a, code=1)
    nib.save(img, out + "/oblique.nii.gz")

    g = vdb.FloatGrid()
    g.background = 0.0
    i, j, k = np.meshgrid(*[np.arange(n, dtype=float) + o for n, o in zip(LIN_N, LIN_LO)],
                          indexing="ij")
    g.copyFromArray((1 + 0.1 * i + 0.2 * j + 0.3 * k).astype(np.float32), ijk=LIN_LO,
                    tolerance=0)
    g.transform = vdb.createLinearTransform(vdb_matrix(lin_affine()))
    g.name = "ramp"
    vdb.write(out + "/linear.vdb", grids=[g])


def load(path):
    """(values as a dict {(i, j, k): v} of the active voxels, background, 3x4 affine)."""
    path, _, name = path.partition(":")
    if path.endswith(".vdb"):
        import pyopenvdb as vdb
        g = vdb.read(path, name) if name else vdb.readAll(path)[0][0]
        t = g.transform
        o = np.array(t.indexToWorld((0, 0, 0)))
        a = np.column_stack([np.array(t.indexToWorld(e)) - o for e in np.eye(3)] + [o])
        vals = {}
        for it in g.citerOnValues():
            if it.count == 1:
                vals[tuple(it.min)] = it.value
            else:
                lo, hi = it.min, it.max
                for q in np.ndindex(*(np.array(hi) - lo + 1)):
                    vals[tuple(np.array(lo) + q)] = it.value
        return vals, g.background, a
    import nibabel as nib
    img = nib.load(path)
    d = np.asarray(img.get_fdata(dtype=np.float64))
    return {q: d[q] for q in np.ndindex(*d.shape)}, 0.0, img.affine[:3]


def world(a, q):
    return a[:, :3] @ np.asarray(q, float) + a[:, 3]


def same(pa, pb, tol):
    va, bg, aa = load(pa)
    vb, _, ab = load(pb)
    inv = np.linalg.inv(ab[:, :3])
    seen, worst = set(), 0.0
    for q, v in va.items():
        x = inv @ (world(aa, q) - ab[:, 3])
        r = tuple(int(c) for c in np.round(x))
        if np.max(np.abs(x - r)) > 1e-3:
            print("voxel %s of %s is at index %s of %s, not at a voxel" % (q, pa, x, pb))
            return 1
        w = vb.get(r, bg)
        seen.add(r)
        worst = max(worst, abs(w - v))
    stray = [abs(w - bg) for r, w in vb.items() if r not in seen]
    worst = max([worst] + stray)
    print("%d voxels, worst difference %.3g" % (len(va), worst))
    return 0 if worst <= tol else 1


def linear(path, n):
    vals, _, a = load(path)
    box = np.array([q for q in vals]).ptp(0) + 1 if vals else np.zeros(3)
    if list(box) != n:
        print("%s: %s voxels, not %s" % (path, list(box), n))
        return 1
    src = lin_affine()
    inv = np.linalg.inv(src[:, :3])
    worst = 0.0
    for q, v in vals.items():
        i, j, k = inv @ (world(a, q) - src[:, 3])
        worst = max(worst, abs(v - (1 + 0.1 * i + 0.2 * j + 0.3 * k)))
    print("%d voxels, worst error %.3g" % (len(vals), worst))
    return 0 if worst <= 1e-5 else 1


def df3(path, pv, lo, hi, bits):
    raw = open(path, "rb").read()
    n = struct.unpack(">3H", raw[:6])
    vals, bg, _ = load(pv)
    qs = np.array(list(vals))
    qmin, qmax = qs.min(0), qs.max(0)
    if list(n) != list(qmax - qmin + 3):
        print("%s: %s voxels, want %s" % (path, n, qmax - qmin + 3))
        return 1
    full = 2 ** bits - 1
    fmt = {8: "B", 16: "H", 32: "I"}[bits]
    got = np.array(struct.unpack(">%d%s" % (n[0] * n[1] * n[2], fmt), raw[6:]), np.float64)
    got = got.reshape(n[2], n[1], n[0])
    bad = 0
    for k in range(n[2]):
        for j in range(n[1]):
            for i in range(n[0]):
                v = vals.get(tuple(qmin - 1 + (i, j, k)), bg)
                want = round(min(max((v - lo) / (hi - lo), 0.0), 1.0) * full)
                bad += abs(got[k, j, i] - want) > 1
    print("%d voxels, %d differ" % (got.size, bad))
    return 0 if bad == 0 else 1


def main(argv):
    if len(argv) == 3 and argv[1] == "make":
        make(argv[2])
        return 0
    if len(argv) == 3 and argv[1] == "range":
        vals, bg, _ = load(argv[2])
        v = list(vals.values()) + [bg]
        print("%.9g %.9g" % (min(v), max(v)))
        return 0
    if len(argv) == 5 and argv[1] == "same":
        return same(argv[2], argv[3], float(argv[4]))
    if len(argv) == 6 and argv[1] == "linear":
        return linear(argv[2], [int(x) for x in argv[3:6]])
    if len(argv) == 7 and argv[1] == "df3":
        return df3(argv[2], argv[3], float(argv[4]), float(argv[5]), int(argv[6]))
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
