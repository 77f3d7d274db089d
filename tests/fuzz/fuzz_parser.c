/* fuzz_parser.c: libFuzzer harness for the scene-language parser.
 *
 * Each input is taken as the text of a scene file and parsed with nb_scene_load_string.
 * The parser must return a status for any bytes at all: a crash, a sanitizer report, a
 * leak or a hang is a bug. Built only with --enable-fuzzing (see tests/pov.mk); run it
 * with tests/fuzz/run.sh.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nimbus/scene.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Inputs that name device or kernel files would make #include read forever or block, which
 * says nothing about the parser; they are skipped rather than reported as hangs. */
static int names_special_file(const char *text)
{
	static const char *const prefixes[] = { "/dev/", "/proc/", "/sys/" };
	for (size_t i = 0; i < sizeof prefixes / sizeof prefixes[0]; i++)
		if (strstr(text, prefixes[i]))
			return 1;
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	/* Scene text is a C string: NUL-terminate a private copy. An embedded NUL simply ends
	 * the text early, as it would for a file read by the CLI. */
	char *text = malloc(size + 1);
	if (!text)
		return 0;
	memcpy(text, data, size);
	text[size] = '\0';
	if (names_special_file(text)) {
		free(text);
		return 0;
	}

	struct nb_parse_options opts;
	nb_parse_options_init(&opts);
	struct nb_scene *scene = NULL;
	struct nb_error err;
	nb_error_clear(&err);
	int status = nb_scene_load_string(text, "fuzz.pov", &opts, &scene, &err);
	/* The contract: success gives a scene, failure gives none. */
	if (status == NB_OK && !scene)
		abort();
	if (status != NB_OK && scene)
		abort();
	if (scene)
		nb_scene_free(scene);
	free(text);
	return 0;
}
