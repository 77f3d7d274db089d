/* hdr.c: Radiance RGBE (.hdr, .pic) files as POV-Ray 3.7's reader takes them
 * (base/image/hdr.cpp, read): header lines up to the first line starting with '-' or '+',
 * which gives the height and then the width (its axis letters are not looked at, so the
 * first scanline is always the top row); scanlines are flat, old-style run-length (1, 1, 1,
 * count) or new-style (2, 2, width, then four channels each of runs and literals). A
 * pixel (r, g, b, e) is (m + 0.5) * 2^(e - 136) for each mantissa m, even for e = 0. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/bytes.h"
#include "io/readers.h"

struct cursor {
	const unsigned char *p, *end;
};

/* Flat or old-style run-length pixels, from s for `width` pixels; 0 if data ran out. */
static int old_line(struct cursor *c, unsigned char *s, int width)
{
	int shift = 0;
	unsigned char *start = s;
	while (width > 0) {
		if (c->end - c->p < 4)
			return 0;
		memcpy(s, c->p, 4);
		c->p += 4;
		if (s[0] == 1 && s[1] == 1 && s[2] == 1) {
			if (s == start)
				return 0;
			for (long i = (long)s[3] << shift; i > 0 && width > 0; i--) {
				memcpy(s, s - 4, 4);
				s += 4;
				width--;
			}
			shift += 8;
		} else {
			s += 4;
			width--;
			shift = 0;
		}
	}
	return 1;
}

/* A new-style run-length scanline after its 4-byte start; 0 on bad data. */
static int new_line(struct cursor *c, unsigned char *s, int width)
{
	for (int ch = 0; ch < 4; ch++) {
		for (int j = 0; j < width;) {
			if (c->p >= c->end)
				return 0;
			int b = *c->p++;
			if (b > 128) {
				b &= 127;
				if (c->p >= c->end || j + b > width)
					return 0;
				for (unsigned char v = *c->p++; b-- > 0;)
					s[4 * j++ + ch] = v;
			} else {
				if (c->end - c->p < b || j + b > width || b == 0)
					return 0;
				while (b-- > 0)
					s[4 * j++ + ch] = *c->p++;
			}
		}
	}
	return 1;
}

static int scanline(struct cursor *c, unsigned char *s, int width)
{
	if (width < 8 || width > 0x7fff || c->end - c->p < 4 || c->p[0] != 2)
		return old_line(c, s, width);
	if (c->p[1] != 2 || (c->p[2] & 128)) {
		/* a flat pixel that happens to start with 2 */
		return old_line(c, s, width);
	}
	if ((c->p[2] << 8 | c->p[3]) != width)
		return 0;
	c->p += 4;
	return new_line(c, s, width);
}

/* Skips the header lines; returns the resolution line's start, or NULL. */
static const unsigned char *resolution(struct cursor *c)
{
	while (c->p < c->end) {
		const unsigned char *line = c->p;
		while (c->p < c->end && *c->p != '\n')
			c->p++;
		if (c->p < c->end)
			c->p++;
		if (*line == '-' || *line == '+')
			return line;
	}
	return NULL;
}

static int decode(const unsigned char *d, size_t n, struct nb_image **out, struct nb_error *err,
		  const char *path)
{
	struct cursor c = {d, d + n};
	const unsigned char *res = resolution(&c);
	char a1[3], a2[3];
	unsigned w = 0, h = 0;
	if (!res || sscanf((const char *)res, "%2[+-XY] %u %2[+-XY] %u", a1, &h, a2, &w) != 4 ||
	    w < 1 || h < 1 || w > 65536 || h > 65536)
		return nb_error_set(err, NB_ERR_FORMAT, "'%s': bad HDR file header", path);
	struct nb_image *img = nb_image_new((int)w, (int)h, 0);
	unsigned char *s = malloc(4 * (size_t)w);
	if (!img || !s) {
		nb_image_free(img);
		free(s);
		return nb_error_set(err, NB_ERR_NOMEM, "'%s': no memory for a %ux%u image", path, w,
				    h);
	}
	for (unsigned y = 0; y < h; y++) {
		if (!scanline(&c, s, (int)w)) {
			nb_image_free(img);
			free(s);
			return nb_error_set(err, NB_ERR_FORMAT, "'%s': bad or truncated HDR data",
					    path);
		}
		float *q = img->rgba + 4 * (size_t)y * w;
		for (unsigned x = 0; x < w; x++, q += 4) {
			const unsigned char *e = s + 4 * x;
			double scale = ldexp(1.0, (int)e[3] - (128 + 8));
			for (int k = 0; k < 3; k++)
				q[k] = (float)(((double)e[k] + 0.5) * scale);
			q[3] = 1.0f;
		}
	}
	free(s);
	img->values = NB_VALUES_LINEAR;
	img->bits = 32;
	img->has_alpha = 0;
	*out = img;
	return NB_OK;
}

int nb_image_read_hdr(const char *path, struct nb_image **out, struct nb_error *err)
{
	return nb_bytes_decode_file(path, decode, out, err);
}
