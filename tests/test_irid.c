/* test_irid.c: iridescence (src/render/irid.c, finish { irid {} }) against the formula of
 * POV-Ray's thin-film model worked out by hand. Light meeting a film of thickness t along
 * directions at cosines cl (light) and ce (eye) to the normal is given the phase
 * 2 pi t (cl + ce); a channel of wavelength w is scaled by 1 + a cos(phase / w). So at
 * normal incidence a film of a quarter wavelength (t = w/4) gives phase / w = pi, the
 * darkest tint 1 - a, and half a wavelength the brightest, 1 + a; no film gives 1 + a too.
 * Turbulence u scales t by 1 + u (2 T - 1) with T POV-Ray's turbulence (5 octaves, omega
 * 0.5, lambda 2) at the point. The parser keeps POV-Ray's floats. */
#include <math.h>

#include "pattern/noise.h"
#include "render/render_int.h"
#include "scene/scene.h"
#include "tap.h"

#include "scene_text.h"

static void rgb_is(struct nb_rgb got, double r, double g, double b, double tol, const char *what)
{
	tap_ok(fabs(got.r - r) <= tol && fabs(got.g - g) <= tol && fabs(got.b - b) <= tol,
	       "%s (got %.9g %.9g %.9g, want %.9g %.9g %.9g)", what, got.r, got.g, got.b, r, g, b);
}

int main(void)
{
	struct nb_scene *s = ok_scene("global_settings { irid_wavelength <0.5, 0.25, 0.2> }\n"
				      "sphere { 0, 1 finish { irid { 0.35 thickness 0.125 "
				      "turbulence <0.3, 7, 7> } } }\n", "irid");
	if (!s)
		return tap_done();
	const struct nb_finish *pf = s->objects[0]->texture->finish;
	tap_ok(pf->irid == (float)0.35 && pf->irid_thickness == 0.125 && pf->irid_turbulence == (float)0.3,
	       "amount, thickness and turbulence's x, as floats");
	tap_ok(s->global.irid_wavelength.r == 0.5 && s->global.irid_wavelength.g == 0.25,
	       "irid_wavelength read");

	struct nb_finish f;
	nb_finish_init(&f);
	f.irid = 0.5;
	const nb_vec3 n = nb_v3(0, 0, 1), p = nb_v3(0.3, 0.7, 0.1);
	const nb_vec3 up = nb_v3(0, 0, 1), down = nb_v3(0, 0, -1);
	/* wavelengths 0.5, 0.25, 0.2: a film of 0.0625 is a quarter of green's; light and eye
	 * along the normal: phase 2 pi 0.0625 * 2 = pi/4, over w: red pi/2, green pi, blue 5pi/4 */
	f.irid_thickness = 0.0625;
	struct nb_rgb k = nb_irid_factor(s, &f, up, down, n, p);
	rgb_is(k, 1.0 + 0.5 * cos(M_PI / 2), 1.0 - 0.5, 1.0 + 0.5 * cos(1.25 * M_PI), 1e-7,
	       "normal incidence: green's half-wave film is darkest (1 - a)");
	f.irid_thickness = 0.0;
	rgb_is(nb_irid_factor(s, &f, up, down, n, p), 1.5, 1.5, 1.5, 0, "no film: 1 + a everywhere");
	/* light grazing the surface (cosine 0), eye at 60 degrees (cosine 1/2), either side */
	f.irid_thickness = 0.25;
	const nb_vec3 graze = nb_v3(1, 0, 0), eye = nb_v3(0, sqrt(0.75), -0.5);
	const double phase = 2.0 * M_PI * 0.25 * 0.5;
	rgb_is(nb_irid_factor(s, &f, graze, eye, n, p), 1 + 0.5 * cos(phase / 0.5),
	       1 + 0.5 * cos(phase / 0.25), 1 + 0.5 * cos(phase / 0.2), 1e-7,
	       "only the cosines' sizes count: grazing light and an eye at 60 degrees");
	rgb_is(nb_irid_factor(s, &f, nb_v3_neg(graze), nb_v3_neg(eye), nb_v3_neg(n), p),
	       1 + 0.5 * cos(phase / 0.5), 1 + 0.5 * cos(phase / 0.25), 1 + 0.5 * cos(phase / 0.2),
	       1e-7, "the same from the other side");
	/* turbulence: the thickness scaled by 1 + u (2 T - 1) */
	f.irid_turbulence = 0.3;
	const struct nb_turbulence turb = {5, 0.5f, 2.0f};
	const double tt = 0.25 * (1.0 + 0.3 * (2.0 * nb_noise_turbulence(s->global.noise_generator, p,
									   &turb) - 1.0));
	const double ph = 2.0 * M_PI * tt * 0.5;
	rgb_is(nb_irid_factor(s, &f, graze, eye, n, p), 1 + 0.5 * cos(ph / 0.5),
	       1 + 0.5 * cos(ph / 0.25), 1 + 0.5 * cos(ph / 0.2), 1e-7,
	       "turbulence varies the thickness by POV-Ray's turbulence at the point");
	tap_ok(tt != 0.25, "and the variation is not zero there (thickness %g)", tt);
	nb_scene_free(s);
	return tap_done();
}
