#!/usr/bin/python3
"""simulate_smoke.py: the smoke plume and the fire of nimbus's VDB scenes, simulated here.

A small stable-fluids solver (Stam, "Stable Fluids", SIGGRAPH 1999; Fedkiw, Stam and Jensen,
"Visual Simulation of Smoke", SIGGRAPH 2001) on a collocated grid of cubic cells, in grid
units (one cell = 1, one step = 1):

  1. sources: smoke and heat (plume) or fuel and heat (fire) are added in a disc at the
     bottom, their strength and inflow velocity broken up by seeded noise so the plume is
     not symmetric;
  2. forces: buoyancy (up with temperature, down with smoke's weight) and vorticity
     confinement (Fedkiw et al.), which gives back the small curls that advection smooths;
  3. projection: the velocity is made divergence-free by solving a Poisson equation for the
     pressure with conjugate gradients (the floor is a wall, the sides and the top are open:
     pressure 0 beyond them);
  4. advection: every field is carried along the velocity semi-Lagrangianly (trace each
     cell's centre back one step and interpolate trilinearly there);
  5. fire only: fuel burns at a rate that grows with temperature, turning into heat and soot.

The result is written with pyopenvdb as sparse float grids (values below a threshold left
inactive, background 0, saved as half floats): "density" for the plume; "density",
"temperature" and "flame" for the fire (the names Blender and Houdini give them). The
transform puts the grid's bottom face on y = 0 and its centre on x = z = 0, 2 world units
tall.

Deterministic: the noise comes from numpy's PCG64 generator with a fixed seed, and
everything else is plain arithmetic in a fixed order. Run with Debian's python3 (numpy,
python3-openvdb):

    /usr/bin/python3 scenes/data/tools/simulate_smoke.py plume scenes/data/plume.vdb
    /usr/bin/python3 scenes/data/tools/simulate_smoke.py fire scenes/data/fire.vdb
"""

import argparse
import sys
import time

import numpy as np


# Everything that sets the look of the two simulations, in grid units.
PRESETS = {
	"plume": dict(
		steps=140, radius=4.0, smoke_in=1.0, heat_in=1.0, fuel_in=0.0, inflow=1.5,
		buoyancy=0.12, weight=0.02, vorticity=0.50, cooling=0.99, smoke_keep=0.998,
		burn=0.0, ignite=0.0, heat_of_burn=0.0, soot=0.0, jitter=0.6,
	),
	"fire": dict(
		steps=120, radius=7.0, smoke_in=0.0, heat_in=0.6, fuel_in=1.0, inflow=1.2,
		buoyancy=0.14, weight=0.01, vorticity=0.45, cooling=0.95, smoke_keep=0.995,
		burn=0.09, ignite=0.3, heat_of_burn=1.5, soot=0.5, jitter=0.8,
	),
}

SHAPE = (64, 96, 64)  # x, y (up), z cells
SEED = 14
CG_ITERATIONS = 60
THRESHOLD = 1e-3      # voxels below this are left inactive


class Grid:
	"""Index arrays and the trilinear gather shared by every field of one shape."""

	def __init__(self, shape):
		self.shape = shape
		nx, ny, nz = shape
		self.i, self.j, self.k = np.meshgrid(
			np.arange(nx, dtype=np.float32), np.arange(ny, dtype=np.float32),
			np.arange(nz, dtype=np.float32), indexing="ij")

	def backtrace(self, u, v, w):
		"""Corner indices and weights of the points one step upstream of every cell."""
		nx, ny, nz = self.shape
		x = np.clip(self.i - u, 0, nx - 1.001)
		y = np.clip(self.j - v, 0, ny - 1.001)
		z = np.clip(self.k - w, 0, nz - 1.001)
		x0, y0, z0 = (np.floor(a).astype(np.int64) for a in (x, y, z))
		fx, fy, fz = x - x0, y - y0, z - z0
		base = (x0 * ny + y0) * nz + z0
		return base, fx, fy, fz

	def sample(self, f, trace):
		"""f trilinearly interpolated at the traced points."""
		base, fx, fy, fz = trace
		_, ny, nz = self.shape
		flat = f.ravel()
		sx, sy = ny * nz, nz

		def lerp_z(b):
			return flat[b] * (1 - fz) + flat[b + 1] * fz

		def lerp_yz(b):
			return lerp_z(b) * (1 - fy) + lerp_z(b + sy) * fy

		return (lerp_yz(base) * (1 - fx) + lerp_yz(base + sx) * fx).astype(np.float32)


def shifted(f, axis, step, floor_wall=False):
	"""f moved by one cell along axis (step +1: the value of the next cell), with 0 beyond
	the open sides, or the cell's own value beyond the floor (a wall: zero gradient)."""
	out = np.zeros_like(f)
	src = [slice(None)] * 3
	dst = [slice(None)] * 3
	if step > 0:
		src[axis], dst[axis] = slice(1, None), slice(0, -1)
	else:
		src[axis], dst[axis] = slice(0, -1), slice(1, None)
	out[tuple(dst)] = f[tuple(src)]
	if floor_wall and axis == 1 and step < 0:
		out[:, 0, :] = f[:, 0, :]
	return out


def neg_laplacian(p):
	"""-Laplacian of p (7 points), pressure 0 beyond the open sides, a wall at the floor;
	symmetric positive definite, so conjugate gradients converge."""
	s = 6 * p
	for axis in range(3):
		s -= shifted(p, axis, 1, True) + shifted(p, axis, -1, True)
	return s


def central(f, axis):
	"""Central difference of f along axis (one-sided where a neighbour is missing)."""
	return 0.5 * (shifted(f, axis, 1, True) - shifted(f, axis, -1, True))


def project(u, v, w, iterations):
	"""Subtract the pressure gradient so the velocity has (nearly) no divergence."""
	div = central(u, 0) + central(v, 1) + central(w, 2)
	p = np.zeros_like(div)
	r = -div - neg_laplacian(p)
	d = r.copy()
	rr = float(np.vdot(r, r))
	for _ in range(iterations):
		ad = neg_laplacian(d)
		alpha = rr / max(float(np.vdot(d, ad)), 1e-30)
		p += alpha * d
		r -= alpha * ad
		rr_new = float(np.vdot(r, r))
		if rr_new < 1e-12:
			break
		d = r + (rr_new / rr) * d
		rr = rr_new
	# -Lap(p) = -div, so u - grad p has div u - Lap p = 0.
	return u - central(p, 0), v - central(p, 1), w - central(p, 2)


def vorticity_force(u, v, w, eps):
	"""Fedkiw et al.'s confinement: eps * (N x omega), N the unit gradient of |omega|."""
	ox = central(w, 1) - central(v, 2)
	oy = central(u, 2) - central(w, 0)
	oz = central(v, 0) - central(u, 1)
	mag = np.sqrt(ox * ox + oy * oy + oz * oz)
	nx, ny, nz = central(mag, 0), central(mag, 1), central(mag, 2)
	norm = np.sqrt(nx * nx + ny * ny + nz * nz) + 1e-6
	nx, ny, nz = nx / norm, ny / norm, nz / norm
	return (eps * (ny * oz - nz * oy), eps * (nz * ox - nx * oz), eps * (nx * oy - ny * ox))


def source_disc(shape, radius):
	"""A soft disc of the given radius on the floor (cells 1..4 in y), centred in x, z."""
	nx, ny, nz = shape
	i, k = np.meshgrid(np.arange(nx), np.arange(nz), indexing="ij")
	r = np.hypot(i - (nx - 1) / 2, k - (nz - 1) / 2)
	disc = np.clip(radius + 0.5 - r, 0, 1).astype(np.float32)
	mask = np.zeros(shape, np.float32)
	mask[:, 1:5, :] = disc[:, None, :]
	return mask


def simulate(kind, shape, seed, steps=None, log=None):
	"""Run one preset; returns a dict of float32 fields indexed [x, y, z]."""
	par = dict(PRESETS[kind])
	if steps is not None:
		par["steps"] = steps
	rng = np.random.Generator(np.random.PCG64(seed))
	grid = Grid(shape)
	zero = lambda: np.zeros(shape, np.float32)
	u, v, w = zero(), zero(), zero()
	smoke, heat, fuel = zero(), zero(), zero()
	flame = zero()
	disc = source_disc(shape, par["radius"])
	nx, _, nz = shape
	for step in range(par["steps"]):
		# 1. sources, modulated by a coarse noise that changes every step.
		coarse = rng.random((nx // 8 + 2, 1, nz // 8 + 2)).astype(np.float32)
		noise = np.repeat(np.repeat(coarse, 8, 0), 8, 2)[:nx, :, :nz]
		amount = disc * (0.5 + 0.5 * noise)
		smoke = np.maximum(smoke, par["smoke_in"] * amount)
		heat = np.maximum(heat, par["heat_in"] * amount)
		fuel = np.maximum(fuel, par["fuel_in"] * amount)
		kick = (rng.random(2) - 0.5) * par["jitter"]
		v = np.where(disc > 0, par["inflow"] * (0.5 + noise) * disc, v)
		u = u + disc * kick[0]
		w = w + disc * kick[1]

		# 2. forces.
		v = v + par["buoyancy"] * heat - par["weight"] * smoke
		fu, fv, fw = vorticity_force(u, v, w, par["vorticity"])
		u, v, w = u + fu, v + fv, w + fw
		v[:, 0, :] = np.maximum(v[:, 0, :], 0)

		# 3. projection, 4. advection (velocity by itself, then the scalars), projection.
		u, v, w = project(u, v, w, CG_ITERATIONS)
		trace = grid.backtrace(u, v, w)
		u, v, w = grid.sample(u, trace), grid.sample(v, trace), grid.sample(w, trace)
		smoke = grid.sample(smoke, trace) * par["smoke_keep"]
		heat = grid.sample(heat, trace) * par["cooling"]
		fuel = grid.sample(fuel, trace)

		# 5. combustion: fuel above the ignition temperature burns.
		if par["burn"] > 0:
			hot = np.clip((heat - par["ignite"]) / max(par["ignite"], 1e-6) + 1, 0, 2)
			burnt = np.minimum(fuel, par["burn"] * fuel * hot + 0.02 * fuel)
			fuel -= burnt
			heat += par["heat_of_burn"] * burnt
			smoke += par["soot"] * burnt
			flame = burnt / (2 * par["burn"] + 0.02)  # 1 where the most fuel burns hottest
		if log and (step % 10 == 0 or step == par["steps"] - 1):
			log("step %3d/%d: smoke %.0f, heat %.0f, fuel %.0f, max |v| %.2f" % (
				step + 1, par["steps"], smoke.sum(), heat.sum(), fuel.sum(),
				float(np.sqrt(u * u + v * v + w * w).max())))
	fields = {"density": np.clip(smoke, 0, None)}
	if kind == "fire":
		fields["temperature"] = np.clip(heat, 0, None)
		fields["flame"] = np.clip(flame, 0, 1)
	return fields, par


def write_vdb(path, fields, shape, height=2.0, threshold=THRESHOLD):
	"""Sparse float grids, saved as half, with a transform that stands the grid's box on
	y = 0, centred on x = z = 0, `height` world units tall. Returns active voxel counts."""
	import pyopenvdb as vdb

	nx, ny, nz = shape
	size = height / ny
	# Voxel (i, j, k) is centred at index (i, j, k); its cell spans +-0.5 around it.
	offset = [(-(nx - 1) / 2) * size, 0.5 * size, (-(nz - 1) / 2) * size]
	matrix = [[size, 0, 0, 0], [0, size, 0, 0], [0, 0, size, 0], offset + [1]]
	grids, counts = [], {}
	for name, f in fields.items():
		g = vdb.FloatGrid()
		g.background = 0.0
		g.copyFromArray(np.where(f >= threshold, f, 0).astype(np.float32), tolerance=0)
		g.transform = vdb.createLinearTransform(matrix)
		g.name = name
		g.gridClass = vdb.GridClass.FOG_VOLUME
		g.saveFloatAsHalf = True
		g.prune()
		grids.append(g)
		counts[name] = g.activeVoxelCount()
	vdb.write(path, grids=grids, metadata={"creator": "nimbus scenes/data/tools/simulate_smoke.py"})
	return counts


def main(argv):
	ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
	ap.add_argument("kind", choices=sorted(PRESETS))
	ap.add_argument("output", help="the .vdb file to write")
	ap.add_argument("--seed", type=int, default=SEED)
	ap.add_argument("--steps", type=int, default=None, help="override the preset's steps")
	ap.add_argument("--npz", default=None, help="also save the dense fields (for previews)")
	args = ap.parse_args(argv)
	t0 = time.time()
	log = lambda s: print(s, file=sys.stderr)
	fields, par = simulate(args.kind, SHAPE, args.seed, args.steps, log)
	counts = write_vdb(args.output, fields, SHAPE)
	if args.npz:
		np.savez_compressed(args.npz, **fields)
	print("%s: %s grid %dx%dx%d, %d steps, seed %d, %.1f s; active voxels %s" % (
		args.output, args.kind, *SHAPE, par["steps"], args.seed, time.time() - t0,
		", ".join("%s %d" % kv for kv in counts.items())))
	return 0


if __name__ == "__main__":
	sys.exit(main(sys.argv[1:]))
