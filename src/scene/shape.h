/* shape.h (internal): ray intersection, inside tests, normals and bounds for every object
 * kind, CSG included, and the bounding hierarchy over a scene's objects.
 *
 * Intersections are collected on a caller-owned stack so no allocation happens per ray once
 * the stack has grown to its working size. All functions are safe to call from many threads
 * at once on the same objects.
 */
#ifndef NB_SHAPE_H
#define NB_SHAPE_H

#include "scene/scene.h"

/* Intersections closer than this along a ray are ignored (POV-Ray's depth tolerance). */
#define NB_DEPTH_TOLERANCE 1e-6

struct nb_isect {
	double t;                    /* distance along the ray (world units for unit rays) */
	nb_vec3 p;                   /* world-space point */
	const struct nb_object *obj; /* the primitive hit (never a CSG node) */
	int part;                    /* which face or part of the primitive, for its normal */
	int elem;                    /* a mesh's triangle (mesh.c), a height field's cell (hfield_ray.c) */
	double w;                    /* a lathe's spline parameter (set by lathe.c only) */
	/* Set only by the primitives that find their normal with the hit (unit, world space):
	 * julia_fractal, bicubic_patch. */
	nb_vec3 n;
	double w2;                   /* a parametric's v, its u in w (parametric.c only) */
	double uv[2];                /* a bicubic_patch's texture (u, v) (bicubic.c only) */
};

struct nb_iso_state;

struct nb_isect_stack {
	struct nb_isect *v;
	int n, cap;
	/* The isosurfaces' per-thread state (below), or NULL: then no isosurface remembers
	 * anything between rays (no cache, no statistics). nb_isect_stack_init sets NULL; the
	 * owner of the stack attaches one and frees it. */
	struct nb_iso_state *iso;
};

void nb_isect_stack_init(struct nb_isect_stack *s);
void nb_isect_stack_release(struct nb_isect_stack *s);
/* Returns 0, or -1 when out of memory. */
int nb_isect_stack_push(struct nb_isect_stack *s, const struct nb_isect *i);

/* Pushes every intersection of `ray` with `obj` with NB_DEPTH_TOLERANCE < t < tmax onto
 * `st`, in no particular order (the torus drops depths below 1e-4, as POV-Ray does); CSG nodes push only the surviving surfaces of their children.
 * Returns the number pushed, or -1 when out of memory. */
int nb_object_intersect(const struct nb_object *obj, const struct nb_ray *ray, double tmax,
			struct nb_isect_stack *st);

/* Whether world point p is inside obj (honouring `inverse` and CSG). */
int nb_object_inside(const struct nb_object *obj, nb_vec3 p);
/* 0 when the object's inside test is false at every point of box (its solid's bounds,
 * half-spaces and inversion included, miss the box); 1 when it may be true somewhere. */
int nb_object_may_contain(const struct nb_object *obj, struct nb_bbox box);

/* Unit world-space surface normal at an intersection, pointing out of the primitive (into
 * the primitive when it is effectively inverted: its own `inverse`, or a subtracted child of
 * a difference). */
nb_vec3 nb_object_normal(const struct nb_isect *hit);

/* Recomputes obj->bbox (and its children's) in world space; infinite objects (planes, and
 * CSG that contains them unbounded) get an infinite box. */
void nb_object_update_bbox(struct nb_object *obj);

/* Computes a prism's spline segments from o->u.prism (spline, sweep, heights, pts, n as
 * parsed, with the closing point POV-Ray adds already appended) into o->u.prism.data,
 * allocated in `arena`. A `degenerate` prism (an unclosed curve) is never hit. Returns 0, or -1 with *msg set to POV-Ray's message ("Too few
 * points in prism.") or "out of memory". */
struct nb_arena;
int nb_prism_setup(struct nb_object *o, struct nb_arena *arena, int degenerate, const char **msg);

/* Computes the segments of a lathe (o->u.lathe.spline set) from its n points p (x the
 * radius, y the height; counts already checked by the parser) into o->u.lathe.data, in
 * `arena`. Returns 0, or -1 when out of memory. */
int nb_lathe_setup(struct nb_object *o, struct nb_arena *arena, const double (*p)[2], int n);
/* Computes the n - 3 segments of a sor from its n >= 4 points. Returns 0, -1 when two
 * points that bound a slope have (almost) the same height (POV-Ray's "Incorrect point in
 * surface of revolution."), -2 when out of memory. */
int nb_sor_setup(struct nb_object *o, struct nb_arena *arena, const double (*p)[2], int n);

/* One modeling sphere of a sphere_sweep, as written. */
struct nb_sweep_sphere {
	nb_vec3 center;
	double radius;
};
/* Computes a sphere_sweep's segments (o->u.sweep.spline set) from its n modeling spheres
 * (n >= 2 for linear_spline, n >= 4 for the others: the parser checks) into
 * o->u.sweep.data, in `arena`; the spheres are copied. Returns 0, or -1 when out of
 * memory. */
int nb_sphere_sweep_setup(struct nb_object *o, struct nb_arena *arena,
			  const struct nb_sweep_sphere *s, int n);
/* Fills an ovus's derived values from o->u.ovus.bottom and top (both >= 0 and
 * top < 2 bottom: the parser checks, and makes a sphere otherwise). */
void nb_ovus_setup(struct nb_object *o);

/* POV-Ray's `precompute depth, x, y, z` of a parametric (o->u.param set): the bounds of
 * the coordinates whose bit (1 x, 2 y, 4 z) is in `axes` over the first `depth` (1..20)
 * levels of the (u, v) subdivision, into o->u.param.pre, in `arena`. Returns 0, or -1
 * when out of memory. */
int nb_parametric_precompute(struct nb_object *o, struct nb_arena *arena, int axes, int depth);

/* ---- isosurfaces (isosurface.c) ---- */

/* What POV-Ray 3.7 keeps per isosurface while rendering: the largest gradient the root
 * finder met, and with `evaluate` the max_gradient it has adapted to and its statistics
 * (POV-Ray keeps these in the object, shared by all threads; nimbus keeps them per thread
 * and merges them after the render). */
struct nb_iso_slot {
	double gradient;      /* largest |df/dt| seen between two samples */
	double max_gradient;  /* the max_gradient in force (changes only with evaluate) */
	double initial;       /* the isosurface's own max_gradient */
	double eval_max, eval_cnt, eval_sum, eval_var;
};

/* One thread's isosurface state: POV-Ray's ISO_ThreadData (the last ray segment that had
 * no root, which lets the next ray nearby skip its search) and a slot per isosurface. */
struct nb_iso_state {
	const struct nb_object *current; /* the isosurface the cache belongs to */
	int cache;
	nb_vec3 p, d;                    /* the cached segment's ends (local space) */
	double fmax;                     /* the smallest value sampled on it */
	int n;
	struct nb_iso_slot slot[];       /* n of them */
};

/* A state for `scene`'s isosurfaces, slots initialised from their max_gradient; NULL when
 * out of memory. Free with free(). */
struct nb_iso_state *nb_iso_state_new(const struct nb_scene *scene);

/* The start of a tile: forgets the cached segment (the next ray has no neighbour) and
 * what evaluate adapted, so a tile renders the same whichever thread has it. The
 * statistics are kept. */
static inline void nb_iso_state_forget(struct nb_iso_state *s)
{
	if (!s)
		return;
	s->cache = 0;
	for (int i = 0; i < s->n; i++)
		s->slot[i].max_gradient = s->slot[i].initial;
}

/* POV-Ray's end-of-render messages about max_gradient for the scene's top-level
 * isosurfaces that are not copies, from the merged states of every thread: calls
 * `message` (when not NULL) with NB_MSG_WARNING and each text, as POV-Ray words it. */
void nb_iso_warnings(const struct nb_scene *scene, struct nb_iso_state *const *states, int n,
		     nb_message_fn message, void *user);

/* Bounding volume hierarchy over a scene's top-level objects. Objects with infinite bounds
 * are kept in a separate list and always tested. */
struct nb_bvh *nb_bvh_build(struct nb_object *const *objects, int n);
void nb_bvh_free(struct nb_bvh *bvh);

/* POV-Ray's floors for the first hit: camera, reflected and refracted rays take the closest
 * t >= NB_MIN_ISECT_DEPTH; shadow rays take t > NB_SMALL_TOLERANCE. */
#define NB_MIN_ISECT_DEPTH 1e-4
#define NB_SMALL_TOLERANCE 1e-3

/* What a ray is, for nb_bvh_first_hit's `shadow_ray` (bits): a shadow ray, which passes
 * no_shadow objects by; an image ray (POV-Ray's: the camera's, or one refracted from it,
 * never reflected), which passes no_image objects by; a reflection ray (one reflected at
 * least once), which passes no_reflection objects by. 0 is a ray that sees everything. */
enum { NB_HIT_SHADOW = 1, NB_HIT_IMAGE = 2, NB_HIT_REFLECTION = 4 };

/* Closest intersection with t < tmax above the floor above (NB_SMALL_TOLERANCE when
 * `shadow_ray` has NB_HIT_SHADOW, else NB_MIN_ISECT_DEPTH). Objects marked for the ray's
 * kinds (NB_HIT_* bits of `shadow_ray`) are skipped. Returns 1 and fills *hit when found, 0 when not, -1 when out
 * of memory. `st` is scratch. */
int nb_bvh_first_hit(const struct nb_bvh *bvh, const struct nb_ray *ray, double tmax,
		     int shadow_ray, struct nb_isect *hit, struct nb_isect_stack *st);

/* ---- triangles and meshes (triangle.c, mesh.c) ---- */

/* POV-Ray's Compute_Triangle on t->p (and t->n with t->smooth, unit normals): the plane,
 * the swap of p[0] and p[1], the smooth frame. Returns 0, or -1 when t is degenerate (a
 * zero cross product, or vertex normals not all on one side of the plane), which is then
 * never hit. */
int nb_triangle_setup(struct nb_triangle *t);
/* Moves a triangle object by tr (nb_object_move does it instead of composing a
 * transform): a moved copy of its data from the scene's arena. NB_ERR_NOMEM. */
int nb_triangle_move(struct nb_object *o, const struct nb_transform *tr);
/* The same for a bicubic_patch: its control points moved and subdivided again (bicubic.c,
 * as POV-Ray does on every transform). NB_ERR_NOMEM. */
int nb_bicubic_move(struct nb_object *o, const struct nb_transform *tr);

/* One face of a mesh as read: vertex, normal (-1: flat) and uv indices, and the texture
 * index (-1: the object's texture). */
struct nb_mesh_face {
	int v[3], n[3], uv[3];
	int tex;
	/* three: the face has a texture per vertex (tex, tex23[0], tex23[1]), blended by the
	 * hit's barycentric weights (POV-Ray's ThreeTex); 0 for one texture. */
	int three;
	int tex23[2];
};
/* What nb_mesh_new builds a mesh from. Vertices and normals are single precision, as
 * POV-Ray stores them; normals must be unit length. `inside` of length < NB_EPSILON per
 * axis means none: the mesh is then not solid. */
struct nb_mesh_input {
	const float (*vert)[3];
	int n_verts;
	const float (*nrm)[3];
	int n_normals;
	const double (*uv)[2];
	int n_uvs;
	const struct nb_mesh_face *faces;
	int n_faces;
	nb_vec3 inside;
};
/* Builds a mesh in `arena` (POV-Ray's Compute_Mesh_Triangle on every face, then the
 * mesh's own bounding tree). Faces whose normals all agree become flat. The input is
 * copied. Returns NULL when out of memory. */
struct nb_mesh *nb_mesh_new(struct nb_arena *arena, const struct nb_mesh_input *in);
int nb_mesh_triangle_count(const struct nb_mesh *m);
/* The texture of the triangle a hit found (NULL: the object's own), and POV-Ray's UV
 * coordinates of the hit (uv.c; for objects without their own: the point's x and y). */
const struct nb_texture *nb_object_hit_texture(const struct nb_isect *h);
/* The textures a mesh face with three of them blends at the hit, with their weights
 * (POV-Ray's Mesh::Determine_Textures: the barycentric weights in single precision,
 * normalised by their sum). Returns 3, or 0 when the face has one texture or none. */
int nb_object_hit_textures3(const struct nb_isect *h, const struct nb_texture *tex[3], float w[3]);
void nb_object_hit_uv(const struct nb_isect *h, double uv[2]);

#endif
