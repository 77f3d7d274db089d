/* tga.c: Targa files as POV-Ray 3.7's reader takes them (base/image/targa.cpp, read):
 * the 18-byte header, an optional colour map of at most 256 entries (only with 8-bit
 * pixels), raw or RLE pixels, rows bottom-up unless bit 5 of the descriptor says top-down
 * (the right-to-left bit is ignored). 15- and 16-bit pixels are 5:5:5 expanded by shifting
 * (31 becomes 248); a 16-bit pixel's top bit is its alpha (0 or 1). One quirk is kept: a
 * run packet that goes past the end of a row goes on writing at the start of the same row,
 * because POV-Ray moves to the next row only at packet starts and in raw packets. */
#include <stdlib.h>
#include <string.h>

#include "io/bytes.h"
#include "io/readers.h"

struct cursor {
	const unsigned char *p, *end;
};

/* One pixel of `bits` bits at c as RGBA over 255; returns 0 when the data ran out. */
static int pixel(struct cursor *c, int bits, unsigned char rgba[4])
{
	int n = (bits + 7) / 8;
	if (c->end - c->p < n)
		return 0;
	const unsigned char *b = c->p;
	c->p += n;
	rgba[3] = 255;
	switch (bits) {
	case 8:
		rgba[0] = rgba[1] = rgba[2] = b[0];
		break;
	case 15:
	case 16:
		rgba[0] = (unsigned char)((b[1] & 0x7c) << 1);
		rgba[1] = (unsigned char)((((b[1] & 0x03) << 3) | ((b[0] & 0xe0) >> 5)) << 3);
		rgba[2] = (unsigned char)((b[0] & 0x1f) << 3);
		if (bits == 16)
			rgba[3] = b[1] & 0x80 ? 255 : 0;
		break;
	default: /* 24, 32: BGR(A) */
		rgba[0] = b[2];
		rgba[1] = b[1];
		rgba[2] = b[0];
		if (bits == 32)
			rgba[3] = b[3];
		break;
	}
	return 1;
}

static void put(float *dst, const unsigned char rgba[4])
{
	for (int k = 0; k < 4; k++)
		dst[k] = (float)rgba[k] / 255.0f;
}

struct tga {
	struct nb_image *img;
	int w, h, bits, top_down, mapped;
	int has_alpha_px; /* 16- and 32-bit pixels */
};

/* Stores one pixel read at c into column x of image row `line`; returns 0 on bad data. */
static int store(struct tga *t, struct cursor *c, int x, int line)
{
	size_t at = (size_t)line * (size_t)t->w + (size_t)x;
	unsigned char rgba[4];
	if (!t->mapped) {
		if (!pixel(c, t->bits, rgba))
			return 0;
		put(t->img->rgba + 4 * at, rgba);
		return 1;
	}
	if (c->p >= c->end || *c->p >= t->img->n_palette)
		return 0;
	t->img->index[at] = *c->p++;
	return 1;
}

/* Copies the stored value at (x0, line0) into (x, line). */
static void copy(struct tga *t, int x0, int line0, int x, int line)
{
	size_t from = (size_t)line0 * (size_t)t->w + (size_t)x0, to = (size_t)line * t->w + x;
	if (t->mapped)
		t->img->index[to] = t->img->index[from];
	else
		memcpy(t->img->rgba + 4 * to, t->img->rgba + 4 * from, 4 * sizeof(float));
}

static int row_of(const struct tga *t, int y)
{
	return t->top_down ? y : t->h - 1 - y;
}

static int read_raw(struct tga *t, struct cursor *c)
{
	for (int y = 0; y < t->h; y++)
		for (int x = 0; x < t->w; x++)
			if (!store(t, c, x, row_of(t, y)))
				return 0;
	return 1;
}

static int read_rle(struct tga *t, struct cursor *c)
{
	int x = 0, y = 0;
	while (y < t->h) {
		int line = row_of(t, y);
		if (c->p >= c->end)
			return 0;
		int head = *c->p++, count = (head & 0x7f) + 1;
		if (head & 0x80) {
			/* a run: one value, repeated along this row only (see the top) */
			int x0 = x, line0 = line;
			if (!store(t, c, x0, line0))
				return 0;
			for (int k = 1; k < count + 1; k++) {
				if (++x == t->w) {
					y++;
					x = 0;
				}
				if (k < count)
					copy(t, x0, line0, x, line);
			}
			continue;
		}
		for (int k = 0; k < count; k++) {
			if (!store(t, c, x, line))
				return 0;
			if (++x == t->w) {
				if (++y == t->h)
					break;
				line = row_of(t, y);
				x = 0;
			}
		}
	}
	return 1;
}

/* The colour map's entries as RGBA palette values over 255. */
static int read_map(struct nb_image *img, struct cursor *c, int n, int bits)
{
	if (bits != 8 && bits != 15 && bits != 16 && bits != 24 && bits != 32)
		return 0;
	if (!(img->palette = malloc((size_t)n * 4 * sizeof *img->palette)))
		return -1;
	img->n_palette = n;
	for (int i = 0; i < n; i++) {
		unsigned char rgba[4];
		if (!pixel(c, bits, rgba))
			return 0;
		put(img->palette + 4 * i, rgba);
	}
	img->has_alpha = bits == 16 || bits == 32;
	return 1;
}

static int decode(const unsigned char *d, size_t n, struct nb_image **out, struct nb_error *err,
		  const char *path)
{
	if (n < 18)
		return nb_error_set(err, NB_ERR_FORMAT, "'%s': cannot read the targa header", path);
	int type = d[2], map_len = d[5] | d[6] << 8, map_bits = d[7];
	struct tga t = {NULL, d[12] | d[13] << 8, d[14] | d[15] << 8, d[16], (d[17] & 0x20) != 0,
			map_len > 0, d[16] == 16 || d[16] == 32};
	if (type < 1 || type > 11 || (type > 3 && type < 9))
		return nb_error_set(err, NB_ERR_FORMAT, "'%s': unsupported targa type %d", path, type);
	if (t.bits != 8 && t.bits != 15 && t.bits != 16 && t.bits != 24 && t.bits != 32)
		return nb_error_set(err, NB_ERR_FORMAT, "'%s': unsupported targa pixel size %d", path,
				    t.bits);
	if (map_len > 256 || (t.mapped && t.bits != 8))
		return nb_error_set(err, NB_ERR_FORMAT, "'%s': unsupported targa colour map", path);
	if (!(t.img = nb_image_new(t.w, t.h, 0)))
		return nb_error_set(err, NB_ERR_NOMEM, "'%s': no memory for a %dx%d image", path,
				    t.w, t.h);
	struct cursor c = {d + 18 + d[0], d + n};
	int ok = c.p <= c.end;
	t.img->has_alpha = t.bits == 16 || t.bits == 32;
	/* Pixels a file leaves unwritten (see the run quirk above) stay 0, opaque unless the
	 * pixels carry alpha, as in POV-Ray's RGB container. */
	for (size_t i = 0; !t.has_alpha_px && i < (size_t)t.w * (size_t)t.h; i++)
		t.img->rgba[4 * i + 3] = 1.0f;
	if (ok && t.mapped) {
		ok = read_map(t.img, &c, map_len, map_bits);
		if (ok > 0 && !(t.img->index = calloc((size_t)t.w * (size_t)t.h, 1)))
			ok = -1;
	}
	if (ok > 0)
		ok = type >= 9 ? read_rle(&t, &c) : read_raw(&t, &c);
	if (ok <= 0) {
		nb_image_free(t.img);
		if (ok < 0)
			return nb_error_set(err, NB_ERR_NOMEM, "out of memory reading '%s'", path);
		return nb_error_set(err, NB_ERR_FORMAT, "'%s': bad or truncated targa data", path);
	}
	if (t.mapped) {
		size_t px = (size_t)t.w * (size_t)t.h;
		for (size_t i = 0; i < px; i++)
			memcpy(t.img->rgba + 4 * i, t.img->palette + 4 * t.img->index[i],
			       4 * sizeof(float));
	}
	t.img->values = NB_VALUES_SRGB;
	t.img->bits = 8;
	*out = t.img;
	return NB_OK;
}

int nb_image_read_tga(const char *path, struct nb_image **out, struct nb_error *err)
{
	return nb_bytes_decode_file(path, decode, out, err);
}
