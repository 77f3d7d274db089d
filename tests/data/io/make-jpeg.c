/* make-jpeg.c: writes tests/pov/fmt_rgb.jpg and fmt_grey.jpg (16x16, the pattern of
 * make-formats.py) with libjpeg at quality 90. Not built by make; run from the top folder:
 * cc tests/data/io/make-jpeg.c -ljpeg -o /tmp/make-jpeg && /tmp/make-jpeg */
#include <stdio.h>
#include <jpeglib.h>

static void write_jpeg(const char *path, int grey)
{
	struct jpeg_compress_struct c;
	struct jpeg_error_mgr e;
	unsigned char row[16 * 3];
	FILE *fp = fopen(path, "wb");
	if (!fp)
		return;
	c.err = jpeg_std_error(&e);
	jpeg_create_compress(&c);
	jpeg_stdio_dest(&c, fp);
	c.image_width = c.image_height = 16;
	c.input_components = grey ? 1 : 3;
	c.in_color_space = grey ? JCS_GRAYSCALE : JCS_RGB;
	jpeg_set_defaults(&c);
	jpeg_set_quality(&c, 90, TRUE);
	jpeg_start_compress(&c, TRUE);
	for (int y = 0; y < 16; y++) {
		for (int x = 0; x < 16; x++) {
			if (grey) {
				row[x] = (unsigned char)((x * 16 + y * 3) % 256);
				continue;
			}
			row[3 * x] = (unsigned char)(16 * x + y);
			row[3 * x + 1] = (unsigned char)(255 - (16 * y + x));
			row[3 * x + 2] = (unsigned char)((x * y * 7 + 40) % 256);
		}
		JSAMPROW r = row;
		jpeg_write_scanlines(&c, &r, 1);
	}
	jpeg_finish_compress(&c);
	jpeg_destroy_compress(&c);
	fclose(fp);
}

int main(void)
{
	write_jpeg("tests/pov/fmt_rgb.jpg", 0);
	write_jpeg("tests/pov/fmt_grey.jpg", 1);
	return 0;
}
