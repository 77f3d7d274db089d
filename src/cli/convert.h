/* convert.h (internal to src/cli/): the convert command.
 *
 *   nimbus convert IN OUT [--grid NAME] [--volume N] [--range LO:HI] [--bits 8|16|32]
 *                  [--resample NX,NY,NZ] [--interpolate N]
 *                  [--raw-size NX,NY,NZ] [--raw-type uint8|uint16|int16|float32]
 *                  [--big-endian]
 *
 * IN and OUT are OpenVDB (.vdb), NIfTI (.nii, .nii.gz), raw (.raw) or POV-Ray df3 (.df3)
 * files, told apart by their names. A df3 output also gets an include file beside it
 * (OUT with .inc for .df3) declaring Nb_Volume_Transform, Nb_Volume_Min, Nb_Volume_Max and
 * Nb_Volume_Range, so POV-Ray samples the df3 file where nimbus samples IN.
 */
#ifndef NB_CLI_CONVERT_H
#define NB_CLI_CONVERT_H

#include <stddef.h>

#include "nimbus/volume.h"

struct nb_cli_convert {
	const char *in, *out;
	const char *grid;          /* --grid */
	int volume;                /* --volume */
	int have_range;
	double lo, hi;             /* --range */
	int bits;                  /* --bits; default 16 */
	int have_resample;
	int resample[3];           /* --resample */
	int interpolate;           /* --interpolate, for --resample; default 1 */
	int have_raw_size;
	int raw_size[3];           /* --raw-size, raw input */
	enum nb_raw_type raw_type; /* --raw-type; default float32 */
	int big_endian;            /* --big-endian */
};

/* Parses the arguments after `convert`. Returns 0, or -1 with a one-line reason in msg. */
int nb_cli_convert_parse(struct nb_cli_convert *c, int argc, char **argv, char *msg, size_t n);

/* Runs it; returns the exit status (0, 1 a file could not be read or written). */
int nb_cli_convert_run(const struct nb_cli_convert *c);

#endif
