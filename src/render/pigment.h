/* pigment.h (private to src/render/): pigments, normals and textures at a surface point, as
 * POV-Ray 3.7 evaluates them (Compute_Pigment, Perturb_Normal, ComputeOneTextureColour).
 *
 * Evaluation points. A pattern pigment, normal or texture first moves the point through its
 * own warp chain (nb_pattern_warp); the entries of its map (pigment_map, normal_map,
 * texture_map, block lists, average) are then evaluated at that warped point, not at the
 * world point, exactly as POV-Ray does: a parent's transforms and turbulence therefore reach
 * its entries without being copied into them (`pigment { gradient y pigment_map {[0 checker
 * ...]} scale 2 }` has checker squares of size 2 in POV-Ray, measured). The parser must not
 * push a parent's warps into its map entries.
 *
 * Everything here is thread-safe, reads the scene only and allocates nothing.
 */
#ifndef NB_RENDER_PIGMENT_H
#define NB_RENDER_PIGMENT_H

#include "scene/scene.h"

/* ---- pigment.c ---- */

/* Colour (with filter and transmit) of `pg` at world point p (NULL: black). */
struct nb_color nb_pigment_eval(const struct nb_pigment *pg, nb_vec3 p);
/* POV-Ray uses a pigment's quick_color in its place at render quality +Q5 and below
 * (measured: +Q6 and up ignore it). */
#define NB_QUICK_COLOR_QUALITY 5
/* nb_pigment_eval at render quality `quality` (+Qn): quick colours below +Q6. */
struct nb_color nb_pigment_eval_quality(const struct nb_pigment *pg, nb_vec3 p, int quality);

/* POV-Ray's blend-map search for `value` in `map` (n >= 1): the two entries around it and
 * their weights (w_prev + w_cur = 1). Below the first entry both are the first, at or above
 * the last both are the last (then w_prev = 0, w_cur = 1). Lists (is_list) select entry
 * clamp(floor(value)) without blending. */
void nb_map_search(const struct nb_map *map, double value, int *prev, int *cur, double *w_prev,
		   double *w_cur);

/* The colour map POV-Ray uses for a pattern pigment without one (MEDIA.md 4.2, measured
 * with povray): a grey ramp for most patterns, coloured maps for bozo, wood, marble, agate,
 * radial and mandel, block colours for checker, brick and hexagon. Never NULL. */
const struct nb_map *nb_pigment_default_map(enum nb_pattern_kind kind);

/* What the texture of `obj` (the scene's default texture when it has none) lets through at
 * world point p (shadow rays, POV-Ray's ComputeShadowColour): over the layers of each plain
 * texture the product of rgb*filter + transmit, patterned textures blended by weight. */
struct nb_rgb nb_texture_through(const struct nb_scene *scene, const struct nb_object *obj,
				 nb_vec3 p, int quality);

/* POV-Ray's checker value at a pattern-space point: 0 or 1 (1 selects the second block). */
int nb_pigment_checker(nb_vec3 p);

/* ---- image_map.c ---- */

/* Colour of image map `im` at pattern-space point q (after the pigment's warps): POV-Ray's
 * planar (the unit square x, y in [0,1], y up), spherical, cylindrical and torus mappings,
 * `once`, interpolate 2 (bilinear) and 4 (normalised distance), `filter all`, `transmit
 * all`, alpha as transmit. Returns 0 where `once` leaves the point off the image; *out is
 * then clear (transmit 1), as POV-Ray returns it. The picture holds the file's values as
 * nb_image_read_png gives them (straight alpha, not gamma-decoded): they are decoded to
 * linear here, by the sRGB curve or the image map's `gamma`, for a linear working space. */
int nb_image_map_eval(const struct nb_image_map *im, nb_vec3 q, struct nb_color *out);

/* The two steps of nb_image_map_eval, for bump maps: the pixel coordinates of q (x across,
 * y down from the top row, both wrapped onto the image; returns 0 off a `once` image), and
 * the decoded colour there with the map's interpolation. */
int nb_image_map_locate(const struct nb_image_map *im, nb_vec3 q, double *x, double *y);
struct nb_color nb_image_map_sample(const struct nb_image_map *im, double x, double y);

/* ---- normal.c ---- */

/* The shading normal `n` (unit, world space) perturbed by `nm` at world point p (POV-Ray's
 * Perturb_Normal, its Warp_Normal/UnWarp_Normal included): bumps, dents, ripples, waves,
 * wrinkles and quilted with their own formulas, every other pattern by the slope of its
 * value sampled around p at `accuracy` (through slope_map), normal_map entries blended,
 * average, bump_map (the slope of the image's greyscale between neighbouring pixels). Returns a unit vector unless `no_bump_scale` asks for the raw one. NULL nm: n. */
nb_vec3 nb_normal_perturb(const struct nb_normal *nm, nb_vec3 n, nb_vec3 p);

/* Normal `n` carried into the pattern space of `pat` (the transposed linear part of its
 * transform warps, POV-Ray's Warp_Normal) and back (UnWarp_Normal); both normalise unless
 * `raw`. */
nb_vec3 nb_normal_warp(const struct nb_pattern *pat, nb_vec3 n, int raw);
nb_vec3 nb_normal_unwarp(const struct nb_pattern *pat, nb_vec3 n, int raw);

/* ---- texture.c ---- */

/* The most textures a patterned texture resolves to at one point, and the deepest nesting of
 * patterned textures followed; beyond these, entries are dropped (their weight is lost). */
#define NB_TEXTURE_MAX_LEAVES 16
#define NB_TEXTURE_MAX_DEPTH 8

/* One plain texture (a chain of layers) that a patterned texture selects at a point: its
 * weight, the point its layers are evaluated at (the parents' warped point) and the
 * patterned parents whose transforms the normals pass through (outermost first). */
struct nb_texture_leaf {
	double weight;
	const struct nb_texture *tex;
	nb_vec3 p;
	const struct nb_pattern *parents[NB_TEXTURE_MAX_DEPTH];
	int n_parents;
};

/* Resolves `tex` at world point p into at most `max` weighted plain textures (texture_map,
 * block lists and average blended as POV-Ray's ComputeOneTextureColour does; a plain
 * texture gives itself with weight 1). Returns the number of leaves written. */
int nb_texture_leaves(const struct nb_texture *tex, nb_vec3 p, struct nb_texture_leaf *out,
		      int max);

/* The shading normal of one layer of a leaf: `n` through the parents' warps, perturbed by
 * the layer's normal at the leaf's point, and back (ComputeLightedTexture's layNormal). */
nb_vec3 nb_texture_layer_normal(const struct nb_texture_leaf *leaf,
				const struct nb_texture *layer, nb_vec3 n);

#endif
