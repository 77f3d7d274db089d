/* texture.h: textures as POV-Ray 3.7 builds them from pigments, normals and finishes:
 * plain textures, layered textures, and patterned textures (texture_map, block lists,
 * `average`) resolved into the weighted plain textures they blend at a point
 * (ComputeOneTextureColour), and what a texture lets through on shadow rays
 * (ComputeShadowColour). Lighting a texture (the finish) is the renderer's
 * (render/shade.c).
 *
 * Included by the scene structures, the renderer and the grammar. Textures are plain data
 * in the scene's arena; evaluation is thread-safe and allocates nothing.
 */
#ifndef NB_TEXTURE_TEXTURE_H
#define NB_TEXTURE_TEXTURE_H

#include "math/vec.h"
#include "nimbus/scene.h"
#include "pattern/pattern.h"
#include "texture/normal.h"
#include "texture/pigment.h"
#include "volume/map.h"

/* struct nb_finish and nb_finish_init are public (nimbus/scene.h): a texture's finish is
 * plain data that the C builder takes as it is. */

/* A texture layer. Plain textures have pigment, normal and finish; a patterned texture
 * (`texture { checker texture {A} texture {B} }`, `texture_map`, `average`) has `map` of
 * NB_MAP_TEXTURE entries chosen by `pattern`, and its entries are full textures (layered
 * themselves). Layered textures (`texture {A} texture {B}` on one object) chain through
 * `next`: the first layer in the list is the topmost (the last written). */
struct nb_texture {
	struct nb_pigment *pigment; /* never NULL after parsing for plain textures */
	struct nb_normal *normal;   /* NULL = no perturbation */
	struct nb_finish *finish;   /* never NULL after parsing for plain textures */
	struct nb_pattern *pattern; /* non-NULL: a patterned texture */
	const struct nb_map *map;   /* its NB_MAP_TEXTURE entries */
	struct nb_texture *next;    /* next layer below; NULL */
	/* `texture { uv_mapping ... }`: the texture to use instead, at the hit's uv point
	 * (u, v, 0) (POV-Ray's UV_MAP_PATTERN); NULL for none. Never transformed. */
	const struct nb_texture *uv;
};

struct nb_pattern_surface;
/* A patterned texture above a leaf, linked innermost first. */
struct nb_texture_parent {
	const struct nb_pattern *pattern;
	const struct nb_texture_parent *up; /* the next one out; NULL at the outermost */
};

/* One plain texture (a chain of layers) that a patterned texture selects at a point: its
 * weight, the point its layers are evaluated at (the parents' warped point) and the
 * patterned parents whose transforms the normals pass through. */
struct nb_texture_leaf {
	double weight;
	const struct nb_texture *tex;
	nb_vec3 p;
	const struct nb_texture_parent *parents; /* innermost first; NULL for none */
	int n_parents;
	const struct nb_pattern_surface *surface; /* the hit (uv_mapping normals), or NULL */
};

/* Whether `tex` is plain (a chain of layers, its own only leaf) rather than patterned. */
static inline int nb_texture_is_plain(const struct nb_texture *tex)
{
	return !tex->uv && (!tex->pattern || !tex->map || tex->map->n <= 0);
}

/* What nb_texture_leaves calls for each leaf; the leaf and its parents live only during the
 * call. */
typedef void nb_texture_visit(const struct nb_texture_leaf *leaf, void *user);

/* Resolves `tex` at world point p into the weighted plain textures it blends there
 * (texture_map, block lists and average as POV-Ray's ComputeOneTextureColour walks them; a
 * plain texture gives itself with weight 1) and calls visit(leaf, user) for each, in
 * POV-Ray's order. There is no limit on the number of leaves or on the nesting (the walk
 * recurses once per patterned level, on the caller's stack, and stores nothing); the
 * texture must not contain itself. */
void nb_texture_leaves(const struct nb_texture *tex, nb_vec3 p, nb_texture_visit *visit, void *user);
/* nb_texture_leaves at a surface hit: patterns that read the intersection (slope, aoi;
 * pattern/pattern_surface.h) select entries from `surface` (NULL: as nb_texture_leaves). */
void nb_texture_leaves_surface(const struct nb_texture *tex, nb_vec3 p,
			       const struct nb_pattern_surface *surface, nb_texture_visit *visit,
			       void *user);

/* The shading normal of one layer of a leaf: `n` through the parents' warps, perturbed by
 * the layer's normal at the leaf's point, and back (ComputeLightedTexture's layNormal). */
nb_vec3 nb_texture_layer_normal(const struct nb_texture_leaf *leaf,
				const struct nb_texture *layer, nb_vec3 n);

/* What texture `tex` lets through at world point p (shadow rays, POV-Ray's
 * ComputeShadowColour): over the layers of each plain texture the product of
 * rgb*filter + transmit, patterned textures blended by weight. `quality` is the render's
 * +Q (quick colours below +Q6). */
struct nb_rgb nb_texture_through(const struct nb_texture *tex, nb_vec3 p, int quality);

/* The same for an interior with fake caustics (POV-Ray's ComputeShadowTexture): every layer
 * also multiplies by 1 + |n . dir|^power, n the layer's normal (perturbed from +Q8 up) from
 * `raw`, the surface normal turned against dir, the shadow ray's unit direction; power is
 * nb_interior's caustics. */
struct nb_rgb nb_texture_through_caustics(const struct nb_texture *tex, nb_vec3 p, int quality,
					  nb_vec3 raw, nb_vec3 dir, double power);

#endif
