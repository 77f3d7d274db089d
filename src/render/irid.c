/* irid.c: POV-Ray 3.7's iridescence (finish { irid {} }, Trace::ComputeIridColour): a thin
 * film of thickness t on the surface tints light by the interference of the light reflected
 * at its two faces. POV-Ray's model is a simple one and is reproduced as it is: the phase is
 * 2 pi t (|n . l| + |n . e|) and each channel is scaled by 1 + amount cos(phase / lambda),
 * with lambda the channel's irid_wavelength. With turbulence u the thickness varies over the
 * surface as t (1 + u (2 T(p) - 1)), T being POV-Ray's scalar turbulence of 5 octaves,
 * omega 0.5, lambda 2 at the hit point in world space. docs/povray-behaviour.md, "irid". */
#include <math.h>

#include "pattern/noise.h"
#include "render/render_int.h"

struct nb_rgb nb_irid_factor(const struct nb_scene *sc, const struct nb_finish *f, nb_vec3 l,
			     nb_vec3 e, nb_vec3 n, nb_vec3 p)
{
	double thickness = f->irid_thickness;
	if (f->irid_turbulence != 0.0) {
		const struct nb_turbulence turb = {5, 0.5f, 2.0f};
		double u = nb_noise_turbulence(sc->global.noise_generator, p, &turb);
		thickness *= 1.0 + (2.0 * u - 1.0) * f->irid_turbulence;
	}
	const double phase = 2.0 * M_PI * thickness * (fabs(nb_v3_dot(n, l)) + fabs(nb_v3_dot(n, e)));
	const struct nb_rgb wl = sc->global.irid_wavelength;
	/* POV-Ray's colours are floats: the factor is rounded like its RGBColour. */
	return nb_rgb_make((float)(1.0 + f->irid * cos(phase / wl.r)),
			   (float)(1.0 + f->irid * cos(phase / wl.g)),
			   (float)(1.0 + f->irid * cos(phase / wl.b)));
}
