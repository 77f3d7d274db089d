/* hfield.c: a height field's data (its heights, POV-Ray's block grid and smoothed
 * normals), its inside test, normals and bounds. The ray walk is hfield_ray.c's.
 *
 * Everything is computed in grid space (hfield.h); o->trans holds the scale to the unit
 * cube followed by the object's own transforms, composed as POV-Ray composes them, so
 * the grid-space ray is bit for bit the one POV-Ray walks.
 */
#include <math.h>
#include <string.h>

#include "scene/hfield.h"
#include "scene/shape_int.h"

/* POV-Ray's margin around the heights (HFIELD_OFFSET). */
#define HF_OFFSET 0.001

static double height_at(const struct nb_hfield *hf, int x, int z)
{
	return (double)hf->map[(size_t)z * (size_t)hf->nx + (size_t)x];
}

/* ---- smoothed normals ---- */

/* v / |v|, or straight up for a vector shorter than NB_EPSILON (POV-Ray's rule). */
static nb_vec3 unit_or_up(nb_vec3 v)
{
	double len = nb_v3_len(v);
	return fabs(len) > NB_EPSILON ? nb_v3_scale(v, 1.0 / len) : nb_v3(0.0, 1.0, 0.0);
}

/* The upward unit normal of one triangle of the fan around a grid point, from its two
 * edges' height differences: with edge vectors of length 1 across the grid, the cross
 * product POV-Ray forms, (c - a) x (b - a), has y = 1 and x, z the differences with
 * their signs (the zero products drop out exactly), so these are its values bit for bit. */
static nb_vec3 fan_normal(double nx, double nz)
{
	return unit_or_up(nb_v3(nx, 1.0, nz));
}

/* Each point's normal: the sum of the unit normals of the four triangles that fan around
 * it to its neighbours right, up, left and down (those on the grid), made unit and stored
 * as shorts (times 32767, truncated). */
static int16_t (*smooth_normals(struct nb_arena *arena, const struct nb_hfield *hf))[3]
{
	int16_t (*out)[3] = nb_arena_alloc(arena, (size_t)hf->nx * (size_t)hf->nz * sizeof *out);
	if (!out)
		return NULL;
	for (int z = 0; z < hf->nz; z++)
		for (int x = 0; x < hf->nx; x++) {
			double h = height_at(hf, x, z);
			int r = x + 1 < hf->nx, l = x > 0, u = z + 1 < hf->nz, d = z > 0;
			double dr = r ? height_at(hf, x + 1, z) - h : 0.0;
			double dl = l ? height_at(hf, x - 1, z) - h : 0.0;
			double du = u ? height_at(hf, x, z + 1) - h : 0.0;
			double dd = d ? height_at(hf, x, z - 1) - h : 0.0;
			nb_vec3 sum = nb_v3(0, 0, 0);
			/* right-up, up-left, left-down, down-right */
			if (r && u)
				sum = nb_v3_add(sum, fan_normal(-dr, -du));
			if (u && l)
				sum = nb_v3_add(sum, fan_normal(dl, -du));
			if (l && d)
				sum = nb_v3_add(sum, fan_normal(dl, dd));
			if (d && r)
				sum = nb_v3_add(sum, fan_normal(-dr, dd));
			/* nx, nz >= 2: every point has a neighbour on two sides. */
			nb_vec3 n = unit_or_up(sum);
			int16_t *o = out[(size_t)z * (size_t)hf->nx + (size_t)x];
			o[0] = (int16_t)(32767.0 * n.x);
			o[1] = (int16_t)(32767.0 * n.y);
			o[2] = (int16_t)(32767.0 * n.z);
		}
	return out;
}

/* ---- blocks ---- */

/* POV-Ray's block grid: about sqrt(cells) blocks along each axis, each block's heights
 * over its cells and the point row and column beyond them. */
static struct nb_hfield_block *build_blocks(struct nb_arena *arena, struct nb_hfield *hf)
{
	int last_x = hf->nx - 2, last_z = hf->nz - 2; /* the last cell's indices */
	int bx = (int)sqrt((double)last_x), bz = (int)sqrt((double)last_z);
	bx = bx > 1 ? bx : 1;
	bz = bz > 1 ? bz : 1;
	int wx = (int)ceil((double)hf->nx / (double)bx);
	int wz = (int)ceil((double)hf->nz / (double)bz);
	if (bx * wx < hf->nx)
		bx++;
	if (bz * wz < hf->nz)
		bz++;
	hf->bx = bx;
	hf->bz = bz;
	hf->bw_x = wx;
	hf->bw_z = wz;
	struct nb_hfield_block *b = nb_arena_alloc(arena, (size_t)bx * (size_t)bz * sizeof *b);
	if (!b)
		return NULL;
	for (int j = 0; j < bz; j++)
		for (int i = 0; i < bx; i++) {
			struct nb_hfield_block *k = &b[j * bx + i];
			k->xmin = i * wx;
			k->zmin = j * wz;
			k->xmax = (i + 1) * wx - 1 < last_x ? (i + 1) * wx - 1 : last_x;
			k->zmax = (j + 1) * wz - 1 < last_z ? (j + 1) * wz - 1 : last_z;
			double lo = INFINITY, hi = -INFINITY;
			for (int x = k->xmin; x <= k->xmax + 1; x++)
				for (int z = k->zmin; z <= k->zmax + 1; z++) {
					double y = height_at(hf, x, z);
					lo = fmin(lo, y);
					hi = fmax(hi, y);
				}
			k->ymin = fmax(lo, hf->lo.y) - HF_OFFSET;
			k->ymax = hi + HF_OFFSET;
		}
	return b;
}

struct nb_hfield *nb_hfield_new(struct nb_arena *arena, int nx, int nz, const uint16_t *heights,
				double water, int smooth)
{
	if (nx < 2 || nz < 2)
		return NULL;
	struct nb_hfield *hf = nb_arena_alloc(arena, sizeof *hf);
	uint16_t *map = nb_arena_alloc(arena, (size_t)nx * (size_t)nz * sizeof *map);
	if (!hf || !map)
		return NULL;
	memset(hf, 0, sizeof *hf);
	memcpy(map, heights, (size_t)nx * (size_t)nz * sizeof *map);
	hf->nx = nx;
	hf->nz = nz;
	hf->map = map;
	int lo = 65535, hi = 0;
	for (size_t i = 0; i < (size_t)nx * (size_t)nz; i++) {
		lo = map[i] < lo ? map[i] : lo;
		hi = map[i] > hi ? map[i] : hi;
	}
	hf->min_y = lo;
	hf->max_y = hi;
	hf->lo = nb_v3(0.0, fmax((double)lo, 65536.0 * water) - HF_OFFSET, 0.0);
	hf->hi = nb_v3(nx - 1.0, (double)hi + HF_OFFSET, nz - 1.0);
	if (smooth && !(hf->normals = (const int16_t (*)[3])smooth_normals(arena, hf)))
		return NULL;
	if (!(hf->blocks = build_blocks(arena, hf)))
		return NULL;
	hf->whole = (struct nb_hfield_block){0, nx - 2, 0, nz - 2, hf->lo.y, hf->hi.y};
	return hf;
}

int nb_hfield_attach(struct nb_object *o, struct nb_arena *arena, const struct nb_hfield *hf)
{
	struct nb_transform *t = nb_arena_alloc(arena, sizeof *t);
	if (!t)
		return -1;
	/* POV-Ray's reciprocals: 1 / (n - 1) and 1 / 65536, inverted once more for the
	 * inverse matrix (nb_transform_scale does the same). */
	nb_transform_scale(t, nb_v3(1.0 / (hf->nx - 1.0), 1.0 / 65536.0, 1.0 / (hf->nz - 1.0)));
	o->trans = t;
	o->u.hfield.data = hf;
	o->u.hfield.hierarchy = 1;
	return 0;
}

/* ---- inside, normal, bounds ---- */

int nb_hfield_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	const struct nb_hfield *hf = o->u.hfield.data;
	nb_vec3 q = nb_shape_local_point(o, p);
	double water = hf->lo.y;
	if (q.x < 0.0 || q.x >= hf->hi.x || q.z < 0.0 || q.z >= hf->hi.z || q.y >= hf->hi.y)
		return inv;
	if (q.y < water)
		return !inv;
	int px = (int)q.x, pz = (int)q.z;
	double fx = q.x - px, fz = q.z - pz;
	nb_vec3 corner, n;
	if (fx + fz < 1.0) {
		double y1 = fmax(height_at(hf, px, pz), water);
		double y2 = fmax(height_at(hf, px + 1, pz), water);
		double y3 = fmax(height_at(hf, px, pz + 1), water);
		corner = nb_v3(px, y1, pz);
		n = nb_v3(y1 - y2, 1.0, y1 - y3);
	} else {
		/* The far triangle, seen from its corner (x + 1, z + 1). */
		px = (int)ceil(q.x);
		pz = (int)ceil(q.z);
		double y1 = fmax(height_at(hf, px, pz), water);
		double y2 = fmax(height_at(hf, px - 1, pz), water);
		double y3 = fmax(height_at(hf, px, pz - 1), water);
		corner = nb_v3(px, y1, pz);
		n = nb_v3(y2 - y1, 1.0, y3 - y1);
	}
	return nb_v3_dot(q, n) < nb_v3_dot(corner, n) ? !inv : inv;
}

/* The smoothed normal at a grid-space point: the four corner normals of its cell, each
 * taken to the world and made unit, blended bilinearly. */
static nb_vec3 smooth_normal(const struct nb_object *o, nb_vec3 q)
{
	const struct nb_hfield *hf = o->u.hfield.data;
	int px = (int)q.x, pz = (int)q.z;
	px = px > hf->nx - 2 ? hf->nx - 2 : px;
	pz = pz > hf->nz - 2 ? hf->nz - 2 : pz;
	double fx = q.x - px, fz = q.z - pz;
	nb_vec3 c[4];
	for (int k = 0; k < 4; k++) {
		const int16_t *s = hf->normals[(size_t)(pz + k / 2) * (size_t)hf->nx + (size_t)(px + k % 2)];
		c[k] = nb_shape_world_normal(o, nb_v3(s[0], s[1], s[2]));
	}
	double u = 1.0 - fx, v = 1.0 - fz;
	nb_vec3 r;
	r.x = v * (u * c[0].x + fx * c[1].x) + fz * (u * c[2].x + fx * c[3].x);
	r.y = v * (u * c[0].y + fx * c[1].y) + fz * (u * c[2].y + fx * c[3].y);
	r.z = v * (u * c[0].z + fx * c[1].z) + fz * (u * c[2].z + fx * c[3].z);
	return nb_v3_norm(r);
}

nb_vec3 nb_hfield_normal(const struct nb_object *o, const struct nb_isect *h)
{
	const struct nb_hfield *hf = o->u.hfield.data;
	if (hf->normals)
		return smooth_normal(o, nb_shape_local_point(o, h->p));
	/* The triangle that was hit: elem is its cell, the face 0 the near triangle. */
	int x = h->elem % hf->nx, z = h->elem / hf->nx;
	nb_vec3 n;
	if (NB_PART_FACE(h->part) == 0) {
		double y1 = height_at(hf, x, z);
		n = nb_v3(y1 - height_at(hf, x + 1, z), 1.0, y1 - height_at(hf, x, z + 1));
	} else {
		double y4 = height_at(hf, x + 1, z + 1);
		n = nb_v3(height_at(hf, x, z + 1) - y4, 1.0, height_at(hf, x + 1, z) - y4);
	}
	return nb_shape_world_normal(o, n);
}

struct nb_bbox nb_hfield_bbox(const struct nb_object *o)
{
	const struct nb_hfield *hf = o->u.hfield.data;
	struct nb_bbox b = {hf->lo, hf->hi};
	return nb_bbox_pad(o->trans ? nb_transform_bbox(o->trans, b) : b);
}
