/* pattern_surface.h: the patterns that need more than a point - POV-Ray 3.7's slope and aoi
 * (the surface normal and the ray at an intersection), and the facets normal - and the
 * intersection record that carries what they read (docs/povray-behaviour.md, "Surface
 * patterns").
 *
 * A pattern is evaluated either at a bare point (media densities, pattern functions, the
 * sky) or at a surface hit. At a bare point slope and aoi are 0, as POV-Ray's are without an
 * intersection. Surface shading passes a struct nb_pattern_surface down to the pigments,
 * normals and textures it evaluates; everything here is thread-safe and allocation-free.
 */
#ifndef NB_PATTERN_PATTERN_SURFACE_H
#define NB_PATTERN_PATTERN_SURFACE_H

#include "pattern/pattern.h"

/* What a surface pattern knows of the intersection (POV-Ray's Intersection and Ray).
 * `normal` is the unperturbed normal turned to face the ray (POV-Ray's PNormal; unit),
 * `dir` the ray direction (unit), `point` the world hit point. `uv` gives the object's
 * uv coordinates of the hit (uv_mapping inside a pigment); it may be NULL (then (x, y) of
 * the point), `hit` is what it is called with. */
struct nb_pattern_surface {
	nb_vec3 point, normal, dir;
	void (*uv)(const void *hit, double uv[2]);
	const void *hit;
};

/* The raw value of `pat` at pattern-space point q (already warped) on the surface `s`:
 * slope and aoi from s (0 when s is NULL), every other kind nb_pattern_raw(pat, q). */
double nb_pattern_raw_surface(const struct nb_pattern *pat, nb_vec3 q,
			      const struct nb_pattern_surface *s);

/* The uv point (u, v, 0) of the hit (POV-Ray's UVCoord); (x, y, 0) of p when s has no uv. */
nb_vec3 nb_pattern_surface_uv(const struct nb_pattern_surface *s, nb_vec3 p);

/* Fills the slope fields of `pat` (kind NB_PAT_SLOPE) from the vectors as written:
 * `dir` and `alt` (zero vector: no altitude), the ranges [slope_lo, slope_hi] and
 * [alt_lo, alt_hi] (0, 0: none; an empty range lo == hi != 0 is dropped as POV-Ray drops
 * it with a warning: *empty_slope / *empty_alt say so). NB_ERR_INVALID when both vectors
 * are zero. */
int nb_pattern_slope_setup(struct nb_pattern *pat, nb_vec3 dir, double slope_lo, double slope_hi,
			   nb_vec3 alt, double alt_lo, double alt_hi, int point_at,
			   int *empty_slope, int *empty_alt);

/* POV-Ray's facets normal: the unit normal n at pattern-space point q, replaced by the
 * nearest of the random points of the cells around n (or around q when `coords` is set,
 * then bent by that point's noise gradient). Returns the new normal, not normalised. */
nb_vec3 nb_pattern_facets(const struct nb_pattern *pat, nb_vec3 q, nb_vec3 n);

#endif
