#!/usr/bin/python3
"""preview.py: PNG previews of the volumes in scenes/data, with numpy and zlib only.

    /usr/bin/python3 scenes/data/tools/preview.py vdb scenes/data/plume.vdb density out.png
    /usr/bin/python3 scenes/data/tools/preview.py nifti scenes/data/phantom_head.nii.gz out.png

vdb: each named grid is read back from the file (so the preview checks what was written)
and shown twice side by side: its projection along z (1 - exp(-k sum), seen from the
front, y up) and its middle z slice. nifti: three orthogonal middle slices (axial, coronal,
sagittal) of the scan in Hounsfield-like units through a window of [-200, 200] HU beside
the same through [-1000, 1500], so both soft tissue and bone show.
"""

import struct
import sys
import zlib

import numpy as np


def write_png(path, rgb):
	"""rgb: uint8 array (h, w, 3), row 0 at the top."""
	h, w, _ = rgb.shape
	raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(h))

	def chunk(tag, data):
		return (struct.pack(">I", len(data)) + tag + data
			+ struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))

	with open(path, "wb") as f:
		f.write(b"\x89PNG\r\n\x1a\n")
		f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)))
		f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
		f.write(chunk(b"IEND", b""))


def grey(a):
	a = np.clip(a, 0, 1)
	return np.repeat((a * 255 + 0.5).astype(np.uint8)[..., None], 3, axis=2)


def upscale(img, n):
	return np.repeat(np.repeat(img, n, 0), n, 1)


def read_vdb_dense(path, names):
	"""The named grids as dense arrays over the union of their active boxes and index 0."""
	import pyopenvdb as vdb
	grids = [vdb.read(path, name) for name in names]
	boxes = [g.evalActiveVoxelBoundingBox() for g in grids]
	lo = [min([0] + [b[0][c] for b in boxes]) for c in range(3)]
	hi = [max(b[1][c] for b in boxes) for c in range(3)]
	shape = tuple(h - l + 1 for l, h in zip(lo, hi))
	out = []
	for g in grids:
		a = np.zeros(shape, np.float32)
		g.copyToArray(a, ijk=tuple(lo))
		out.append((a, g))
	return out


def vdb_preview(path, names, out):
	panels = []
	for name, (a, g) in zip(names, read_vdb_dense(path, names)):
		proj = 1 - np.exp(-0.08 * a.sum(axis=2))          # [x, y]
		mid = a[:, :, a.shape[2] // 2] / max(a.max(), 1e-6)
		for p in (proj, mid):
			img = grey(p.T[::-1])                            # y up
			panels.append(img)
			panels.append(np.full((img.shape[0], 2, 3), 80, np.uint8))
		print("%s: %s active %d, bbox %s, max %.3f, voxel %s" % (
			path, name, g.activeVoxelCount(), g.evalActiveVoxelBoundingBox(), a.max(),
			g.transform.voxelSize()))
	write_png(out, upscale(np.concatenate(panels, axis=1), 3))


def nifti_preview(path, out):
	import nibabel as nib
	img = nib.load(path)
	hu = np.asarray(img.dataobj, dtype=np.float32)    # slope and intercept applied
	ci, cj, ck = (s // 2 for s in hu.shape)
	slices = [hu[:, :, ck], hu[:, cj, :], hu[ci, :, :]]
	rows = []
	for lo, hi in ((-200, 200), (-1000, 1500)):
		row = []
		for s in slices:
			row.append(grey((s.T[::-1] - lo) / (hi - lo)))
			row.append(np.full((s.shape[1], 2, 3), 80, np.uint8))
		rows.append(np.concatenate(row, axis=1))
	print("%s: shape %s, HU %.0f..%.0f, affine\n%s" % (path, hu.shape, hu.min(), hu.max(),
							  img.affine))
	write_png(out, upscale(np.concatenate(rows, axis=0), 2))


def main(argv):
	if len(argv) >= 3 and argv[0] == "vdb":
		names = argv[2:-1] or ["density"]
		vdb_preview(argv[1], names, argv[-1])
	elif len(argv) == 3 and argv[0] == "nifti":
		nifti_preview(argv[1], argv[2])
	else:
		print(__doc__, file=sys.stderr)
		return 2
	return 0


if __name__ == "__main__":
	sys.exit(main(sys.argv[1:]))
