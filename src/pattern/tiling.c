/* tiling.c: POV-Ray 3.7's `tiling N` patterns (docs/povray-behaviour.md, "tiling"). */
#include <math.h>

#include "pattern/pattern_int.h"

double nb_pattern_tiling(const struct nb_pattern *pat, nb_vec3 q)
{
	(void)pat;
	(void)q;
	return 0.0;
}
