/* hfield_ray.c: a ray through a height field, the way POV-Ray 3.7 walks it, so the same
 * cells are tested in the same order with the same tolerances and the same first hit is
 * kept.
 *
 * The grid-space ray is clipped to the field's bounding box, then walked over POV-Ray's
 * block grid (when `hierarchy` is on and there is more than one block), skipping blocks
 * whose height range the ray's height over the block misses, and through each block cell
 * by cell with Musgrave's grid-tracing DDA along the axis the ray moves most along. Each
 * cell is tested against its two triangles; an object that is not a CSG child stops at
 * the first cell with a hit (hits a clip removes do not count), as POV-Ray does.
 */
#include <math.h>

#include "scene/hfield.h"
#include "scene/shape_int.h"

#define BOUND_HUGE 2.0e10
#define CLOSE_TOLERANCE 1.0e-6
#define HF_TOLERANCE 1.0e-6
#define HF_OFFSET 0.001

struct walk {
	const struct nb_object *o;
	const struct nb_hfield *hf;
	const struct nb_ray *ray;   /* the world ray, for hit points */
	nb_vec3 p, d;               /* the grid-space ray (t shared with the world ray) */
	double tmin, tmax;          /* where the ray is inside the bounding box */
	double limit;               /* the caller's tmax */
	int part_flag;              /* NB_PART_INVERTED or 0 */
	int all;                    /* a CSG child: every hit, not only the first cell's */
	struct nb_isect_stack *st;
	int pushed;
	int nomem;
};

/* The ray's depths into and out of the grid-space bounding box, POV-Ray's box test
 * (its tie rule for the y and z slabs included, which can keep an earlier exit). */
static int clip_to_box(const struct nb_hfield *hf, nb_vec3 p, nb_vec3 d, double *t0, double *t1)
{
	const double lo[3] = {hf->lo.x, hf->lo.y, hf->lo.z}, hi[3] = {hf->hi.x, hf->hi.y, hf->hi.z};
	const double o[3] = {p.x, p.y, p.z}, v[3] = {d.x, d.y, d.z};
	double tmin = 0.0, tmax = BOUND_HUGE;
	for (int k = 0; k < 3; k++) {
		if (fabs(v[k]) <= NB_EPSILON) {
			if (o[k] < lo[k] || o[k] > hi[k])
				return 0;
			continue;
		}
		double close = k ? CLOSE_TOLERANCE : 0.0;
		double t_far = ((v[k] < 0 ? lo[k] : hi[k]) - o[k]) / v[k];
		double t_near = ((v[k] < 0 ? hi[k] : lo[k]) - o[k]) / v[k];
		if (t_far < tmin)
			return 0;
		if (t_far <= tmax - close)
			tmax = t_far;
		if (t_near >= tmin + close) {
			if (t_near > tmax)
				return 0;
			tmin = t_near;
		}
	}
	if (tmax < NB_DEPTH_TOLERANCE)
		return 0;
	*t0 = tmin;
	*t1 = tmax;
	return 1;
}

/* std::max and std::min, which POV-Ray uses (inlined, unlike fmax and fmin). */
static inline double max2(double a, double b)
{
	return a < b ? b : a;
}

static inline double min2(double a, double b)
{
	return b < a ? b : a;
}

static double h_at(const struct nb_hfield *hf, int x, int z)
{
	return (double)hf->map[(size_t)z * (size_t)hf->nx + (size_t)x];
}

/* One triangle with corner c (a grid point) and plane normal n: whether the ray meets its
 * plane at a depth in the walk's range with (s, t), the point's offsets from the cell's
 * corner (x, z), accepted by `inside`; then the clip test and the push. */
static int triangle(struct walk *w, nb_vec3 c, nb_vec3 n, int x, int z, int far, int cell)
{
	double dn = nb_v3_dot(n, w->d);
	if (!(dn > NB_EPSILON || dn < -NB_EPSILON))
		return 0;
	double t = nb_v3_dot(n, nb_v3_sub(c, w->p)) / dn;
	if (!(t >= w->tmin && t <= w->tmax))
		return 0;
	double s = w->p.x + t * w->d.x - (double)x;
	double u = w->p.z + t * w->d.z - (double)z;
	int in = far ? (s <= 1.0001 && u <= 1.0001 && s + u >= 0.9999)
		     : (s >= -0.0001 && u >= -0.0001 && s + u <= 1.0001);
	if (!in)
		return 0;
	nb_vec3 hp = nb_v3_madd(w->ray->o, w->ray->d, t);
	if (w->o->n_clip > 0 && !nb_shape_in_clip(w->o, hp))
		return 0;
	int k = nb_shape_push(w->st, w->o, w->ray, t, w->limit, far | w->part_flag);
	if (k < 0)
		w->nomem = 1;
	else if (k > 0) {
		w->st->v[w->st->n - 1].elem = cell;
		w->pushed++;
	}
	return 1;
}

/* Cell (x, z) (clamped to the last cell) for a ray whose height over it spans y1..y2.
 * Returns whether a hit was found there. */
static int cell(struct walk *w, int x, int z, double y1, double y2)
{
	const struct nb_hfield *hf = w->hf;
	x = x > hf->nx - 2 ? hf->nx - 2 : x;
	z = z > hf->nz - 2 ? hf->nz - 2 : z;
	double a = h_at(hf, x, z), b = h_at(hf, x + 1, z);
	double c = h_at(hf, x, z + 1), e = h_at(hf, x + 1, z + 1);
	double lo_bc = min2(b, c), hi_bc = max2(b, c);
	if (max2(max2(a, e), hi_bc) < y1 || min2(min2(a, e), lo_bc) > y2)
		return 0;
	int idx = z * hf->nx + x, found = 0;
	if (max2(a, hi_bc) >= y1 && min2(a, lo_bc) <= y2)
		found |= triangle(w, nb_v3(x, a, z), nb_v3(a - b, 1.0, a - c), x, z, 0, idx);
	if (max2(e, hi_bc) >= y1 && min2(e, lo_bc) <= y2)
		found |= triangle(w, nb_v3(x + 1, e, z + 1), nb_v3(c - e, 1.0, b - e), x, z, 1, idx);
	return found;
}

static double sign_of(double v)
{
	return v >= 0.0 ? 1.0 : -1.0;
}

/* Brings a start coordinate that rounding left just outside lo..hi + 1 back in; 0 when it
 * is further out (POV-Ray then gives up on the block). */
static int settle(double *v, int lo, int hi)
{
	if (*v < (double)lo) {
		if (*v < (double)lo - HF_OFFSET)
			return 0;
		*v = (double)lo;
	} else if (*v > (double)hi + 1.0 - NB_EPSILON) {
		if (*v > (double)hi + 1.0 + NB_EPSILON)
			return 0;
		*v = (double)hi + 1.0 - NB_EPSILON;
	}
	return 1;
}

/* The DDA through one block from `start`. The driving axis a (0 x, 2 z) is the one the
 * ray moves most along; b is the other. Per step of one cell along a, the ray's height
 * runs from near to far, and the cells it crosses along b in that column are tested with
 * that range. POV-Ray's loop for the z axis widens the height test by NB_EPSILON, the
 * x axis's does not. Returns whether a hit was found. */
static int dda(struct walk *w, nb_vec3 start, const struct nb_hfield_block *blk)
{
	const struct nb_hfield *hf = w->hf;
	int amin, amax, bmin, bmax;
	double pa, pb, da, db;
	int x_drives = fabs(w->d.x) >= fabs(w->d.z);
	int xmax = blk->xmax + 1 < hf->nx - 2 ? blk->xmax + 1 : hf->nx - 2;
	int zmax = blk->zmax + 1 < hf->nz - 2 ? blk->zmax + 1 : hf->nz - 2;
	double px = start.x, pz = start.z;
	if (!settle(&px, blk->xmin, xmax) || !settle(&pz, blk->zmin, zmax))
		return 0;
	if (x_drives) {
		amin = blk->xmin, amax = xmax, bmin = blk->zmin, bmax = zmax;
		pa = px, pb = pz, da = w->d.x, db = w->d.z;
	} else {
		amin = blk->zmin, amax = zmax, bmin = blk->xmin, bmax = xmax;
		pa = pz, pb = px, da = w->d.z, db = w->d.x;
	}
	double ymin = fmin(start.y, blk->ymin) - NB_EPSILON;
	double ymax = fmax(start.y, blk->ymax) + NB_EPSILON;
	double widen = x_drives ? 0.0 : NB_EPSILON;
	double delta = fabs(db / da);
	int ia = (int)pa, ib = (int)pb;
	double fa = pa - floor(pa), fb = pb - floor(pb);
	int sa = (int)sign_of(da), sb = (int)sign_of(db);
	/* How far past the next b boundary the line is at the end of this column. */
	double run = da >= 0.0 ? 1.0 - fa : fa;
	double err = db >= 0.0 ? fb + delta * run - 1.0 : -(fb - delta * run);
	double dy = w->d.y / fabs(da);
	double near = start.y - (da >= 0.0 ? fa : 1.0 - fa) * dy;
	double far = near + dy;
	int found = 0;
	do {
		double y1 = min2(near, far), y2 = max2(near, far);
		if (cell(w, x_drives ? ia : ib, x_drives ? ib : ia, y1, y2)) {
			if (!w->all)
				return 1;
			found = 1;
		}
		if (err > NB_EPSILON) {
			ib += sb;
			if (ib < bmin || ib > bmax)
				break;
			if (cell(w, x_drives ? ia : ib, x_drives ? ib : ia, y1, y2)) {
				if (!w->all)
					return 1;
				found = 1;
			}
			err -= 1.0;
		} else if (err > -NB_EPSILON) {
			ib += sb;
			err -= 1.0;
		}
		ia += sa;
		err += delta;
		near = far;
		far += dy;
	} while (near >= ymin - widen && near <= ymax + widen && ia >= amin && ia <= amax &&
		 ib >= bmin && ib <= bmax);
	return found;
}

/* A ray (almost) straight up or down: the one cell below its start. */
static int vertical(struct walk *w, nb_vec3 start)
{
	double far = w->d.y >= 0.0 ? 65536.0 : 0.0;
	return cell(w, (int)start.x, (int)start.z, fmin(start.y, far), fmax(start.y, far));
}

/* The walk over the block grid from `start`, each block whose height range the ray's
 * height across it meets handed to the DDA. */
static int blocks(struct walk *w, nb_vec3 start)
{
	const struct nb_hfield *hf = w->hf;
	double dx = w->d.x, dz = w->d.z;
	double maxdv = dx > dz ? dx : dz;
	int dx_zero = fabs(dx) < NB_EPSILON, dz_zero = fabs(dz) < NB_EPSILON;
	int sx = (int)sign_of(dx), sz = (int)sign_of(dz);
	double ymin = (double)hf->min_y - NB_EPSILON, ymax = (double)hf->max_y + NB_EPSILON;
	int x = (int)(start.x / hf->bw_x), z = (int)(start.z / hf->bw_z);
	nb_vec3 near_p = start;
	int found = 0;
	do {
		const struct nb_hfield_block *b = &hf->blocks[z * hf->bx + x];
		double k1 = BOUND_HUGE, k2 = BOUND_HUGE, dist;
		if (!dx_zero)
			k1 = ((sx >= 0 ? b->xmax + 1.0 : (double)b->xmin) - w->p.x) / dx;
		if (!dz_zero)
			k2 = ((sz >= 0 ? b->zmax + 1.0 : (double)b->zmin) - w->p.z) / dz;
		int nx = x, nz = z;
		if (dz_zero || (!dx_zero && k1 < k2 - NB_EPSILON / maxdv && k1 > 0.0)) {
			dist = k1;
			nx += sx;
		} else if (dz_zero || (!dx_zero && k1 < k2 + NB_EPSILON / maxdv && k1 > 0.0)) {
			dist = k1; /* leaving through a corner */
			nx += sx;
			nz += sz;
		} else {
			dist = k2;
			nz += sz;
		}
		nb_vec3 far_p = nb_v3_madd(w->p, w->d, dist);
		double y1 = min2(near_p.y, far_p.y), y2 = max2(near_p.y, far_p.y);
		if (y1 <= b->ymax + NB_EPSILON && y2 >= b->ymin - NB_EPSILON && dda(w, near_p, b)) {
			if (!w->all)
				return 1;
			found = 1;
		}
		x = nx;
		z = nz;
		near_p = far_p;
	} while (x >= 0 && x < hf->bx && z >= 0 && z < hf->bz && near_p.y >= ymin &&
		 near_p.y <= ymax);
	return found;
}

int nb_hfield_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			int flip, struct nb_isect_stack *st)
{
	struct walk w;
	w.o = o;
	w.hf = o->u.hfield.data;
	w.ray = r;
	nb_shape_local_ray(o, r, &w.p, &w.d);
	if (!clip_to_box(w.hf, w.p, w.d, &w.tmin, &w.tmax))
		return 0;
	if (w.tmin < HF_TOLERANCE) {
		w.tmin = HF_TOLERANCE;
		if (w.tmin > w.tmax)
			return 0;
	}
	w.limit = tmax;
	w.part_flag = (o->inverse ^ NB_FLIP_INV(flip)) ? NB_PART_INVERTED : 0;
	w.all = (flip & NB_FLIP_CHILD) != 0;
	w.st = st;
	w.pushed = 0;
	w.nomem = 0;
	nb_vec3 start = nb_v3_madd(w.p, w.d, w.tmin);
	if (fabs(w.d.x) < NB_EPSILON && fabs(w.d.z) < NB_EPSILON)
		vertical(&w, start);
	else if (!o->u.hfield.hierarchy || (w.hf->bx <= 1 && w.hf->bz <= 1))
		dda(&w, start, &w.hf->whole);
	else
		blocks(&w, start);
	return w.nomem ? -1 : w.pushed;
}
