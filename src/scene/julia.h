/* julia.h (private to src/scene): the iteration rules of julia_fractal (julia_math.c) that
 * the ray search (julia.c) and the tests use.
 *
 * A point (x, y, z) of the object's space becomes the 4-D value (x, y, z, w) with w on the
 * slice plane, then z -> f(z) + c is iterated in the object's algebra. The orbit is kept in
 * a caller-owned stack of o->u.julia.iterations + 1 values per component, which the normal
 * reads afterwards: as in POV-Ray, entries past an escape keep what an earlier iteration
 * left there.
 */
#ifndef NB_JULIA_H
#define NB_JULIA_H

#include "scene/scene.h"

struct nb_julia_stack {
	double *x, *y, *z, *w; /* iterations + 1 values each */
	/* the function iteration's f(z) of entries 0 .. nf - 1, kept for the step estimate's
	 * normal (which would compute them again); NULL when not kept */
	double *fx, *fy, *fz, *fw;
	int nf;
};

/* POV-Ray's root tolerance of the ray search (fractal.cpp) and the separate one of the
 * hypercomplex step estimate (hcmplx.cpp). */
#define NB_JULIA_TOLERANCE 1e-7
#define NB_JULIA_HC_TOLERANCE 1e-8

/* Whether the orbit of local point p stays bounded (the point is in the set). */
int nb_julia_iterate(const struct nb_object *o, nb_vec3 p, struct nb_julia_stack *s);
/* The same test, also giving *dist, the step the search may take from p along the unit
 * local direction d (the precision when p is inside or no estimate applies). */
int nb_julia_d_iterate(const struct nb_object *o, nb_vec3 p, nb_vec3 d, double *dist,
		       struct nb_julia_stack *s);
/* The (unnormalised) local normal from the orbit of the last nb_julia_iterate. */
nb_vec3 nb_julia_orbit_normal(const struct nb_object *o, const struct nb_julia_stack *s);

/* Whether o iterates a function, whose values the stack's f arrays then keep. */
int nb_julia_keeps_f(const struct nb_object *o);

/* Sets exit_value and radius2 from the algebra and the parameter, as POV-Ray's
 * Compute_BBox does. */
void nb_julia_setup(struct nb_object *o);

#endif
