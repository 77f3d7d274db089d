/* pigment.c: pigment evaluation (solid colours and the checker pattern). */
#include "render/pigment.h"

#include <math.h>

#include "math/transform.h"

/* POV-Ray nudges checker coordinates by this much so that points computed on a block's
 * face (x = 1 - 1e-16, say) land in the block the face belongs to. Measured: -1.1e-10 falls
 * in the lower block, -0.9e-10 in the upper one. */
#define CHECKER_NUDGE 1.0e-10

int nb_pigment_checker(nb_vec3 p)
{
	double sum = floor(p.x + CHECKER_NUDGE) + floor(p.y + CHECKER_NUDGE) +
		     floor(p.z + CHECKER_NUDGE);
	/* The sum is an integer-valued double; its parity is what matters, so take the
	 * remainder in floating point to avoid overflowing an int far from the origin. */
	return fabs(fmod(sum, 2.0)) == 1.0;
}

static struct nb_color eval_at(const struct nb_pigment *pg, nb_vec3 world)
{
	nb_vec3 p = pg->trans ? nb_transform_inv_point(pg->trans, world) : world;
	switch (pg->kind) {
	case NB_PIGMENT_CHECKER: {
		const struct nb_pigment *sub = pg->sub[nb_pigment_checker(p)];
		if (sub)
			return eval_at(sub, world);
		return (struct nb_color){0, 0, 0, 0, 0};
	}
	case NB_PIGMENT_SOLID:
	default:
		return pg->color;
	}
}

struct nb_color nb_pigment_eval(const struct nb_pigment *pg, nb_vec3 p)
{
	if (!pg)
		return (struct nb_color){0, 0, 0, 0, 0};
	return eval_at(pg, p);
}

struct nb_rgb nb_texture_through(const struct nb_scene *scene, const struct nb_object *obj,
				 nb_vec3 p)
{
	struct nb_rgb through = nb_rgb_make(1, 1, 1);
	const struct nb_texture *tex = obj->texture ? obj->texture : scene->default_texture;
	for (const struct nb_texture *layer = tex; layer; layer = layer->next) {
		struct nb_color c = nb_pigment_eval(layer->pigment, p);
		through.r *= c.r * c.f + c.t;
		through.g *= c.g * c.f + c.t;
		through.b *= c.b * c.f + c.t;
	}
	return through;
}
