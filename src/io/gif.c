/* gif.c: the palette indices of a GIF file's first image (LZW decoded), for POV-Ray's
 * `pot` height fields (a GIF whose right half holds the low bytes of 16-bit heights).
 * Interlaced images are refused, as POV-Ray refuses them; the palette is not kept. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/gif.h"

/* The bytes of the image's data sub-blocks, read as one stream of LZW codes. */
struct bits {
	const unsigned char *p;
	size_t n, pos;   /* bytes and the byte read next */
	unsigned acc;    /* bits not yet used, lowest first */
	int have;
};

static int next_code(struct bits *b, int size)
{
	while (b->have < size) {
		if (b->pos >= b->n)
			return -1;
		b->acc |= (unsigned)b->p[b->pos++] << b->have;
		b->have += 8;
	}
	int code = (int)(b->acc & ((1u << size) - 1u));
	b->acc >>= size;
	b->have -= size;
	return code;
}

/* LZW-decodes `data` into out[0..count); returns 0, or -1 for a corrupt stream. Codes
 * past the end of the stream leave the rest of the picture 0. */
static int lzw(const unsigned char *data, size_t n, int min_size, unsigned char *out, size_t count)
{
	enum { MAX_CODES = 4096 };
	static const int none = -1;
	short prefix[MAX_CODES];
	unsigned char suffix[MAX_CODES], stack[MAX_CODES + 1];
	struct bits b = {data, n, 0, 0, 0};
	int clear = 1 << min_size, end = clear + 1, size = min_size + 1, next = clear + 2;
	int prev = none;
	unsigned char first = 0;
	size_t at = 0;
	for (int i = 0; i < clear; i++) {
		prefix[i] = -1;
		suffix[i] = (unsigned char)i;
	}
	while (at < count) {
		int code = next_code(&b, size);
		if (code < 0 || code == end)
			break;
		if (code == clear) {
			size = min_size + 1;
			next = clear + 2;
			prev = none;
			continue;
		}
		int sp = 0, c = code;
		if (c > next || (c == next && prev == none))
			return -1;
		if (c == next) { /* the code being defined: prev's string and its first byte */
			stack[sp++] = first;
			c = prev;
		}
		while (c >= clear) {
			if (sp >= MAX_CODES)
				return -1;
			stack[sp++] = suffix[c];
			c = prefix[c];
		}
		stack[sp++] = (unsigned char)c;
		first = (unsigned char)c;
		while (sp > 0 && at < count)
			out[at++] = stack[--sp];
		if (prev != none && next < MAX_CODES) {
			prefix[next] = (short)prev;
			suffix[next] = first;
			next++;
			if (next == (1 << size) && size < 12)
				size++;
		}
		prev = code;
	}
	return 0;
}

static int skip_blocks(FILE *fp)
{
	int len;
	while ((len = fgetc(fp)) > 0)
		if (fseek(fp, len, SEEK_CUR) != 0)
			return -1;
	return len == 0 ? 0 : -1;
}

int nb_gif_read_indices(const char *path, int *w, int *h, unsigned char **indices,
			struct nb_error *err)
{
	unsigned char hdr[13], desc[9];
	unsigned char *data = NULL, *out = NULL;
	size_t n = 0, cap = 0;
	*indices = NULL;
	FILE *fp = fopen(path, "rb");
	if (!fp)
		return nb_error_set(err, NB_ERR_IO, "cannot open '%s': %s", path, strerror(errno));
	if (fread(hdr, 1, 13, fp) != 13 || memcmp(hdr, "GIF", 3) != 0)
		goto bad;
	if ((hdr[10] & 0x80) && fseek(fp, 3L << ((hdr[10] & 7) + 1), SEEK_CUR) != 0)
		goto bad;
	for (;;) {
		int c = fgetc(fp);
		if (c == 0x21) { /* an extension: its label, then sub-blocks */
			if (fgetc(fp) == EOF || skip_blocks(fp) != 0)
				goto bad;
			continue;
		}
		if (c != 0x2c)
			goto bad; /* the trailer or garbage before any image */
		break;
	}
	if (fread(desc, 1, 9, fp) != 9)
		goto bad;
	*w = desc[4] | desc[5] << 8;
	*h = desc[6] | desc[7] << 8;
	if (desc[8] & 0x40) {
		fclose(fp);
		return nb_error_set(err, NB_ERR_FORMAT, "interlaced GIF '%s' is not supported", path);
	}
	if ((desc[8] & 0x80) && fseek(fp, 3L << ((desc[8] & 7) + 1), SEEK_CUR) != 0)
		goto bad;
	int min_size = fgetc(fp), len;
	if (min_size < 2 || min_size > 8 || *w <= 0 || *h <= 0)
		goto bad;
	while ((len = fgetc(fp)) > 0) {
		if (n + (size_t)len > cap) {
			cap = 2 * (n + (size_t)len);
			unsigned char *d = realloc(data, cap);
			if (!d)
				goto nomem;
			data = d;
		}
		if (fread(data + n, 1, (size_t)len, fp) != (size_t)len)
			goto bad;
		n += (size_t)len;
	}
	fclose(fp);
	fp = NULL;
	if (!(out = calloc((size_t)*w * (size_t)*h, 1)))
		goto nomem;
	if (lzw(data, n, min_size, out, (size_t)*w * (size_t)*h) != 0)
		goto bad;
	free(data);
	*indices = out;
	return NB_OK;
nomem:
	if (fp)
		fclose(fp);
	free(data);
	return nb_error_set(err, NB_ERR_NOMEM, "out of memory reading '%s'", path);
bad:
	if (fp)
		fclose(fp);
	free(data);
	free(out);
	return nb_error_set(err, NB_ERR_FORMAT, "cannot read GIF '%s'", path);
}
