/* parse_function.c: user functions (`function { }`) in the scene language.
 *
 * The function language arrives with the scene-language issue; until then a function is
 * refused with POV-Ray's feature name, so scenes fail clearly instead of rendering wrongly. */
#include "sdl/parser.h"

#include <string.h>

int nb_function_parse(struct nb_parser *p, const struct nb_token *kw, struct nb_sdl_function **out)
{
	*out = NULL;
	return nb_parser_error(p, kw, NB_ERR_UNSUPPORTED, "function is not supported yet");
}

int nb_function_call(struct nb_parser *p, const struct nb_sdl_function *fn, double out[5], int *dim)
{
	(void)fn;
	out[0] = 0.0;
	*dim = 1;
	return nb_parser_error(p, NULL, NB_ERR_UNSUPPORTED, "function is not supported yet");
}

void nb_function_as_pattern(const struct nb_sdl_function *fn, struct nb_pattern *pattern)
{
	(void)fn;
	memset(pattern, 0, sizeof *pattern); /* NB_PAT_NONE */
}
