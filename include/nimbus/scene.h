/* scene.h: scenes - loaded from a POV-Ray 3.7 scene file, or built in C - and the parts a
 * scene is built from: camera, lights, objects and CSG, surfaces, containers with media,
 * background.
 *
 * Ownership: a scene owns everything in it (objects, textures, media, the density pool of
 * its densities and transfers) and nb_scene_free releases it all. Object handles point
 * into their scene; they stay valid until the scene is freed and must not be freed on
 * their own.
 *
 * Thread safety: loading and building are single-threaded (one scene per thread at a time;
 * two scenes may be built on two threads). A prepared scene (nb_scene_prepare, which
 * nb_scene_load does) is read-only: it may be rendered any number of times, from any
 * number of threads at once.
 *
 * Units: world units (the scene's own unit of length), angles in degrees, colours linear
 * (a 3.7 scene's working space) with POV-Ray's filter and transmit in [0, 1].
 *
 * Errors: functions that can fail return an nb_status and fill `err` (which may be NULL)
 * with the reason; builders that return a handle return NULL instead. A failed call leaves
 * the scene as it was.
 */
#ifndef NIMBUS_SCENE_H
#define NIMBUS_SCENE_H

#include "nimbus/density.h"
#include "nimbus/image.h"
#include "nimbus/material.h"
#include "nimbus/nimbus.h"
#include "nimbus/pattern.h"
#include "nimbus/vector.h"

#ifdef __cplusplus
extern "C" {
#endif

struct nb_scene;

/* ---- loading a scene file ---- */

enum nb_message_kind { NB_MSG_DEBUG, NB_MSG_WARNING, NB_MSG_STATUS };

/* Called, on the loading thread, for #debug and #warning text and parser warnings: `text`
 * is NUL-terminated and holds exactly what the scene asked to print. */
typedef void (*nb_message_fn)(void *user, enum nb_message_kind kind, const char *text);

struct nb_parse_options {
	const char *const *include_dirs; /* searched after the scene's folder, in order */
	int n_include_dirs;
	/* POV-Ray's Declare=: "NAME=VALUE" strings, VALUE a float, a "string", or (nimbus
	 * only) a vector "<x, y, z>" of 2 to 5 numbers. */
	const char *const *declares;
	int n_declares;
	/* NULL, or n_declares flags the parse sets: 0 for a declared identifier the scene never
	 * named, 1 for one it named (read it, tested it with #ifdef, ...), 2 for one it named
	 * and whose value it had replaced by the end (a #declare without #ifndef: the option
	 * may have had no effect). */
	unsigned char *declares_used;
	double clock;     /* value of `clock` (default 0) */
	/* Animation values POV-Ray predeclares (clock_delta, clock_on, frame_number,
	 * initial_frame, final_frame, initial_clock, final_clock). For a still image POV-Ray
	 * 3.7 has them all 0 (measured), and so do the defaults. */
	double clock_delta, initial_clock, final_clock;
	int clock_on, frame_number, initial_frame, final_frame;
	/* #fopen: files may be read from the scene's folder and the include folders; written
	 * (#fopen ... write or append) only inside the scene's folder, `output_dir` and the
	 * folders in allow_write (nimbus --allow-write DIR), checked after realpath. Anything
	 * else is refused with an error. Relative names are taken from the scene's folder. */
	const char *output_dir; /* NULL: none besides the scene's folder */
	const char *const *allow_write;
	int n_allow_write;
	int image_width;  /* values of image_width/image_height (default 160x120) */
	int image_height;
	nb_message_fn message; /* may be NULL: messages are dropped */
	void *message_user;
	/* nimbus --lenient: an unsupported object, object modifier or block (photons {},
	 * radiosity {}, ...) is skipped, braces and all, with one located warning per keyword
	 * ("file:line:col: warning: KEYWORD is not supported; skipped"), instead of the
	 * default NB_ERR_UNSUPPORTED error. An unsupported object becomes an empty union. */
	int lenient;
};

/* Fills `opts` with the defaults (no extra include folders, clock 0, 160x120). */
NB_API void nb_parse_options_init(struct nb_parse_options *opts);

/* Parses and prepares the scene file at `path`. On success *out owns the new scene (free
 * with nb_scene_free); on failure *out is NULL and `err` says where and why (file, line,
 * column and the source line for scene errors; NB_ERR_PARSE, NB_ERR_UNSUPPORTED,
 * NB_ERR_IO, NB_ERR_USER for #error, NB_ERR_NOMEM). The include search order is: the
 * scene's folder, opts->include_dirs, $NIMBUS_INCLUDE (colon-separated), nimbus's
 * installed textures/ folder, then POV-Ray's include folder when it exists. opts NULL
 * means the defaults. */
NB_API int nb_scene_load(const char *path, const struct nb_parse_options *opts,
			 struct nb_scene **out, struct nb_error *err);

/* The same for scene text held in memory; `name` is used in messages and as the base for
 * relative includes (its folder). */
NB_API int nb_scene_load_string(const char *text, const char *name,
				const struct nb_parse_options *opts, struct nb_scene **out,
				struct nb_error *err);

/* Frees the scene and everything it owns; NULL is allowed. */
NB_API void nb_scene_free(struct nb_scene *scene);

/* How the scene wants integer image files (PNG) encoded: its assumed_gamma and #version
 * (a built scene is a #version 3.7 scene: linear working space, sRGB files). */
NB_API struct nb_encoding nb_scene_encoding(const struct nb_scene *scene);

/* ---- building a scene in C ----
 *
 * A built scene follows the scene language's meaning, with one rule of placement kept
 * simple: every part is placed where it is made. An object's transform moves its shape (a
 * CSG's children and clip objects with it), not the pigment or media given to it; patterns
 * and densities carry their own placement (nb_pattern_transform, nb_density_transform), in
 * world space. So nothing depends on the order of calls. Call nb_scene_prepare when done;
 * then render it (render.h). */

/* An empty #version 3.7 scene with POV-Ray's defaults: the default camera (at the origin,
 * looking along +z, right <1.33, 0, 0>), a black background that is transparent for alpha
 * output, no lights, no objects, ambient_light 1, max_trace_level 5, noise generator 2.
 * NULL when out of memory. */
NB_API struct nb_scene *nb_scene_new(void);

/* The pool the scene owns, for the densities, transfer functions and patterns of its media
 * and pigments (density.h, transfer.h, pattern.h); freed with the scene. */
NB_API struct nb_density_pool *nb_scene_density_pool(struct nb_scene *scene);

/* Compiles the scene's media and builds its bounds and bounding hierarchy. Call it after
 * the last change and before rendering; calling it again after further changes is
 * allowed. NB_ERR_INVALID for media settings out of range (the message names them),
 * NB_ERR_NOMEM. */
NB_API int nb_scene_prepare(struct nb_scene *scene, struct nb_error *err);

/* -- camera -- */

/* POV-Ray 3.7's camera types (the C builder below makes perspective and orthographic
 * cameras; scene files reach the others). */
enum nb_camera_kind {
	NB_CAMERA_PERSPECTIVE,
	NB_CAMERA_ORTHOGRAPHIC,
	NB_CAMERA_FISHEYE,
	NB_CAMERA_ULTRA_WIDE_ANGLE,
	NB_CAMERA_OMNIMAX,
	NB_CAMERA_PANORAMIC,
	NB_CAMERA_CYLINDER_1, /* `cylinder 1`: axis along up */
	NB_CAMERA_CYLINDER_2, /* axis along right */
	NB_CAMERA_CYLINDER_3, /* axis along up, orthographic along up */
	NB_CAMERA_CYLINDER_4, /* axis along right, orthographic along right */
	NB_CAMERA_SPHERICAL,
	NB_CAMERA_MESH /* mesh_camera (scene files only) */
};

/* A camera as POV-Ray's `camera { location look_at angle sky right up }` sets it up. */
struct nb_camera_desc {
	enum nb_camera_kind kind; /* default perspective */
	nb_vec3 location;         /* default <0, 0, 0> */
	nb_vec3 look_at;          /* default <0, 0, 1> */
	nb_vec3 sky;              /* the up direction look_at keeps, default <0, 1, 0> */
	/* The horizontal field of view in degrees (0 < angle < 180); 0 keeps POV-Ray's
	 * direction of length 1 (about 67.4 degrees with the default right). Orthographic
	 * cameras take no angle: they see the width |right| * distance to look_at. */
	double angle;
	/* |right| / |up|: POV-Ray's default 1.33 (right <1.33, 0, 0>, up y). Give the image's
	 * width / height for square pixels. */
	double aspect;
};

/* Fills c with the defaults above (angle 0, aspect 1.33). */
NB_API void nb_camera_desc_init(struct nb_camera_desc *c);

/* Sets the scene's camera. NB_ERR_INVALID when location and look_at coincide, the angle is
 * outside (0, 180) or the aspect is not positive. A sky parallel to the view keeps right
 * along x, as POV-Ray does (it warns). */
NB_API int nb_scene_set_camera(struct nb_scene *scene, const struct nb_camera_desc *c,
			       struct nb_error *err);

/* -- background and global settings -- */

/* `background { c }`: what rays that hit nothing see (default black, transmit 1). */
NB_API void nb_scene_set_background(struct nb_scene *scene, struct nb_color c);
/* global_settings { ambient_light c } (default <1, 1, 1>): multiplies every finish's
 * ambient. */
NB_API void nb_scene_set_ambient_light(struct nb_scene *scene, struct nb_rgb c);

/* -- lights -- */

enum nb_light_kind { NB_LIGHT_POINT, NB_LIGHT_SPOT, NB_LIGHT_PARALLEL, NB_LIGHT_CYLINDER };

/* `light_source { location color ... }`. */
struct nb_light_desc {
	enum nb_light_kind kind;
	nb_vec3 location;
	nb_vec3 point_at;     /* spot, cylinder and parallel lights aim at it (default <0,0,1>) */
	struct nb_rgb color;  /* default white */
	/* spotlight: cone radius and falloff in degrees (defaults 30, 45); cylinder: in world
	 * units (defaults 0.75, 1); tightness (default 0) for both */
	double radius, falloff, tightness;
	int shadowless;
	double fade_distance, fade_power; /* 0: no fade (POV-Ray's fade counts distance twice:
	                                     docs/povray-media.md 3.2) */
	int media_interaction;  /* default 1: lights media */
	int media_attenuation;  /* default 0: media do not dim it on its way */
	/* area_light <axis1>, <axis2>, size1, size2 (size1 and size2 of 1: a point light):
	 * lights sampled on a grid with POV-Ray's adaptive subdivision (`adaptive`, default 0
	 * for a 3.7 scene samples the corners first) and `circular`, `orient`. No jitter: it
	 * would make the image depend on POV-Ray's random sequence. */
	nb_vec3 axis1, axis2;
	int size1, size2;
	int adaptive, circular, orient;
};

/* Fills l with POV-Ray's defaults for `kind`, at the origin. */
NB_API void nb_light_desc_init(struct nb_light_desc *l, enum nb_light_kind kind);

/* Adds a light (copied). NB_ERR_INVALID for a non-positive area size, a cylinder or spot
 * radius above its falloff being allowed as POV-Ray allows it. */
NB_API int nb_scene_add_light(struct nb_scene *scene, const struct nb_light_desc *l,
			      struct nb_error *err);

/* -- objects -- */

struct nb_object;

/* Shapes, made in the scene and owned by it; add them with nb_scene_add_object (or as
 * children of a CSG). Each returns NULL (err filled, NB_ERR_INVALID) on a degenerate shape
 * - radius <= 0, a zero normal or axis - or when out of memory. */
NB_API struct nb_object *nb_object_sphere(struct nb_scene *scene, nb_vec3 center, double radius,
					  struct nb_error *err);
/* A box between two corners (any two opposite ones). */
NB_API struct nb_object *nb_object_box(struct nb_scene *scene, nb_vec3 corner1, nb_vec3 corner2,
				       struct nb_error *err);
/* The plane normal . p = distance: the normal need not be unit length (POV-Ray normalises
 * it and keeps the distance as written); its inside is the side the normal points away
 * from. */
NB_API struct nb_object *nb_object_plane(struct nb_scene *scene, nb_vec3 normal, double distance,
					 struct nb_error *err);
NB_API struct nb_object *nb_object_cylinder(struct nb_scene *scene, nb_vec3 base, nb_vec3 cap,
					    double radius, int open, struct nb_error *err);
NB_API struct nb_object *nb_object_cone(struct nb_scene *scene, nb_vec3 base, double base_radius,
					nb_vec3 cap, double cap_radius, int open,
					struct nb_error *err);
NB_API struct nb_object *nb_object_disc(struct nb_scene *scene, nb_vec3 center, nb_vec3 normal,
					double radius, double hole_radius, struct nb_error *err);
/* A torus about the y axis through the origin (move it with nb_object_transform). */
NB_API struct nb_object *nb_object_torus(struct nb_scene *scene, double major, double minor,
					 struct nb_error *err);

enum nb_csg_kind { NB_CSG_UNION, NB_CSG_MERGE, NB_CSG_INTERSECTION, NB_CSG_DIFFERENCE };

/* union, merge, intersection or difference (the first child minus the others) of n >= 1
 * children, which become the CSG's: each object may be a child, or added to the scene,
 * once. Children without a pigment, finish or media of their own take the CSG's, as in
 * POV-Ray. NB_ERR_INVALID for a child used twice. */
NB_API struct nb_object *nb_object_csg(struct nb_scene *scene, enum nb_csg_kind kind,
				       struct nb_object *const *children, int n,
				       struct nb_error *err);

/* Moves the object's shape by t (see "placed where it is made" above). */
NB_API int nb_object_transform(struct nb_object *obj, const struct nb_transform *t,
			       struct nb_error *err);

/* -- surfaces -- */

/* A solid pigment (`pigment { rgbft c }`). Objects without a pigment are black, opaque, as
 * in POV-Ray. */
NB_API int nb_object_set_color(struct nb_object *obj, struct nb_color c, struct nb_error *err);

/* A pattern pigment: `pat`'s value at the point (world space: give the pattern its own
 * transforms) looked up in a colour map of n entries (value, colour), or in POV-Ray's
 * default map for the pattern when n is 0 (`pigment { bozo }`). The pattern must come from
 * the scene's pool; the entries are copied. Entries out of order are searched as POV-Ray
 * searches them (the first entry at or above the value, scanning from the first). */
struct nb_color_entry {
	double value;
	struct nb_color color;
};
NB_API int nb_object_set_pigment(struct nb_object *obj, const struct nb_pattern *pat,
				 const struct nb_color_entry *map, int n, struct nb_error *err);

/* `finish { ... }`: how the surface takes light. */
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
	/* `irid { amount thickness t turbulence u }`: thin-film interference tinting the light
	 * and mirror rays of the layer (render/irid.c); amount 0 = none. POV-Ray keeps them as
	 * floats, and so do the values here (rounded to float when read). */
	double irid, irid_thickness, irid_turbulence;
};
/* Fills f with POV-Ray's default finish. */
NB_API void nb_finish_init(struct nb_finish *f);
/* Gives the object a finish (copied). */
NB_API int nb_object_set_finish(struct nb_object *obj, const struct nb_finish *f,
				struct nb_error *err);

/* -- flags -- */

/* `hollow` (needed for media inside the object, docs/povray-media.md 1.1; a CSG passes it
 * to the children that were not given their own) and `no_shadow`. */
NB_API void nb_object_set_hollow(struct nb_object *obj, int on);
NB_API void nb_object_set_no_shadow(struct nb_object *obj, int on);
/* `inverse`: inside and outside swap (a CSG by De Morgan, as POV-Ray does); inverting twice
 * restores the object. */
NB_API void nb_object_invert(struct nb_object *obj);

/* -- media -- */

/* `interior { media { ... } }`: the object becomes a container of the medium m (copied,
 * with its list of densities; the densities and transfers themselves must come from the
 * scene's pool). A medium is seen where rays cross the object's surface: give the object a
 * pigment with transmit 1 (nb_object_set_color with t = 1) to see the medium alone. Adding
 * a medium makes the object hollow, as POV-Ray requires for media. Several media add up. */
NB_API int nb_object_add_medium(struct nb_object *obj, const struct nb_medium *m,
				struct nb_error *err);
/* `interior { ior n }` (default 1). */
NB_API int nb_object_set_ior(struct nb_object *obj, double ior, struct nb_error *err);

/* A scene-level `media { ... }` (atmospheric media, copied as above): fills all space that
 * no solid object covers, lit by every light with media_interaction. */
NB_API int nb_scene_add_medium(struct nb_scene *scene, const struct nb_medium *m,
			       struct nb_error *err);

/* Adds an object (a shape or a CSG) to the scene, once. NB_ERR_INVALID for an object that
 * is already in the scene or a child of a CSG. */
NB_API int nb_scene_add_object(struct nb_scene *scene, struct nb_object *obj,
			       struct nb_error *err);

#ifdef __cplusplus
}
#endif
#endif
