/* pnm.c: PPM (P3 ASCII, P6 binary) and PGM (P2, P5) files as POV-Ray 3.7's readers take
 * them (base/image/ppm.cpp, pgm.cpp, read): a maxval below 256 gives one byte a sample in
 * binary files, otherwise two, most significant first; every value is v / maxval; there is
 * no alpha and no gamma information (POV-Ray takes the values as working-space values). */
#include <stdlib.h>
#include <string.h>

#include "io/bytes.h"
#include "io/readers.h"

struct cursor {
	const unsigned char *p, *end;
};

static int is_space(int c)
{
	return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/* The next decimal number, skipping white space and (in the header) # comments; -1 if
 * there is none. */
static long number(struct cursor *c, int comments)
{
	for (;;) {
		while (c->p < c->end && is_space(*c->p))
			c->p++;
		if (!comments || c->p >= c->end || *c->p != '#')
			break;
		while (c->p < c->end && *c->p != '\n')
			c->p++;
	}
	if (c->p >= c->end || *c->p < '0' || *c->p > '9')
		return -1;
	long v = 0;
	while (c->p < c->end && *c->p >= '0' && *c->p <= '9') {
		if (v < 1000000000L)
			v = v * 10 + (*c->p - '0');
		c->p++;
	}
	return v;
}

/* One sample: ASCII, or binary of one or two bytes; -1 when the data ran out. */
static long sample(struct cursor *c, int ascii, int wide)
{
	if (ascii)
		return number(c, 0);
	if (c->end - c->p < (wide ? 2 : 1))
		return -1;
	long v = *c->p++;
	if (wide)
		v = v << 8 | *c->p++;
	return v;
}

static int decode(const unsigned char *d, size_t n, struct nb_image **out, struct nb_error *err,
		  const char *path)
{
	struct cursor c = {d, d + n};
	if (n < 2 || d[0] != 'P' || !strchr("2356", d[1]) || !d[1])
		return nb_error_set(err, NB_ERR_FORMAT, "'%s' is not a PPM or PGM file", path);
	const int grey = d[1] == '2' || d[1] == '5', ascii = d[1] == '2' || d[1] == '3';
	c.p += 2;
	long w = number(&c, 1), h = number(&c, 1), maxval = number(&c, 1);
	if (w <= 0 || h <= 0 || w > 65536 || h > 65536)
		return nb_error_set(err, NB_ERR_FORMAT, "'%s': bad width or height", path);
	if (maxval < 1 || maxval > 65535)
		return nb_error_set(err, NB_ERR_FORMAT, "'%s': unsupported maxval %ld", path, maxval);
	if (!ascii) {
		if (c.p >= c.end || !is_space(*c.p))
			return nb_error_set(err, NB_ERR_FORMAT, "'%s': bad header", path);
		c.p++; /* the one white-space byte before the samples */
	}
	struct nb_image *img = nb_image_new((int)w, (int)h, 0);
	if (!img)
		return nb_error_set(err, NB_ERR_NOMEM, "'%s': no memory for a %ldx%ld image", path,
				    w, h);
	const int wide = maxval > 255;
	const size_t px = (size_t)w * (size_t)h;
	for (size_t i = 0; i < px; i++) {
		float *q = img->rgba + 4 * i;
		for (int k = 0; k < (grey ? 1 : 3); k++) {
			long v = sample(&c, ascii, wide);
			if (v < 0) {
				nb_image_free(img);
				return nb_error_set(err, NB_ERR_FORMAT, "'%s': truncated data", path);
			}
			q[k] = (float)v / (float)maxval;
		}
		if (grey)
			q[1] = q[2] = q[0];
		q[3] = 1.0f;
	}
	img->values = NB_VALUES_WORKING;
	img->bits = wide ? 16 : 8;
	img->has_alpha = 0;
	img->grey = grey;
	*out = img;
	return NB_OK;
}

int nb_image_read_pnm(const char *path, struct nb_image **out, struct nb_error *err)
{
	return nb_bytes_decode_file(path, decode, out, err);
}
