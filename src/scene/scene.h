/* scene.h (internal): the plain scene structures the parser builds and the renderer reads.
 *
 * Everything here lives in the scene's arena and is freed with the scene. The parser fills
 * these structs with final, world-space values: transforms and textures applied to a CSG
 * have already been pushed down to its children, camera vectors are final, and so on, so
 * the renderer never needs to know the SDL's order-of-modifier rules.
 */
#ifndef NB_SCENE_INT_H
#define NB_SCENE_INT_H

#include "core/arena.h"
#include "math/transform.h"
#include "math/vec.h"
#include "nimbus/image.h"
#include "nimbus/scene.h"

/* ---- surfaces ---- */

enum nb_pigment_kind {
	NB_PIGMENT_SOLID,   /* `color` */
	NB_PIGMENT_CHECKER  /* `checker`, two sub-pigments */
};

struct nb_pigment {
	enum nb_pigment_kind kind;
	struct nb_color color;            /* NB_PIGMENT_SOLID */
	struct nb_pigment *sub[2];        /* NB_PIGMENT_CHECKER: the two block pigments */
	const struct nb_transform *trans; /* pattern space from world: apply inverse; NULL = none.
	                                     A checker's block pigments are world-relative too,
	                                     with the checker's transforms composed in. */
};

struct nb_finish {
	struct nb_rgb ambient;   /* default 0.1 */
	struct nb_rgb emission;  /* default 0 */
	double diffuse;          /* default 0.6 */
	double brilliance;       /* default 1 */
	double phong;            /* default 0 */
	double phong_size;       /* default 40 */
	double specular;         /* default 0 */
	double roughness;        /* default 0.05, as written; the renderer uses 1/roughness and
	                            0 gives exponent 0, as in POV-Ray */
	double metallic;         /* 0..1, default 0 */
	struct nb_rgb reflection_min; /* `reflection c` sets min = max = c; default 0 */
	struct nb_rgb reflection_max;
	double reflection_falloff;    /* default 1 */
	double reflection_metallic;   /* `reflection { metallic }`, default 0 */
	int reflection_fresnel;       /* `reflection { fresnel on }` */
	int conserve_energy;
	double crand;
};

struct nb_texture {
	struct nb_pigment *pigment; /* never NULL after parsing */
	struct nb_finish *finish;   /* never NULL after parsing */
	struct nb_texture *next;    /* next layer below (layered textures, later); NULL */
};

struct nb_interior {
	double ior;              /* default 1 */
	double fade_distance;    /* 0 = no fading */
	double fade_power;
	struct nb_rgb fade_color;
};

/* ---- objects ---- */

enum nb_shape_kind {
	NB_SHAPE_SPHERE,
	NB_SHAPE_BOX,
	NB_SHAPE_PLANE,
	NB_SHAPE_CYLINDER,
	NB_SHAPE_CONE,
	NB_SHAPE_DISC,
	NB_SHAPE_TORUS,
	NB_SHAPE_UNION,
	NB_SHAPE_MERGE,
	NB_SHAPE_INTERSECTION
	/* `difference { A B C }` is stored as intersection { A, inverse B, inverse C }. */
};

struct nb_object {
	enum nb_shape_kind kind;
	union {
		struct { nb_vec3 center; double radius; } sphere;
		struct { nb_vec3 lo, hi; } box;              /* corners sorted lo <= hi */
		struct { nb_vec3 normal; double distance; } plane; /* normal . p = distance */
		struct { nb_vec3 base, cap; double radius; int open; } cylinder;
		struct { nb_vec3 base, cap; double base_radius, cap_radius; int open; } cone;
		struct { nb_vec3 center, normal; double radius, hole_radius; } disc;
		struct { double major, minor; int sturm; } torus; /* centred at 0, in the xz plane */
		struct { struct nb_object **children; int n; } csg;
	} u;
	const struct nb_transform *trans; /* object to world; NULL = identity */
	int inverse;   /* inside and outside swapped */
	int hollow;    /* `hollow` (1), `hollow off` (0) */
	int no_shadow;
	int no_image, no_reflection; /* reserved for later issues; parsed when present */
	struct nb_texture *texture;   /* NULL means the default texture */
	struct nb_interior *interior; /* NULL means the default interior (ior 1) */
	struct nb_bbox bbox;          /* world-space bounds, set by nb_object_update_bbox */
};

/* ---- lights and camera ---- */

enum nb_light_kind { NB_LIGHT_POINT, NB_LIGHT_SPOT, NB_LIGHT_PARALLEL };

struct nb_light {
	enum nb_light_kind kind;
	nb_vec3 location;
	nb_vec3 point_at;     /* spot and parallel; default <0,0,1> */
	struct nb_rgb color;
	double radius, falloff, tightness; /* spot: degrees, as written (defaults 30, 45, 0) */
	int shadowless;
	double fade_distance, fade_power;  /* 0 = no fade */
	int media_interaction, media_attenuation; /* defaults on, off */
};

enum nb_camera_kind { NB_CAMERA_PERSPECTIVE, NB_CAMERA_ORTHOGRAPHIC };

/* Final camera vectors after every modifier (look_at, angle, sky, transforms) was applied.
 * A primary ray through image coordinates (u, v) in [-0.5, 0.5] (u to the right, v up) is:
 * perspective: origin = location, direction = direction + u*right + v*up;
 * orthographic: origin = location + u*right + v*up, direction = direction. */
struct nb_camera {
	enum nb_camera_kind kind;
	nb_vec3 location, direction, up, right;
};

/* ---- the scene ---- */

struct nb_isect_stack;
struct nb_bvh;

struct nb_global_settings {
	double assumed_gamma;   /* valid when have_assumed_gamma */
	int have_assumed_gamma;
	int max_trace_level;    /* default 5 */
	struct nb_rgb ambient_light; /* default 1 */
	double adc_bailout;     /* default 1/255 */
	int noise_generator;    /* default 2 for #version >= 3.5, else 1 */
};

struct nb_scene {
	struct nb_arena arena;
	double language_version; /* from #version; 3.7 when absent (with a warning) */
	int version_given;       /* a #version was seen: without one, POV-Ray applies no
	                            output gamma unless assumed_gamma is set */
	struct nb_object **objects; /* top-level objects, in scene order */
	int n_objects;
	struct nb_light **lights;
	int n_lights;
	struct nb_camera camera;
	struct nb_color background; /* default black, transmit 1 for alpha output */
	struct nb_global_settings global;
	struct nb_texture *default_texture; /* POV-Ray's default: black pigment, default finish */
	struct nb_bvh *bvh;         /* built by nb_scene_prepare; owned by the scene */
};

/* Allocates an empty scene with POV-Ray's defaults (camera at <0,0,0> looking +z, ...). */
struct nb_scene *nb_scene_new(void);
/* Builds bounds and the BVH after parsing. Called by nb_scene_load. */
int nb_scene_prepare(struct nb_scene *scene, struct nb_error *err);

/* Default values for a new finish, pigment (black), interior. */
void nb_finish_init(struct nb_finish *f);
void nb_interior_init(struct nb_interior *in);

#endif
