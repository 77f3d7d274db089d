/* blob.h (internal): POV-Ray 3.7's blob, for the grammar that builds one and the renderer
 * that textures it; the geometry (intersect, inside, normal, bbox) is shape_int.h's.
 *
 * A blob is a sum of fields, one per component, each strength * (1 - (d/r)^2)^2 inside its
 * radius r and 0 outside; the surface is where the sum equals the threshold, the inside
 * where it is above. A sphere component measures d from its centre (an ellipsoid once a
 * transform other than translate, rotate and uniform scale was applied to it), a cylinder
 * component from its axis, and POV-Ray splits a cylinder into three elements: the
 * cylinder between its end planes and two hemispheres that round its ends. Everything
 * here is in the blob's own space (o->trans takes it to the world) and lives in the
 * scene's arena; a blob's data is read-only once built, so copies of the object share it.
 * docs/povray-behaviour.md ("Blobs") says what is POV-Ray's and how it was established.
 */
#ifndef NB_BLOB_H
#define NB_BLOB_H

#include "core/arena.h"
#include "scene/scene.h"

enum nb_blob_kind {
	NB_BLOB_SPHERE,    /* centre o, no transform */
	NB_BLOB_ELLIPSOID, /* centre o in the element's space, trans to blob space */
	NB_BLOB_CYLINDER,  /* the z axis from 0 to len in the element's space */
	NB_BLOB_BASE,      /* the hemisphere z <= 0 around the element's origin */
	NB_BLOB_APEX       /* the hemisphere z >= len around (0, 0, len) */
};

/* A component as written, what the grammar fills (nb_blob_component_move transforms it). */
struct nb_blob_component {
	int cylinder;                     /* 0: sphere or ellipsoid */
	nb_vec3 center;                   /* a sphere's centre (in its own space with trans) */
	double radius2, strength, len;    /* len: a cylinder's length */
	const struct nb_transform *trans; /* component space to blob space; NULL for a sphere
	                                     moved only by translate, rotate and uniform scale */
};

/* One element: field (c0 d + c1) d + c2 for squared distance d < rad2, else 0. */
struct nb_blob_element {
	enum nb_blob_kind kind;
	int comp;          /* the component (as written, from 0) it came from, for its texture */
	double c0, c1, c2; /* strength / r^4, -2 strength / r^2, strength */
	double rad2, len;
	nb_vec3 o;
	const struct nb_transform *trans;
	nb_vec3 bc;        /* bounding sphere in blob space (POV-Ray's, for `hierarchy`) */
	double br2;
};

/* A node of nimbus's own box tree over the elements' bounding spheres (for `hierarchy`;
 * which elements count is still decided by each one's sphere). A leaf (count > 0) holds
 * order[first .. first + count - 1]; an inner node's children are nodes first, first + 1. */
struct nb_blob_node {
	struct nb_bbox box;
	int first, count;
};

struct nb_blob {
	double threshold;
	int n;                      /* elements, in POV-Ray's order: components last written
	                               first, a cylinder followed by its base and apex */
	struct nb_blob_element *e;
	int n_components;
	struct nb_bbox bounds;      /* blob space: the elements of positive strength */
	struct nb_blob_node *nodes; /* NULL for small blobs: every element is tried */
	int *order;
};


/* Moves component c by t: `kw` is the transform's keyword ("translate", "rotate", "scale",
 * or anything else for `matrix` and `transform`). A plain sphere stays one under
 * translate, rotate and uniform scale and becomes an ellipsoid otherwise. The new
 * transform, when one is needed, comes from `arena`. Returns 0, or -1 when out of memory. */
int nb_blob_component_move(struct nb_blob_component *c, const char *kw,
			   const struct nb_transform *t, struct nb_arena *arena);

/* A cylinder component from base to apex (|apex - base| >= 1e-10, which the caller
 * checks): its frame as POV-Ray's Compute_Coordinate_Transform builds it. */
int nb_blob_component_cylinder(struct nb_blob_component *c, nb_vec3 base, nb_vec3 apex,
			       struct nb_arena *arena);

/* Builds the blob of n >= 1 components (as written) with the given threshold, in `arena`.
 * Returns NULL when out of memory. */
struct nb_blob *nb_blob_new(struct nb_arena *arena, double threshold,
			    const struct nb_blob_component *comps, int n);

/* Blobs with more elements than this get a box tree. */
#define NB_BLOB_TREE_MIN 8
/* The deepest box tree nb_blob_new builds (its traversals keep a stack this deep). */
#define NB_BLOB_TREE_DEPTH 48

/* The field at a point of blob space (`hierarchy` as the object has it). */
double nb_blob_field(const struct nb_blob *b, nb_vec3 p, int hierarchy);

/* POV-Ray's texture blend on a multi-textured blob at world point p: every element whose
 * field is not zero there gives its component's texture (`fallback` when it has none) the
 * weight |field|, the weights are normalised to sum 1 (in single precision, as POV-Ray's
 * colour type), and those under `bailout` are skipped. visit() is called for each in the
 * blob's element order. o must be a blob with u.blob.textures set. */
typedef void nb_blob_texture_visit(const struct nb_texture *tex, double weight, void *user);
void nb_blob_textures(const struct nb_object *o, nb_vec3 p, const struct nb_texture *fallback,
		      double bailout, nb_blob_texture_visit *visit, void *user);

#endif
