/* pattern_source.c: pigment_pattern and image_pattern values (POV-Ray 3.7's
 * PigmentPattern::EvaluateRaw and imageutil.cpp's image_pattern, see pattern_source.h). */
#include "texture/pattern_source.h"

static double grey(struct nb_color c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }

double nb_pigment_pattern_value(const void *data, nb_vec3 q)
{
	const struct nb_pigment *pg = data;
	struct nb_color c;
	if (!pg)
		return 0.0;
	if (pg->kind == NB_PIGMENT_IMAGE) {
		/* A picture that does not cover the point gives no colour, hence 0. */
		if (!pg->image || !nb_image_map_eval(pg->image, nb_pattern_warp(&pg->pattern, q), &c))
			return 0.0;
	} else {
		c = nb_pigment_eval(pg, q);
	}
	return grey(c);
}

double nb_image_pattern_value(const void *data, nb_vec3 q)
{
	const struct nb_image_pattern *ip = data;
	const struct nb_image_map *im = &ip->map;
	const struct nb_image *img = im->image;
	double x, y, v;
	if (!img || !nb_image_map_locate(im, q, &x, &y))
		return 0.0;
	struct nb_color c = nb_image_map_sample(im, x, y);
	if (ip->use == NB_IMAGE_USE_ALPHA)
		v = img->has_alpha ? c.t : c.r;
	else
		v = grey(c);
	return v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
}
