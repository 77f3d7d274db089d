#!/usr/bin/python3
"""make_phantom.py: the CT-like head scan of nimbus's medical scene, a 3-D Shepp-Logan phantom.

The geometry is the 3-D head phantom of ten ellipsoids that extends Shepp and Logan's 2-D
head ("The Fourier reconstruction of a head section", IEEE Trans. Nucl. Sci. 21, 1974), in
the form tabulated by Kak and Slaney ("Principles of Computerized Tomographic Imaging",
1988, table 3.1) for the x-y section and extended to 3-D with z half-axes and centres as in
P. Toft's thesis ("The Radon Transform", 1996, pp. 199-200) and in M. Schabel's phantom3d
(2006). The table below was typed from those publications' numbers; the code is this
project's own. Coordinates are normalised: the head fills [-1, 1]^3, x to the patient's
right, y anterior, z superior (RAS), so an axial slice shows the classic picture with the
nose at the top. Each ellipsoid is turned by phi degrees about the z axis through its own
centre (the two ventricles' tilt in Kak and Slaney's table); the further Euler angles some
3-D versions give are not used.

The grey values are not the paper's (their contrasts are 1-2 % and fit no scanner) but
Hounsfield-like, added up where ellipsoids overlap: air -1000, a scalp of soft tissue
(+20 HU, an ellipsoid this script adds 6 % outside the skull, since the original has none)
over a skull of bone (+1000 HU), brain 35 HU, the ventricles' fluid 8 HU and the small
"tumours" 65 HU.

Partial volume: each voxel is the mean of 3^3 point samples inside it, then blurred by a
Gaussian of 0.5 voxel (the scanner's point spread), plus correlated Gaussian noise of about
4 HU from numpy's PCG64 generator with a fixed seed, so the output is the same on every run.

Written as NIfTI-1 (.nii.gz), int16 with scl_slope 1 and scl_inter -1024 (stored value =
HU + 1024), 128^3 voxels of 1.5 mm (192 mm across), stored left to right (a negative x
step in the affine, as many scanners store) so a reader that ignores the affine's flip
shows the head mirrored (the phantom is not left-right symmetric), with the head's centre
at world (0, 0, 0) mm. The header is nibabel's, the bytes are written here, gzip's time
stamp 0: the file is byte-identical run to run.

    /usr/bin/python3 scenes/data/tools/make_phantom.py scenes/data/phantom_head.nii.gz
"""

import gzip
import sys

import numpy as np

# (HU added, half-axes a b c, centre x0 y0 z0, phi degrees about z): the first line is this
# script's scalp, the other ten the 3-D Shepp-Logan ellipsoids in the published order.
ELLIPSOIDS = [
	(+1020.0, 0.7314, 0.9752, 0.8586,   0.00,  0.0000,  0.00,   0),  # scalp (added)
	(+980.0,  0.6900, 0.9200, 0.8100,   0.00,  0.0000,  0.00,   0),  # a: skull
	(-965.0,  0.6624, 0.8740, 0.7800,   0.00, -0.0184,  0.00,   0),  # b: brain
	(-27.0,   0.1100, 0.3100, 0.2200,   0.22,  0.0000,  0.00, -18),  # c: right ventricle
	(-27.0,   0.1600, 0.4100, 0.2800,  -0.22,  0.0000,  0.00,  18),  # d: left ventricle
	(+30.0,   0.2100, 0.2500, 0.4100,   0.00,  0.3500, -0.15,   0),  # e
	(+30.0,   0.0460, 0.0460, 0.0500,   0.00,  0.1000,  0.25,   0),  # f
	(+30.0,   0.0460, 0.0460, 0.0500,   0.00, -0.1000,  0.25,   0),  # g
	(+30.0,   0.0460, 0.0230, 0.0500,  -0.08, -0.6050,  0.00,   0),  # h
	(+30.0,   0.0230, 0.0230, 0.0200,   0.00, -0.6060,  0.00,   0),  # i
	(+30.0,   0.0230, 0.0460, 0.0200,   0.06, -0.6050,  0.00,   0),  # j
]
AIR = -1000.0
N = 128
VOXEL_MM = 1.5
HALF_MM = N * VOXEL_MM / 2      # world mm of normalised coordinate 1
SUPERSAMPLE = 3
BLUR_VOXELS = 0.5
NOISE_HU = 4.0
SEED = 27
INTERCEPT = -1024


def affine():
	"""Index to RAS world mm: x stored right to left (negative step), centre at 0."""
	c = (N - 1) / 2
	return np.array([
		[-VOXEL_MM, 0, 0, c * VOXEL_MM],
		[0, VOXEL_MM, 0, -c * VOXEL_MM],
		[0, 0, VOXEL_MM, -c * VOXEL_MM],
		[0, 0, 0, 1]], dtype=np.float64)


def phantom(x, y, z):
	"""HU at normalised points (arrays of one shape)."""
	hu = np.full(x.shape, AIR, np.float32)
	for value, a, b, c, x0, y0, z0, phi in ELLIPSOIDS:
		t = np.radians(phi)
		dx, dy, dz = x - x0, y - y0, z - z0
		# The point in the ellipsoid's own axes (turned by -phi about z).
		u = dx * np.cos(t) + dy * np.sin(t)
		v = -dx * np.sin(t) + dy * np.cos(t)
		inside = (u / a) ** 2 + (v / b) ** 2 + (dz / c) ** 2 <= 1
		hu[inside] += value
	return hu


def sample_volume():
	"""Each voxel's mean over SUPERSAMPLE^3 points spread evenly inside it, in index order
	[i, j, k], placed by the affine."""
	m = affine()
	s = SUPERSAMPLE
	sub = (np.arange(s) + 0.5) / s - 0.5            # offsets inside a voxel
	ii, jj = np.meshgrid(np.arange(N), np.arange(N), indexing="ij")
	out = np.zeros((N, N, N), np.float32)
	for k in range(N):
		acc = np.zeros((N, N), np.float32)
		for di in sub:
			for dj in sub:
				for dk in sub:
					ijk = (ii + di, jj + dj, np.full(ii.shape, k + dk))
					world = [m[r, 0] * ijk[0] + m[r, 1] * ijk[1] + m[r, 2] * ijk[2] + m[r, 3]
						 for r in range(3)]
					acc += phantom(*(w / HALF_MM for w in world))
		out[:, :, k] = acc / s ** 3
	return out


def gaussian_blur(a, sigma):
	"""Separable Gaussian over the three axes, edges clamped."""
	r = max(1, int(np.ceil(3 * sigma)))
	taps = np.exp(-0.5 * (np.arange(-r, r + 1) / sigma) ** 2)
	taps /= taps.sum()
	for axis in range(3):
		pad = [(0, 0)] * 3
		pad[axis] = (r, r)
		p = np.pad(a, pad, mode="edge")
		acc = np.zeros_like(a)
		for t, w in enumerate(taps):
			sl = [slice(None)] * 3
			sl[axis] = slice(t, t + a.shape[axis])
			acc += w * p[tuple(sl)]
		a = acc
	return a


def scan():
	"""The phantom as a scanner would give it: partial volume, blur and noise, in HU."""
	hu = gaussian_blur(sample_volume(), BLUR_VOXELS)
	rng = np.random.Generator(np.random.PCG64(SEED))
	noise = gaussian_blur(rng.standard_normal(hu.shape).astype(np.float32), 0.7)
	noise *= NOISE_HU / noise.std()
	return hu + noise


def write_nifti(path, hu):
	import nibabel as nib

	raw = np.clip(np.rint(hu - INTERCEPT), -32768, 32767).astype(np.int16)
	hdr = nib.Nifti1Header()
	hdr.set_data_shape(raw.shape)
	hdr.set_data_dtype(np.int16)
	hdr.set_zooms((VOXEL_MM,) * 3)
	hdr.set_xyzt_units("mm", "sec")
	hdr.set_qform(affine(), code=1)
	hdr.set_sform(affine(), code=1)
	hdr.set_slope_inter(1.0, float(INTERCEPT))
	hdr["descrip"] = b"nimbus 3-D Shepp-Logan head phantom, HU"
	hdr["vox_offset"] = 352
	hdr["cal_min"], hdr["cal_max"] = -1000, 1000
	with open(path, "wb") as f, gzip.GzipFile(filename="", mode="wb", fileobj=f, mtime=0) as z:
		z.write(hdr.binaryblock)
		z.write(b"\0\0\0\0")                     # no extensions
		z.write(raw.tobytes(order="F"))           # i fastest, as NIfTI stores
	return raw


def main(argv):
	if len(argv) != 1:
		print(__doc__, file=sys.stderr)
		return 2
	hu = scan()
	raw = write_nifti(argv[0], hu)
	print("%s: %dx%dx%d int16, %.1f mm voxels, HU %d..%d" % (
		argv[0], *raw.shape, VOXEL_MM, raw.min() + INTERCEPT, raw.max() + INTERCEPT))
	return 0


if __name__ == "__main__":
	sys.exit(main(sys.argv[1:]))
