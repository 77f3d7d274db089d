/* material_map.c: the texture number a material_map's picture gives a point
 * (docs/povray-behaviour.md, "material_map"). */
#include "texture/material_map.h"

/* Pixel i of n along one axis, wrapped (or clamped for `once`). */
static int pixel(double v, int n, int once)
{
	int i = (int)v;
	if (once)
		return i < 0 ? 0 : i >= n ? n - 1 : i;
	i %= n;
	return i < 0 ? i + n : i;
}

double nb_material_map_value(const void *data, nb_vec3 q)
{
	const struct nb_material_map *mm = data;
	const struct nb_image *img = mm->map.image;
	double x, y;
	int number = 0;
	if (img && nb_image_map_locate(&mm->map, q, &x, &y)) {
		size_t k = (size_t)pixel(y, img->height, mm->map.once) * (size_t)img->width +
			   (size_t)pixel(x, img->width, mm->map.once);
		if (img->index)
			number = img->index[k];
		else
			number = (int)(img->rgba[4 * k] * 255.0f);
	}
	if (number > mm->n)
		number %= mm->n;
	return number < mm->n ? (double)number : (double)(mm->n - 1);
}
