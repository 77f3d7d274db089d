/* levoy_probe: the mean linear luminance of a PNG over three zones around its centre,
 * for test_levoy_render.sh: `levoy_probe FILE RING` prints "centre ring outside": the disc
 * of radius 6 pixels, the annulus |r - RING| <= 1.5 and r in [40, 55] pixels. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "nimbus/image.h"

int main(int argc, char **argv)
{
	struct nb_image *img;
	struct nb_error err;
	double sum[3] = {0, 0, 0};
	int n[3] = {0, 0, 0};
	if (argc != 3) {
		fprintf(stderr, "usage: levoy_probe FILE.png RING\n");
		return 2;
	}
	nb_error_clear(&err);
	if (nb_image_read_png(argv[1], &img, &err)) {
		fprintf(stderr, "levoy_probe: %s\n", err.message);
		return 1;
	}
	nb_image_linearize(img);
	const double ring = atof(argv[2]), cx = img->width / 2.0, cy = img->height / 2.0;
	for (int j = 0; j < img->height; j++) {
		for (int i = 0; i < img->width; i++) {
			const float *c = img->rgba + 4 * ((size_t)j * (size_t)img->width + (size_t)i);
			double r = hypot(i + 0.5 - cx, j + 0.5 - cy);
			double lum = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
			int zone = r <= 6 ? 0 : fabs(r - ring) <= 1.5 ? 1 : r >= 40 && r <= 55 ? 2 : -1;
			if (zone >= 0) {
				sum[zone] += lum;
				n[zone]++;
			}
		}
	}
	printf("%.6f %.6f %.6f\n", sum[0] / n[0], sum[1] / n[1], sum[2] / n[2]);
	nb_image_free(img);
	return 0;
}
