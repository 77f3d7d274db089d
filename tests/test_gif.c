/* test_gif: nb_gif_read_indices (src/io/gif.c) on GIFs this test writes with giflib's
 * encoder: the first image's palette indices, row 0 at the top; interlaced images, files
 * that are not GIF and missing files are refused with the right status. */
#include <gif_lib.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/gif.h"
#include "tap.h"

enum { W = 7, H = 5 };

/* Writes a W x H GIF with 16 palette entries whose pixel (x, y) has index (3x + 5y) % 16. */
static int write_gif(const char *path, int interlace)
{
	int code = 0;
	GifFileType *gif = EGifOpenFileName(path, 0, &code);
	if (!gif)
		return 0;
	GifColorType colours[16];
	for (int i = 0; i < 16; i++)
		colours[i] = (GifColorType){(GifByteType)(i * 16), (GifByteType)(255 - i * 16), 7};
	ColorMapObject *map = GifMakeMapObject(16, colours);
	int ok = map && EGifPutScreenDesc(gif, W, H, 4, 0, map) == GIF_OK &&
		 EGifPutImageDesc(gif, 0, 0, W, H, interlace, NULL) == GIF_OK;
	for (int y = 0; ok && y < H; y++) {
		GifPixelType row[W];
		for (int x = 0; x < W; x++)
			row[x] = (GifPixelType)((3 * x + 5 * y) % 16);
		ok = EGifPutLine(gif, row, W) == GIF_OK;
	}
	GifFreeMapObject(map);
	return EGifCloseFile(gif, &code) == GIF_OK && ok;
}

int main(void)
{
	char dir[] = "/tmp/test_gif.XXXXXX", path[64], bad[64];
	if (!mkdtemp(dir))
		return 1;
	snprintf(path, sizeof path, "%s/a.gif", dir);
	snprintf(bad, sizeof bad, "%s/b.gif", dir);
	struct nb_error err;
	unsigned char *idx = NULL;
	int w = 0, h = 0;

	tap_ok(write_gif(path, 0), "wrote a %dx%d GIF with giflib", W, H);
	memset(&err, 0, sizeof err);
	int st = nb_gif_read_indices(path, &w, &h, &idx, &err);
	tap_ok(st == NB_OK && w == W && h == H, "read back %dx%d (%s)", w, h, err.message);
	int wrong = 0;
	for (int y = 0; idx && y < H; y++)
		for (int x = 0; x < W; x++)
			wrong += idx[y * W + x] != (3 * x + 5 * y) % 16;
	tap_ok(idx && wrong == 0, "every index as written, row 0 the top (%d wrong)", wrong);
	free(idx);
	idx = NULL;

	tap_ok(write_gif(path, 1), "wrote an interlaced GIF");
	st = nb_gif_read_indices(path, &w, &h, &idx, &err);
	tap_ok(st == NB_ERR_FORMAT && !idx, "interlaced: NB_ERR_FORMAT (%s)", err.message);

	FILE *fp = fopen(bad, "wb");
	if (fp) {
		fputs("GIF89a but then nothing useful", fp);
		fclose(fp);
	}
	st = nb_gif_read_indices(bad, &w, &h, &idx, &err);
	tap_ok(st == NB_ERR_FORMAT && !idx, "corrupt: NB_ERR_FORMAT (%s)", err.message);
	snprintf(bad, sizeof bad, "%s/none.gif", dir);
	st = nb_gif_read_indices(bad, &w, &h, &idx, &err);
	tap_ok(st == NB_ERR_IO && !idx, "missing: NB_ERR_IO (%s)", err.message);

	snprintf(bad, sizeof bad, "%s/b.gif", dir);
	unlink(path);
	unlink(bad);
	rmdir(dir);
	return tap_done();
}
