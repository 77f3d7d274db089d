/* shape_int.h (private to src/scene's geometry files): what shape.c's dispatch needs from
 * each primitive file, POV-Ray's tolerances, and small helpers shared by the primitives.
 *
 * Every primitive answers four questions in the same shape:
 *   nb_<kind>_intersect  pushes its hits with NB_DEPTH_TOLERANCE < t < tmax (world t along
 *                        the ray as given) and returns how many it pushed, or -1 (no memory);
 *   nb_<kind>_inside     whether a world point is inside, with `inv` the effective `inverse`
 *                        (the object's own flag combined with inversions of enclosing CSG);
 *                        POV-Ray's inverted tests are not always the exact negation (a
 *                        sphere's surface is inside neither way), hence the flag, not a `!`;
 *   nb_<kind>_normal     unit world normal pointing out of the un-inverted primitive;
 *   nb_<kind>_bbox       world bounds of the surface.
 * The `part` of a hit holds the face (box side, cone side/cap/base) in its low bits and
 * NB_PART_INVERTED when the hit came from an effectively inverted primitive, so
 * nb_object_normal can orient the normal without knowing the CSG path.
 */
#ifndef NB_SHAPE_INT_H
#define NB_SHAPE_INT_H

#include <math.h>

#include "scene/shape.h"

/* POV-Ray's constants (frame.h / configcore.h of 3.7): a "small value" and the largest
 * distance that counts as a hit. The first-hit floors are in shape.h. */
#define NB_EPSILON 1.0e-10
#define NB_MAX_DISTANCE 1.0e7
/* Bounds larger than this on any axis are treated as infinite (POV's CRITICAL_LENGTH). */
#define NB_CRITICAL_LENGTH 1.0e6

/* `b` widened on every side by 1e-9 (1 + its largest coordinate): a flat shape's box keeps
 * a width, and hits rounded just outside stay inside (shape.c). */
struct nb_bbox nb_bbox_pad(struct nb_bbox b);

#define NB_PART_INVERTED 0x100
#define NB_PART_FACE(part) ((part) & 0xff)

int nb_sphere_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			int inv, struct nb_isect_stack *st);
int nb_sphere_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_sphere_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_sphere_bbox(const struct nb_object *o);

int nb_box_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		     int inv, struct nb_isect_stack *st);
int nb_box_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_box_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_box_bbox(const struct nb_object *o);

int nb_plane_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		       int inv, struct nb_isect_stack *st);
int nb_plane_inside(const struct nb_object *o, nb_vec3 p, int inv);
/* Fills the plane's world form, world_normal . x - world_distance (its local signed
 * distance, up to rounding), and err_a, err_b: a bound on the rounding of both forms at x
 * is err_b + err_a |x| (largest coordinate), widened 1e8 times (csg_planes.c). */
void nb_plane_prepare(struct nb_object *o);
/* nb_plane_intersect with the ray already in the plane's local space (p, d). */
int nb_plane_intersect_local(const struct nb_object *o, const struct nb_ray *r, nb_vec3 p,
			     nb_vec3 d, double tmax, int inv, struct nb_isect_stack *st);
nb_vec3 nb_plane_normal(const struct nb_object *o, const struct nb_isect *h);

/* Cylinders and cones share one file and one canonical frame. */
int nb_cone_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int inv, struct nb_isect_stack *st);
int nb_cone_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_cone_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_cone_bbox(const struct nb_object *o);
/* Caches the canonical frame for the object's current trans (nb_scene_prepare); without
 * it, or when out of memory, each call builds the frame itself. */
void nb_cone_prepare(struct nb_object *o);
/* POV-Ray's Sphere::Intersect for a unit direction d from o against centre c and squared
 * radius r2, with its early outs (centre behind an outside origin, a grazing chord): 0 for
 * none, else 1 with the two roots t1 <= t2 (sphere.c; julia.c's bounding sphere too). */
int nb_sphere_unit_roots(nb_vec3 o, nb_vec3 d, nb_vec3 c, double r2, double *t1, double *t2);
void nb_disc_prepare(struct nb_object *o);

/* The uv of a hit on a mesh (mesh.c), on a box (box.c: POV-Ray's unfolded cube) and the v
 * of a hit on a lathe (lathe.c: the segment and spline parameter over the segment count),
 * for uv.c's nb_object_hit_uv. */
void nb_mesh_hit_uv(const struct nb_isect *h, double uv[2]);
void nb_box_uv(const struct nb_object *o, const struct nb_isect *h, double uv[2]);
double nb_lathe_hit_v(const struct nb_object *o, const struct nb_isect *h);
/* The v of a hit on a sor (sor.c), q the hit in the sor's local space. */
double nb_sor_hit_v(const struct nb_object *o, const struct nb_isect *h, nb_vec3 q);

int nb_disc_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int inv, struct nb_isect_stack *st);
int nb_disc_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_disc_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_disc_bbox(const struct nb_object *o);
/* POV-Ray's box of a disc (Disc::Compute_BBox): the square of its radius, SMALL_TOLERANCE
 * thick, through its frame; what POV-Ray intersects an intersection's box with. */
struct nb_bbox nb_disc_povray_bbox(const struct nb_object *o);

int nb_torus_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		       int inv, struct nb_isect_stack *st);
int nb_torus_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_torus_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_torus_bbox(const struct nb_object *o);

int nb_quadric_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			 int inv, struct nb_isect_stack *st);
int nb_quadric_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_quadric_normal(const struct nb_object *o, const struct nb_isect *h);

int nb_polygon_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			 int inv, struct nb_isect_stack *st);
int nb_polygon_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_polygon_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_polygon_bbox(const struct nb_object *o);
/* POV-Ray's even-odd test of (u, v) against n 2-D points (sub-polygons closed by
 * repeating their first point). */
int nb_polygon_contains(const double (*pts)[2], int n, double u, double v);

/* The prism's spline segments must have been computed with nb_prism_setup (shape.h). */
int nb_prism_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		       int flip, struct nb_isect_stack *st);
/* Sets the prism's POV-Ray float box from its local box and transform. */
void nb_prism_prepare(struct nb_object *o);
int nb_prism_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_prism_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_prism_bbox(const struct nb_object *o);

/* POV-Ray's float object box (povbox.c): nb_pov_box_make takes the local box (lower corner
 * lo, lengths len) through t (NULL: none) as Recompute_BBox does; nb_pov_box_hit is
 * ObjectBase::Intersect_BBox for a world ray, false when POV-Ray skips the object (a NaN from
 * an origin on a face with a zero direction component included). */
void nb_pov_box_make(const struct nb_transform *t, nb_vec3 lo, nb_vec3 len, float box_lo[3],
		     float box_len[3]);
int nb_pov_box_hit(const float box_lo[3], const float box_len[3], const struct nb_ray *r);

/* Blobs (blob.c, blob_ray.c) take the `flip` of the _flip functions below rather than
 * `inv`: a blob that is not a CSG child (NB_FLIP_CHILD) stops at its first hits. */
int nb_blob_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int flip, struct nb_isect_stack *st);
int nb_blob_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_blob_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_blob_bbox(const struct nb_object *o);
/* Isosurfaces (isosurface.c): `shadow` says the ray is a shadow ray (it may read the
 * thread's cache in st->iso but never fills it, as in POV-Ray). The hits it pushes have
 * already passed the object's clip objects, which POV-Ray tests during the search. */
int nb_isosurface_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			    int inv, int shadow, struct nb_isect_stack *st);
int nb_isosurface_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_isosurface_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_isosurface_bbox(const struct nb_object *o);

/* Lathes (lathe.c) and surfaces of revolution (sor.c), set up with nb_lathe_setup and
 * nb_sor_setup (shape.h). */
int nb_lathe_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		       int inv, struct nb_isect_stack *st);
int nb_lathe_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_lathe_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_lathe_bbox(const struct nb_object *o);
int nb_sor_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		     int inv, struct nb_isect_stack *st);
int nb_sor_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_sor_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_sor_bbox(const struct nb_object *o);

/* POV-Ray's bounding-cylinder test of a lathe or sor segment (bcyl.c): whether the local
 * ray p + k d (|d| = 1) is tested against the segment bounded by radii r1..r2 and heights
 * h1..h2. */
int nb_bcyl_admits(double r1, double r2, double h1, double h2, nb_vec3 p, nb_vec3 d);

/* The ray in a lathe's or sor's own space with a unit direction (*len the local length of
 * the world direction), and POV-Ray's first cull against the heights h1..h2 and radius r2
 * along x: 0 when the ray cannot meet the object. */
int nb_revolution_ray(const struct nb_object *o, const struct nb_ray *ray, double h1, double h2,
		      double r2, nb_vec3 *p, nb_vec3 *d, double *len);
/* One character of `text` (glyph.c, scene/glyph.h). */
int nb_glyph_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		       int inv, struct nb_isect_stack *st);
int nb_glyph_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_glyph_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_glyph_bbox(const struct nb_object *o);

/* Whether world point p is inside every clip object of o (POV-Ray's Point_In_Clip). */
int nb_shape_in_clip(const struct nb_object *o, nb_vec3 p);

/* CSG (csg.c). `flip` is the inversion inherited from enclosing CSG nodes. */
/* An intersection (effective kind) of at most NB_CSG_PLANES_MAX children, with the
 * inversion inv it is traced with; faster when children are planes (csg_planes.c). */
#define NB_CSG_PLANES_MAX 64
int nb_csg_intersect_planes(const struct nb_object *o, const struct nb_ray *r, double tmax,
			    int flip, int inv, struct nb_isect_stack *st);
/* The box of an intersection's solid from its plane children's half-spaces and the other
 * children's solid boxes taken together (csg_hull.c); infinite when they leave it open. */
struct nb_bbox nb_csg_hull_bounds(const struct nb_object *o, int inv);
int nb_csg_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		     int flip, struct nb_isect_stack *st);
int nb_csg_inside(const struct nb_object *o, nb_vec3 p, int flip);
void nb_csg_update_bbox(struct nb_object *o);
/* Bounds of an object's solid (where its inside test can be true), with inversion flip;
 * the object's own bbox must be up to date. Used for intersections and clipping. */
struct nb_bbox nb_csg_solid_bounds(const struct nb_object *c, int flip);
/* The bounds a clip object puts on what it clips: its solid's, but a height field's box
 * (its solid reaches down without end, but POV-Ray gives a clipped object the
 * intersection of its box and the clip's, which its bounding hierarchy culls rays with). */
struct nb_bbox nb_csg_clip_bounds(const struct nb_object *clip);

/* The `flip` of the _flip functions carries the inversion inherited from enclosing CSG in
 * bit 0 and the ray's kind above it: with NB_FLIP_SHADOW (a shadow ray) bounded_by is
 * ignored, as POV-Ray's shadow rays ignore it (measured: a bounded object casts the
 * shadow of the whole object), and shadow_bbox culls instead of bbox. */
#define NB_FLIP_SHADOW 2
/* Set by csg.c for its children: every hit counts, not only the first ones. */
#define NB_FLIP_CHILD 4
#define NB_FLIP_INV(flip) ((flip) & 1)

static inline const struct nb_bbox *nb_cull_box(const struct nb_object *o, int flip)
{
	return (flip & NB_FLIP_SHADOW) ? &o->shadow_bbox : &o->bbox;
}

/* shape.c: dispatch with an inherited inversion, used by csg.c. */
int nb_object_intersect_flip(const struct nb_object *obj, const struct nb_ray *ray,
			     double tmax, int flip, struct nb_isect_stack *st);
int nb_object_inside_flip(const struct nb_object *obj, nb_vec3 p, int flip);

/* ---- helpers shared by the primitives (shape.c) ---- */

/* Pushes one hit at t along the ray, when NB_DEPTH_TOLERANCE < t < tmax. Returns 1 when
 * pushed, 0 when out of range, -1 when out of memory. */
int nb_shape_push(struct nb_isect_stack *st, const struct nb_object *o, const struct nb_ray *r,
		  double t, double tmax, int part);

/* The ray in the object's local space (trans applied inversely; the direction is not
 * renormalised, so t is shared with the world ray). */
static inline void nb_shape_local_ray(const struct nb_object *o, const struct nb_ray *r,
				      nb_vec3 *p, nb_vec3 *d)
{
	if (o->trans) {
		*p = nb_transform_inv_point(o->trans, r->o);
		*d = nb_transform_inv_direction(o->trans, r->d);
	} else {
		*p = r->o;
		*d = r->d;
	}
}

static inline nb_vec3 nb_shape_local_point(const struct nb_object *o, nb_vec3 p)
{
	return o->trans ? nb_transform_inv_point(o->trans, p) : p;
}

/* A local-space normal taken to world space and normalised. */
static inline nb_vec3 nb_shape_world_normal(const struct nb_object *o, nb_vec3 n)
{
	return nb_v3_norm(o->trans ? nb_transform_normal(o->trans, n) : n);
}

/* Exact world bounds of shapes under an optional transform t (NULL = identity):
 * an ellipsoid (the image of a local sphere), a disc of radius r around `axis` (unit), and
 * a torus-like sweep (a circle of radius big around unit `axis` thickened by a ball of
 * radius small). */
struct nb_bbox nb_shape_sphere_bounds(const struct nb_transform *t, nb_vec3 c, double r);
struct nb_bbox nb_shape_disc_bounds(const struct nb_transform *t, nb_vec3 c, nb_vec3 axis,
				    double r);
struct nb_bbox nb_shape_sweep_bounds(const struct nb_transform *t, nb_vec3 c, nb_vec3 axis,
				     double big, double small);

/* Bounds of the half-space n . x <= d of local space (the other side with inv) in world
 * space: unbounded except on one side of one axis when the world normal lies along it. */
struct nb_bbox nb_shape_half_space_bounds(const struct nb_transform *t, nb_vec3 n, double d,
					  int inv);

struct nb_bbox nb_bbox_infinite(void);
struct nb_bbox nb_bbox_empty(void);
struct nb_bbox nb_bbox_union(struct nb_bbox a, struct nb_bbox b);
struct nb_bbox nb_bbox_intersect(struct nb_bbox a, struct nb_bbox b);
int nb_bbox_is_empty(struct nb_bbox b);
/* Unbounded on some axis, or larger than NB_CRITICAL_LENGTH. */
int nb_bbox_is_infinite(struct nb_bbox b);

/* One slab of the ray-box test: narrows [*tmin, *tmax] to where the ray is between lo and
 * hi on this axis. A zero direction component (inv = inf) would give 0 * inf = NaN for an
 * origin on a face plane, so that case is decided by the origin alone (inclusive). */
static inline int nb_slab(double lo, double hi, double o, double inv, double *tmin, double *tmax)
{
	if (isinf(inv))
		return o >= lo && o <= hi;
	double t0 = (lo - o) * inv, t1 = (hi - o) * inv;
	/* Ordered by the direction's sign, not by value, so an empty box (lo > hi) misses. */
	if (inv < 0) {
		double s = t0;
		t0 = t1;
		t1 = s;
	}
	if (t0 > *tmin)
		*tmin = t0;
	if (t1 < *tmax)
		*tmax = t1;
	return *tmin <= *tmax;
}

/* Whether the ray meets box b with some t in [tmin, tmax]; inv_d is 1/d per component. */
static inline int nb_bbox_hit(const struct nb_bbox *b, nb_vec3 o, nb_vec3 inv_d,
			      double tmin, double tmax)
{
	return nb_slab(b->lo.x, b->hi.x, o.x, inv_d.x, &tmin, &tmax) &&
	       nb_slab(b->lo.y, b->hi.y, o.y, inv_d.y, &tmin, &tmax) &&
	       nb_slab(b->lo.z, b->hi.z, o.z, inv_d.z, &tmin, &tmax);
}

static inline nb_vec3 nb_shape_inv_dir(nb_vec3 d)
{
	return nb_v3(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
}

/* Triangles (triangle.c) and meshes (mesh.c). */
int nb_triangle_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			  int inv, struct nb_isect_stack *st);
nb_vec3 nb_triangle_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_triangle_bbox(const struct nb_object *o);
int nb_mesh_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int inv, struct nb_isect_stack *st);
int nb_mesh_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_mesh_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_mesh_bbox(const struct nb_object *o);

/* POV-Ray's ray-triangle test (Intersect_Triangle, intersect_mesh_triangle): the plane
 * n . x + dist = 0 meets the ray at depth t when |n . d| >= NB_EPSILON and t lies in
 * [1e-6, NB_MAX_DISTANCE]; the point then counts when, projected along the dominant `axis`
 * of n, it is on the inner side of all three edges or on one (a comparison of two
 * products, `<` failing, so edges and vertices belong to every triangle that has them).
 * Vertices must be in POV-Ray's order (see nb_triangle_setup). */
static inline int nb_tri_hit(nb_vec3 o, nb_vec3 d, nb_vec3 n, double dist, int axis,
			     const double *p1, const double *p2, const double *p3, double *depth)
{
	double nd = n.x * d.x + n.y * d.y + n.z * d.z;
	if (fabs(nd) < NB_EPSILON)
		return 0;
	double no = n.x * o.x + n.y * o.y + n.z * o.z;
	double t = -(dist + no) / nd;
	if (t < 1e-6 || t > NB_MAX_DISTANCE)
		return 0;
	/* The two coordinates kept after dropping the dominant axis. */
	int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
	const double oo[3] = {o.x, o.y, o.z}, dd[3] = {d.x, d.y, d.z};
	double s = oo[a] + t * dd[a], u = oo[b] + t * dd[b];
	if ((p2[a] - s) * (p2[b] - p1[b]) < (p2[b] - u) * (p2[a] - p1[a]))
		return 0;
	if ((p3[a] - s) * (p3[b] - p2[b]) < (p3[b] - u) * (p3[a] - p2[a]))
		return 0;
	if ((p1[a] - s) * (p1[b] - p3[b]) < (p1[b] - u) * (p1[a] - p3[a]))
		return 0;
	*depth = t;
	return 1;
}

/* POV-Ray's smooth-normal interpolation (SmoothTriangle::Normal, Smooth_Mesh_Normal), not
 * normalised: u from the point's offset from p1 along perp (n1 alone below NB_EPSILON),
 * v along p2 -> p3 on axis vaxis. */
static inline nb_vec3 nb_tri_smooth(nb_vec3 ip, const double *p1, const double *p2,
				    const double *p3, nb_vec3 perp, int vaxis, nb_vec3 n1,
				    nb_vec3 n2, nb_vec3 n3)
{
	nb_vec3 d = nb_v3(ip.x - p1[0], ip.y - p1[1], ip.z - p1[2]);
	double u = nb_v3_dot(d, perp);
	if (u < NB_EPSILON)
		return n1;
	double dv = vaxis == 0 ? d.x : vaxis == 1 ? d.y : d.z;
	double v = (dv / u + p1[vaxis] - p2[vaxis]) / (p3[vaxis] - p2[vaxis]);
	return nb_v3(n1.x + u * (n2.x - n1.x + v * (n3.x - n2.x)),
		     n1.y + u * (n2.y - n1.y + v * (n3.y - n2.y)),
		     n1.z + u * (n2.z - n1.z + v * (n3.z - n2.z)));
}

/* POV-Ray's dominant axis: the largest of x, y, z (ties to the later one: z over y over x
 * only where the comparisons say so). */
static inline int nb_tri_axis(double x, double y, double z)
{
	return x > y ? (x > z ? 0 : 2) : (y > z ? 1 : 2);
}

/* Whether POV-Ray's Compute_Triangle swaps p1 and p2 so the edge tests face inwards. */
static inline int nb_tri_swap(int axis, const double *p1, const double *p2, const double *p3)
{
	int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
	return (p2[a] - p3[a]) * (p2[b] - p1[b]) < (p2[b] - p3[b]) * (p2[a] - p1[a]);
}

/* POV-Ray's Compute_Smooth_Triangle frame: vaxis and perp from p1, p2, p3. */
void nb_tri_perp(const double *p1, const double *p2, const double *p3, nb_vec3 *perp,
		 int *vaxis);

/* Polynomial surfaces (poly.c): poly, cubic and quartic. */
int nb_poly_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax, int inv,
		      struct nb_isect_stack *st);
int nb_poly_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_poly_normal(const struct nb_object *o, const struct nb_isect *h);
/* The polynomial's value at local point q. */
double nb_poly_value(int order, const double *coeffs, nb_vec3 q);
/* The polynomial along p + t d: eqn[h] is the coefficient of t^(order - h), as POV-Ray
 * sums it (eqn has room for order + 1). */
void nb_poly_ray_coeffs(int order, const double *coeffs, nb_vec3 p, nb_vec3 d, double *eqn);

/* Superellipsoids (superellipsoid.c) take `flip`, as blobs do: one that is not a CSG
 * child stops at its first hit. */
int nb_superellipsoid_intersect(const struct nb_object *o, const struct nb_ray *r,
				double tmax, int flip, struct nb_isect_stack *st);
int nb_superellipsoid_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_superellipsoid_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_superellipsoid_bbox(const struct nb_object *o);
/* The implicit function at local point p: negative inside, 0 on the surface. */
double nb_superellipsoid_value(const struct nb_object *o, nb_vec3 p);

/* julia_fractal (julia.c) takes `flip`, as blobs do: one that is not a CSG child stops at
 * its first hit. Its normal is found with the hit (h->n). */
int nb_julia_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax, int flip,
		       struct nb_isect_stack *st);
int nb_julia_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_julia_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_julia_bbox(const struct nb_object *o);

/* Sphere sweeps (sphere_sweep.c), set up with nb_sphere_sweep_setup (shape.h). */
int nb_sphere_sweep_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			      int inv, struct nb_isect_stack *st);
int nb_sphere_sweep_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_sphere_sweep_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_sphere_sweep_bbox(const struct nb_object *o);

/* The ovus (ovus.c), set up with nb_ovus_setup (shape.h). */
int nb_ovus_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int inv, struct nb_isect_stack *st);
int nb_ovus_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_ovus_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_ovus_bbox(const struct nb_object *o);

/* Parametric surfaces (parametric.c): one hit at most, never inside, and `inverse` does
 * nothing (POV-Ray's). */
int nb_parametric_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			    struct nb_isect_stack *st);
nb_vec3 nb_parametric_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_parametric_bbox(const struct nb_object *o);
/* Height fields (hfield.c, hfield_ray.c): `flip` as for blobs (a height field that is
 * not a CSG child stops at the first grid cell with a hit, as POV-Ray's does). A hit's
 * elem is its grid cell (z * nx + x) and its face 0 or 1 the triangle. */
int nb_hfield_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			int flip, struct nb_isect_stack *st);
int nb_hfield_inside(const struct nb_object *o, nb_vec3 p, int inv);
nb_vec3 nb_hfield_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_hfield_bbox(const struct nb_object *o);
/* bicubic_patch (bicubic.c, scene/bicubic.h): never inside, and not changed by `inverse`
 * (POV-Ray's Invert does nothing to a patch). Its normal and (u, v) are found with the hit
 * (h->n, h->uv). */
int nb_bicubic_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
			 struct nb_isect_stack *st);
nb_vec3 nb_bicubic_normal(const struct nb_object *o, const struct nb_isect *h);
struct nb_bbox nb_bicubic_bbox(const struct nb_object *o);
/* The bounds, after building the patch's tree if it has none yet (nb_scene_prepare). */
struct nb_bbox nb_bicubic_prepare(struct nb_object *o);

#endif
