/* shape.c: the intersection stack, dispatch over object kinds, normals and bounds
 * (see shape.h; the per-kind maths lives in sphere.c, box.c, plane.c, cone.c, disc.c,
 * torus.c, quadric.c, polygon.c, prism.c, blob.c, triangle.c, mesh.c, isosurface.c and
 * csg.c), and the object modifiers every kind
 * shares: clipped_by and bounded_by.
 *
 * Clipping and bounding are POV-Ray's: a hit of a clipped object survives only where it is
 * inside every clip object (Point_In_Clip), and a clipped object is inside only where its
 * clip objects are too (Inside_Object); clip objects keep their own inversion whatever
 * happens to the object. A bounded object is tried only when the ray hits every bounding
 * object at a depth >= NB_MIN_ISECT_DEPTH or starts inside it (Ray_In_Bound); its hits are
 * not filtered. Bounds also replace the object's bbox when their box is smaller, and clip
 * objects' solids shrink it. */
#include "scene/shape.h"

#include <stdlib.h>

#include "scene/shape_int.h"

/* ---- the stack ---- */

void nb_isect_stack_init(struct nb_isect_stack *s)
{
	s->v = NULL;
	s->n = 0;
	s->cap = 0;
	s->iso = NULL;
}

void nb_isect_stack_release(struct nb_isect_stack *s)
{
	free(s->v);
	nb_isect_stack_init(s);
}

/* Kept out of line so the push fast path stays small. */
static int stack_grow(struct nb_isect_stack *s)
{
	int cap = s->cap ? s->cap * 2 : 64;
	struct nb_isect *v = realloc(s->v, (size_t)cap * sizeof *v);
	if (!v)
		return -1;
	s->v = v;
	s->cap = cap;
	return 0;
}

int nb_isect_stack_push(struct nb_isect_stack *s, const struct nb_isect *i)
{
	if (s->n == s->cap && stack_grow(s) != 0)
		return -1;
	s->v[s->n++] = *i;
	return 0;
}

int nb_shape_push(struct nb_isect_stack *st, const struct nb_object *o, const struct nb_ray *r,
		  double t, double tmax, int part)
{
	/* The negated form also rejects a NaN t. */
	if (!(t > NB_DEPTH_TOLERANCE && t < tmax))
		return 0;
	if (st->n == st->cap && stack_grow(st) != 0)
		return -1;
	struct nb_isect *h = &st->v[st->n++];
	h->t = t;
	h->p = nb_ray_at(r, t);
	h->obj = o;
	h->part = part;
	return 1;
}

/* ---- dispatch ---- */

static int is_csg(enum nb_shape_kind k)
{
	return k == NB_SHAPE_UNION || k == NB_SHAPE_MERGE || k == NB_SHAPE_INTERSECTION;
}

/* POV-Ray's Ray_In_Bound. The bounding objects' hits go on top of `st` and are dropped. */
static int ray_in_bound(const struct nb_object *obj, const struct nb_ray *ray,
			struct nb_isect_stack *st)
{
	for (int i = 0; i < obj->n_bound; i++) {
		const struct nb_object *b = obj->bound[i];
		int base = st->n, hit = 0;
		if (nb_object_intersect_flip(b, ray, INFINITY, 0, st) < 0) {
			st->n = base;
			return -1;
		}
		for (int h = base; h < st->n && !hit; h++)
			hit = st->v[h].t >= NB_MIN_ISECT_DEPTH;
		st->n = base;
		if (!hit && !nb_object_inside(b, ray->o))
			return 0;
	}
	return 1;
}

int nb_shape_in_clip(const struct nb_object *obj, nb_vec3 p)
{
	for (int i = 0; i < obj->n_clip; i++)
		if (!nb_object_inside(obj->clip[i], p))
			return 0;
	return 1;
}

static int intersect_kind(const struct nb_object *obj, const struct nb_ray *ray, double tmax,
			  int flip, struct nb_isect_stack *st);

int nb_object_intersect_flip(const struct nb_object *obj, const struct nb_ray *ray,
			     double tmax, int flip, struct nb_isect_stack *st)
{
	if (obj->n_bound > 0 && !obj->bound_bbox_only && !(flip & NB_FLIP_SHADOW)) {
		int in = ray_in_bound(obj, ray, st);
		if (in <= 0)
			return in;
	}
	int start = st->n;
	int n = intersect_kind(obj, ray, tmax, flip, st);
	if (n <= 0 || obj->n_clip == 0)
		return n;
	int keep = start;
	for (int h = start; h < st->n; h++)
		if (nb_shape_in_clip(obj, st->v[h].p))
			st->v[keep++] = st->v[h];
	st->n = keep;
	return keep - start;
}

static int intersect_kind(const struct nb_object *obj, const struct nb_ray *ray, double tmax,
			  int flip, struct nb_isect_stack *st)
{
	int inv = obj->inverse ^ NB_FLIP_INV(flip);
	switch (obj->kind) {
	case NB_SHAPE_SPHERE: return nb_sphere_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_BOX: return nb_box_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_PLANE: return nb_plane_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_CYLINDER:
	case NB_SHAPE_CONE: return nb_cone_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_DISC: return nb_disc_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_TORUS: return nb_torus_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_QUADRIC: return nb_quadric_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_POLYGON: return nb_polygon_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_PRISM: return nb_prism_intersect(obj, ray, tmax, flip, st);
	case NB_SHAPE_BLOB: return nb_blob_intersect(obj, ray, tmax, flip, st);
	case NB_SHAPE_TRIANGLE: return nb_triangle_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_MESH: return nb_mesh_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_ISOSURFACE:
		return nb_isosurface_intersect(obj, ray, tmax, inv, (flip & NB_FLIP_SHADOW) != 0, st);
	case NB_SHAPE_LATHE: return nb_lathe_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_SOR: return nb_sor_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_GLYPH: return nb_glyph_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_POLY: return nb_poly_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_SUPERELLIPSOID: return nb_superellipsoid_intersect(obj, ray, tmax, flip, st);
	case NB_SHAPE_JULIA: return nb_julia_intersect(obj, ray, tmax, flip, st);
	case NB_SHAPE_SPHERE_SWEEP: return nb_sphere_sweep_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_OVUS: return nb_ovus_intersect(obj, ray, tmax, inv, st);
	case NB_SHAPE_PARAMETRIC: return nb_parametric_intersect(obj, ray, tmax, st);
	case NB_SHAPE_HFIELD: return nb_hfield_intersect(obj, ray, tmax, flip, st);
	case NB_SHAPE_BICUBIC: return nb_bicubic_intersect(obj, ray, tmax, st);
	case NB_SHAPE_UNION:
	case NB_SHAPE_MERGE:
	case NB_SHAPE_INTERSECTION: return nb_csg_intersect(obj, ray, tmax, flip, st);
	}
	return 0;
}

int nb_object_intersect(const struct nb_object *obj, const struct nb_ray *ray, double tmax,
			struct nb_isect_stack *st)
{
	return nb_object_intersect_flip(obj, ray, tmax, 0, st);
}

int nb_object_inside_flip(const struct nb_object *obj, nb_vec3 p, int flip)
{
	int inv = obj->inverse ^ NB_FLIP_INV(flip);
	if (obj->n_clip > 0 && !nb_shape_in_clip(obj, p))
		return 0;
	switch (obj->kind) {
	case NB_SHAPE_SPHERE: return nb_sphere_inside(obj, p, inv);
	case NB_SHAPE_BOX: return nb_box_inside(obj, p, inv);
	case NB_SHAPE_PLANE: return nb_plane_inside(obj, p, inv);
	case NB_SHAPE_CYLINDER:
	case NB_SHAPE_CONE: return nb_cone_inside(obj, p, inv);
	case NB_SHAPE_DISC: return nb_disc_inside(obj, p, inv);
	case NB_SHAPE_TORUS: return nb_torus_inside(obj, p, inv);
	case NB_SHAPE_QUADRIC: return nb_quadric_inside(obj, p, inv);
	case NB_SHAPE_POLYGON: return nb_polygon_inside(obj, p, inv);
	case NB_SHAPE_PRISM: return nb_prism_inside(obj, p, inv);
	case NB_SHAPE_BLOB: return nb_blob_inside(obj, p, inv);
	case NB_SHAPE_TRIANGLE: return 0; /* POV-Ray: never inside, inverted or not */
	case NB_SHAPE_MESH: return nb_mesh_inside(obj, p, inv);
	case NB_SHAPE_ISOSURFACE: return nb_isosurface_inside(obj, p, inv);
	case NB_SHAPE_LATHE: return nb_lathe_inside(obj, p, inv);
	case NB_SHAPE_SOR: return nb_sor_inside(obj, p, inv);
	case NB_SHAPE_GLYPH: return nb_glyph_inside(obj, p, inv);
	case NB_SHAPE_POLY: return nb_poly_inside(obj, p, inv);
	case NB_SHAPE_SUPERELLIPSOID: return nb_superellipsoid_inside(obj, p, inv);
	case NB_SHAPE_JULIA: return nb_julia_inside(obj, p, inv);
	case NB_SHAPE_SPHERE_SWEEP: return nb_sphere_sweep_inside(obj, p, inv);
	case NB_SHAPE_OVUS: return nb_ovus_inside(obj, p, inv);
	case NB_SHAPE_PARAMETRIC: return 0; /* POV-Ray: never inside, inverted or not */
	case NB_SHAPE_HFIELD: return nb_hfield_inside(obj, p, inv);
	case NB_SHAPE_BICUBIC: return 0; /* POV-Ray: a patch is not a solid */
	case NB_SHAPE_UNION:
	case NB_SHAPE_MERGE:
	case NB_SHAPE_INTERSECTION: return nb_csg_inside(obj, p, flip);
	}
	return 0;
}

int nb_object_inside(const struct nb_object *obj, nb_vec3 p)
{
	return nb_object_inside_flip(obj, p, 0);
}

int nb_object_may_contain(const struct nb_object *obj, struct nb_bbox box)
{
	return !nb_bbox_is_empty(nb_bbox_intersect(nb_csg_solid_bounds(obj, 0), box));
}

nb_vec3 nb_object_normal(const struct nb_isect *hit)
{
	const struct nb_object *o = hit->obj;
	nb_vec3 n = nb_v3(0, 0, 0);
	switch (o->kind) {
	case NB_SHAPE_SPHERE: n = nb_sphere_normal(o, hit); break;
	case NB_SHAPE_BOX: n = nb_box_normal(o, hit); break;
	case NB_SHAPE_PLANE: n = nb_plane_normal(o, hit); break;
	case NB_SHAPE_CYLINDER:
	case NB_SHAPE_CONE: n = nb_cone_normal(o, hit); break;
	case NB_SHAPE_DISC: n = nb_disc_normal(o, hit); break;
	case NB_SHAPE_TORUS: n = nb_torus_normal(o, hit); break;
	case NB_SHAPE_QUADRIC: n = nb_quadric_normal(o, hit); break;
	case NB_SHAPE_POLYGON: n = nb_polygon_normal(o, hit); break;
	case NB_SHAPE_PRISM: n = nb_prism_normal(o, hit); break;
	case NB_SHAPE_BLOB: n = nb_blob_normal(o, hit); break;
	case NB_SHAPE_TRIANGLE: n = nb_triangle_normal(o, hit); break;
	case NB_SHAPE_MESH: n = nb_mesh_normal(o, hit); break;
	case NB_SHAPE_ISOSURFACE: n = nb_isosurface_normal(o, hit); break;
	case NB_SHAPE_LATHE: n = nb_lathe_normal(o, hit); break;
	case NB_SHAPE_SOR: n = nb_sor_normal(o, hit); break;
	case NB_SHAPE_GLYPH: n = nb_glyph_normal(o, hit); break;
	case NB_SHAPE_POLY: n = nb_poly_normal(o, hit); break;
	case NB_SHAPE_SUPERELLIPSOID: n = nb_superellipsoid_normal(o, hit); break;
	case NB_SHAPE_JULIA: n = nb_julia_normal(o, hit); break;
	case NB_SHAPE_SPHERE_SWEEP: n = nb_sphere_sweep_normal(o, hit); break;
	case NB_SHAPE_OVUS: n = nb_ovus_normal(o, hit); break;
	case NB_SHAPE_PARAMETRIC: n = nb_parametric_normal(o, hit); break;
	case NB_SHAPE_HFIELD: n = nb_hfield_normal(o, hit); break;
	case NB_SHAPE_BICUBIC: n = nb_bicubic_normal(o, hit); break;
	default: break; /* hits never name a CSG node */
	}
	/* POV-Ray flips an inverted primitive's normal where it shades (and an inverted plane
	 * stores its normal flipped); doing it here gives the same orientation. */
	return (hit->part & NB_PART_INVERTED) ? nb_v3_neg(n) : n;
}

static double volume(struct nb_bbox b)
{
	if (nb_bbox_is_empty(b))
		return 0.0;
	nb_vec3 d = nb_v3_sub(b.hi, b.lo);
	return d.x * d.y * d.z;
}

static void update_kind_bbox(struct nb_object *obj);

static struct nb_bbox canonical(struct nb_bbox b)
{
	if (nb_bbox_is_empty(b))
		return nb_bbox_empty();
	return nb_bbox_is_infinite(b) ? nb_bbox_infinite() : b;
}

/* The object's bounds, then POV-Ray's rule for bounded_by (Parse_Object_Mods): the box of
 * the non-inverted bounding objects replaces the object's when it is smaller. Clip objects
 * shrink it to their solids (a hit survives only inside them). */
void nb_object_update_bbox(struct nb_object *obj)
{
	update_kind_bbox(obj);
	struct nb_bbox b = obj->bbox, sb = obj->shadow_bbox;
	for (int i = 0; i < obj->n_clip; i++) {
		nb_object_update_bbox(obj->clip[i]);
		struct nb_bbox c = nb_csg_clip_bounds(obj->clip[i]);
		b = nb_bbox_intersect(b, c);
		sb = nb_bbox_intersect(sb, c);
	}
	obj->shadow_bbox = canonical(sb);
	if (obj->n_bound > 0) {
		struct nb_bbox bb = nb_bbox_infinite();
		for (int i = 0; i < obj->n_bound; i++) {
			struct nb_object *o = obj->bound[i];
			nb_object_update_bbox(o);
			if (!o->inverse)
				bb = nb_bbox_intersect(bb, o->bbox);
		}
		double vb = nb_bbox_is_infinite(bb) ? INFINITY : volume(bb);
		double vo = nb_bbox_is_infinite(b) ? INFINITY : volume(b);
		if (vb < vo)
			b = bb;
		/* Measured: POV-Ray's shadow rays see a bounded object whole, except a clipped
		 * quadric whose bounds became its box (its automatic bounds). */
		if (obj->kind == NB_SHAPE_QUADRIC && obj->bound_bbox_only)
			obj->shadow_bbox = canonical(b);
	}
	obj->bbox = canonical(b);
}

static void update_kind_bbox(struct nb_object *obj)
{
	struct nb_bbox b;
	switch (obj->kind) {
	case NB_SHAPE_SPHERE: b = nb_sphere_bbox(obj); break;
	case NB_SHAPE_BOX: b = nb_box_bbox(obj); break;
	case NB_SHAPE_PLANE:
		nb_plane_prepare(obj);
		b = nb_bbox_infinite();
		break;
	case NB_SHAPE_CYLINDER:
	case NB_SHAPE_CONE:
		nb_cone_prepare(obj);
		b = nb_cone_bbox(obj);
		break;
	case NB_SHAPE_DISC:
		nb_disc_prepare(obj);
		b = nb_disc_bbox(obj);
		break;
	case NB_SHAPE_TORUS: b = nb_torus_bbox(obj); break;
	case NB_SHAPE_QUADRIC: b = nb_bbox_infinite(); break;
	case NB_SHAPE_POLYGON: b = nb_polygon_bbox(obj); break;
	case NB_SHAPE_PRISM:
		nb_prism_prepare(obj);
		b = nb_prism_bbox(obj);
		break;
	case NB_SHAPE_BLOB: b = nb_blob_bbox(obj); break;
	case NB_SHAPE_TRIANGLE: b = nb_triangle_bbox(obj); break;
	case NB_SHAPE_MESH: b = nb_mesh_bbox(obj); break;
	case NB_SHAPE_ISOSURFACE: b = nb_isosurface_bbox(obj); break;
	case NB_SHAPE_LATHE: b = nb_lathe_bbox(obj); break;
	case NB_SHAPE_SOR: b = nb_sor_bbox(obj); break;
	case NB_SHAPE_GLYPH: b = nb_glyph_bbox(obj); break;
	case NB_SHAPE_POLY: b = nb_bbox_infinite(); break;
	case NB_SHAPE_SUPERELLIPSOID: b = nb_superellipsoid_bbox(obj); break;
	case NB_SHAPE_JULIA: b = nb_julia_bbox(obj); break;
	case NB_SHAPE_SPHERE_SWEEP: b = nb_sphere_sweep_bbox(obj); break;
	case NB_SHAPE_OVUS: b = nb_ovus_bbox(obj); break;
	case NB_SHAPE_PARAMETRIC: b = nb_parametric_bbox(obj); break;
	case NB_SHAPE_HFIELD: b = nb_hfield_bbox(obj); break;
	case NB_SHAPE_BICUBIC: b = nb_bicubic_prepare(obj); break;
	default:
		if (is_csg(obj->kind)) {
			nb_csg_update_bbox(obj);
			return;
		}
		b = nb_bbox_infinite();
		break;
	}
	obj->bbox = nb_bbox_is_infinite(b) ? nb_bbox_infinite() : b;
	obj->shadow_bbox = obj->bbox;
}

/* ---- boxes ---- */

struct nb_bbox nb_bbox_infinite(void)
{
	struct nb_bbox b = {nb_v3(-INFINITY, -INFINITY, -INFINITY), nb_v3(INFINITY, INFINITY, INFINITY)};
	return b;
}

struct nb_bbox nb_bbox_empty(void)
{
	struct nb_bbox b = {nb_v3(INFINITY, INFINITY, INFINITY), nb_v3(-INFINITY, -INFINITY, -INFINITY)};
	return b;
}

struct nb_bbox nb_bbox_union(struct nb_bbox a, struct nb_bbox b)
{
	struct nb_bbox r;
	r.lo = nb_v3(fmin(a.lo.x, b.lo.x), fmin(a.lo.y, b.lo.y), fmin(a.lo.z, b.lo.z));
	r.hi = nb_v3(fmax(a.hi.x, b.hi.x), fmax(a.hi.y, b.hi.y), fmax(a.hi.z, b.hi.z));
	return r;
}

struct nb_bbox nb_bbox_intersect(struct nb_bbox a, struct nb_bbox b)
{
	struct nb_bbox r;
	r.lo = nb_v3(fmax(a.lo.x, b.lo.x), fmax(a.lo.y, b.lo.y), fmax(a.lo.z, b.lo.z));
	r.hi = nb_v3(fmin(a.hi.x, b.hi.x), fmin(a.hi.y, b.hi.y), fmin(a.hi.z, b.hi.z));
	return r;
}

int nb_bbox_is_empty(struct nb_bbox b)
{
	return !(b.lo.x <= b.hi.x && b.lo.y <= b.hi.y && b.lo.z <= b.hi.z);
}

int nb_bbox_is_infinite(struct nb_bbox b)
{
	if (nb_bbox_is_empty(b))
		return 0;
	return !(b.hi.x - b.lo.x <= NB_CRITICAL_LENGTH && b.hi.y - b.lo.y <= NB_CRITICAL_LENGTH &&
		 b.hi.z - b.lo.z <= NB_CRITICAL_LENGTH);
}

/* Rounding in the intersection code can put a hit a few ulps outside exact bounds, and a
 * flat shape (a disc, a flat box) has a zero-width box; a relative pad keeps both found. */
struct nb_bbox nb_bbox_pad(struct nb_bbox b)
{
	double e = 1e-9 * (1.0 + fmax(fmax(fabs(b.lo.x), fabs(b.hi.x)),
				      fmax(fmax(fabs(b.lo.y), fabs(b.hi.y)),
					   fmax(fabs(b.lo.z), fabs(b.hi.z)))));
	b.lo = nb_v3(b.lo.x - e, b.lo.y - e, b.lo.z - e);
	b.hi = nb_v3(b.hi.x + e, b.hi.y + e, b.hi.z + e);
	return b;
}

/* Row k of the linear part of t (identity when t is NULL). */
static nb_vec3 row(const struct nb_transform *t, int k)
{
	if (!t)
		return nb_v3(k == 0, k == 1, k == 2);
	return nb_v3(t->m[k][0], t->m[k][1], t->m[k][2]);
}

static nb_vec3 apply(const struct nb_transform *t, nb_vec3 p)
{
	return t ? nb_transform_point(t, p) : p;
}

/* The extents below are support functions: along world axis k, a ball of radius r maps to
 * half-width r*|M_k|, and a circle of radius r around unit axis a to r*sqrt(|M_k|^2 -
 * (M_k.a)^2), where M_k is row k of the linear map. */
static struct nb_bbox around(nb_vec3 c, nb_vec3 h)
{
	struct nb_bbox b = {nb_v3_sub(c, h), nb_v3_add(c, h)};
	return nb_bbox_pad(b);
}

struct nb_bbox nb_shape_sphere_bounds(const struct nb_transform *t, nb_vec3 c, double r)
{
	double h[3];
	for (int k = 0; k < 3; k++)
		h[k] = fabs(r) * nb_v3_len(row(t, k));
	return around(apply(t, c), nb_v3(h[0], h[1], h[2]));
}

static double circle_extent(nb_vec3 mk, nb_vec3 axis, double r)
{
	double a = nb_v3_dot(mk, axis);
	return fabs(r) * sqrt(fmax(0.0, nb_v3_dot(mk, mk) - a * a));
}

struct nb_bbox nb_shape_disc_bounds(const struct nb_transform *t, nb_vec3 c, nb_vec3 axis,
				    double r)
{
	double h[3];
	for (int k = 0; k < 3; k++)
		h[k] = circle_extent(row(t, k), axis, r);
	return around(apply(t, c), nb_v3(h[0], h[1], h[2]));
}

struct nb_bbox nb_shape_sweep_bounds(const struct nb_transform *t, nb_vec3 c, nb_vec3 axis,
				     double big, double small)
{
	double h[3];
	for (int k = 0; k < 3; k++) {
		nb_vec3 mk = row(t, k);
		h[k] = circle_extent(mk, axis, big) + fabs(small) * nb_v3_len(mk);
	}
	return around(apply(t, c), nb_v3(h[0], h[1], h[2]));
}

struct nb_bbox nb_shape_half_space_bounds(const struct nb_transform *t, nb_vec3 n, double d,
					  int inv)
{
	struct nb_bbox b = nb_bbox_infinite();
	double len2 = nb_v3_dot(n, n);
	if (!(len2 > 0))
		return b;
	/* The world plane: the normal through the inverse transpose, the offset through the
	 * image of the plane's point nearest the local origin. */
	nb_vec3 p0 = nb_v3_scale(n, d / len2);
	nb_vec3 wn = t ? nb_transform_normal(t, n) : n;
	nb_vec3 wp = apply(t, p0);
	if (inv)
		wn = nb_v3_neg(wn);
	double wd = nb_v3_dot(wn, wp);
	double c[3] = {wn.x, wn.y, wn.z};
	double *lo[3] = {&b.lo.x, &b.lo.y, &b.lo.z}, *hi[3] = {&b.hi.x, &b.hi.y, &b.hi.z};
	double scale = sqrt(nb_v3_dot(wn, wn));
	for (int k = 0; k < 3; k++) {
		int i = (k + 1) % 3, j = (k + 2) % 3;
		if (fabs(c[i]) > NB_EPSILON * scale || fabs(c[j]) > NB_EPSILON * scale || c[k] == 0)
			continue;
		/* Inside is c[k] x_k <= wd; widened a hair for the inside test's EPSILON. */
		double x = wd / c[k], e = 1e-9 * (1.0 + fabs(x));
		if (c[k] > 0)
			*hi[k] = x + e;
		else
			*lo[k] = x - e;
	}
	return b;
}
