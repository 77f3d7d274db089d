#!/usr/bin/python3
"""make_files.py DIR: from DIR/blob.df3 (tests/mkvdb), the same blob as the other volume
files nimbus reads, for tests/test_volume_files.sh:
  blob.raw       the df3's voxels without its header (uint8; placed as df3 is)
  blob_be.raw    the same as big-endian uint16 (raw * 257, so the same values / 65535)
  blob.nii       NIfTI-1 float32, raw / 255, affine (2/32) i - 1 (blob.df3 under scale 2 translate -1)
  blob_hu.nii.gz NIfTI-1 int16 with scl_slope 1000/255, scl_inter -500: values 1000 v - 500
  blob_rgb.vdb   OpenVDB vec3 grid "color" (v, v/2, 0) and float grid "density" v, placed as blob.nii
"""
import sys
import numpy as np
import nibabel as nib
import pyopenvdb as vdb

d = sys.argv[1]
data = open(d + "/blob.df3", "rb").read()
nx, ny, nz = (int.from_bytes(data[k:k + 2], "big") for k in (0, 2, 4))
raw = np.frombuffer(data[6:], dtype=np.uint8).reshape(nz, ny, nx)  # z slowest
open(d + "/blob.raw", "wb").write(raw.tobytes())
open(d + "/blob_be.raw", "wb").write((raw.astype(">u2") * 257).tobytes())
v = raw.transpose(2, 1, 0).astype(np.float64) / 255.0  # [x, y, z]
aff = np.diag([2.0 / nx, 2.0 / ny, 2.0 / nz, 1.0])
aff[:3, 3] = -1.0
nib.save(nib.Nifti1Image(v.astype(np.float32), aff), d + "/blob.nii")
img = nib.Nifti1Image(np.round(raw.transpose(2, 1, 0).astype(np.float64)).astype(np.int16), aff)
img.header.set_slope_inter(1000.0 / 255.0, -500.0)
nib.save(img, d + "/blob_hu.nii.gz")
c = np.zeros(v.shape + (3,), dtype=np.float32)
c[..., 0] = v
c[..., 1] = v / 2
col = vdb.Vec3SGrid()
col.copyFromArray(c, tolerance=(0, 0, 0))
col.name = "color"
den = vdb.FloatGrid()
den.copyFromArray(v.astype(np.float32), tolerance=0)
den.name = "density"
for g in (col, den):
    g.transform = vdb.createLinearTransform([[2.0 / nx, 0, 0, 0], [0, 2.0 / ny, 0, 0],
                                             [0, 0, 2.0 / nz, 0], [-1, -1, -1, 1]])
vdb.write(d + "/blob_rgb.vdb", grids=[col, den])
