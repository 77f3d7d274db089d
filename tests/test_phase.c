/* test_phase.c: POV-Ray's phase values, normalisation and exact sampling of every kind. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "nimbus/phase.h"
#include "tap.h"

#define PI 3.14159265358979323846
#define NSAMPLES 100000
#define NBINS 20

static const char *names[] = {"", "isotropic", "Mie hazy", "Mie murky", "Rayleigh",
			      "Henyey-Greenstein", "Lambert"};

/* splitmix64: a fixed-seed generator so the chi-square test is reproducible. */
static uint64_t rng_state = 0x5eed2026u;

static double uniform(void)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	z ^= z >> 31;
	return (double)(z >> 11) * 0x1.0p-53;
}

/* Integral of f(mu) over [a, b] by Simpson's rule with n (even) intervals. */
static double simpson(const struct nb_phase *ph, double (*f)(const struct nb_phase *, double),
		      double a, double b, int n)
{
	double h = (b - a) / n, s = f(ph, a) + f(ph, b);
	for (int i = 1; i < n; i++)
		s += f(ph, a + i * h) * (i & 1 ? 4 : 2);
	return s * h / 3;
}

static struct nb_phase make(int kind, double g)
{
	struct nb_phase ph;
	struct nb_error err;
	if (nb_phase_init(&ph, kind, g, &err) != NB_OK)
		printf("# init %d %g failed: %s\n", kind, g, err.message);
	return ph;
}

/* Critical value of chi-square with k degrees of freedom at p = 1e-3 (upper tail), by the
 * Wilson-Hilferty approximation (good to about 1% for k >= 5). */
static double chi2_critical(int k)
{
	double z = 3.0902323; /* standard normal upper 1e-3 quantile */
	double c = 2.0 / (9.0 * k);
	double t = 1 - c + z * sqrt(c);
	return k * t * t * t;
}

static void test_pov_values(void)
{
	struct nb_phase ph;
	const double at1[] = {0, 1, 5.767, 25.28, 1.599, 6};
	const double tol1[] = {0, 5e-7, 5e-4, 5e-3, 5e-4, 5e-7};
	for (int k = 1; k <= 5; k++) {
		char what[80];
		ph = make(k, 0.5);
		snprintf(what, sizeof what, "POV k(1) of %s (g = 0.5) = %g", names[k], at1[k]);
		tap_near(nb_phase_pov(&ph, 1), at1[k], tol1[k], what);
	}
	ph = make(NB_PHASE_RAYLEIGH, 0);
	tap_near(nb_phase_pov(&ph, 0), 0.7994, 5e-5, "POV k(0) of Rayleigh = 0.7994");
	ph = make(NB_PHASE_ISOTROPIC, 0);
	tap_near(nb_phase_pov(&ph, 0), 1, 1e-15, "POV k(0) of isotropic = 1");
	ph = make(NB_PHASE_HENYEY_GREENSTEIN, 0.5);
	tap_near(nb_phase_pov(&ph, 0), 0.75 / pow(1.25, 1.5), 1e-12, "POV k(0) of HG g = 0.5");
	ph = make(NB_PHASE_MIE_HAZY, 0);
	tap_near(nb_phase_pov(&ph, 0), 0.576655375 * (1 + 9 / 256.0), 1e-12, "POV k(0) of hazy");
	ph = make(NB_PHASE_MIE_MURKY, 0);
	tap_near(nb_phase_pov(&ph, 0), 0.495714547 * (1 + 50 * pow(0.5, 32)), 1e-12,
		 "POV k(0) of murky");

	/* The averages over the sphere, by quadrature and from the closed form. */
	const double avg[] = {0, 1, 1.1533, 1.2468, 1.0658, 1};
	for (int k = 1; k <= 5; k++) {
		char what[80];
		ph = make(k, 0.5);
		double q = 0.5 * simpson(&ph, nb_phase_pov, -1, 1, 20000);
		snprintf(what, sizeof what, "POV average of %s = %g (quadrature)", names[k], avg[k]);
		tap_near(q, avg[k], 5e-5, what);
		snprintf(what, sizeof what, "POV average of %s = %g (closed form)", names[k], avg[k]);
		tap_near(nb_phase_pov_average(&ph), avg[k], 5e-5, what);
		snprintf(what, sizeof what, "POV k = 4 pi average p for %s", names[k]);
		tap_near(nb_phase_pov(&ph, 0.3),
			 4 * PI * nb_phase_pov_average(&ph) * nb_phase_eval(&ph, 0.3), 1e-12, what);
	}
}

static int nkinds(struct nb_phase *list)
{
	int n = 0;
	for (int k = 1; k <= 6; k++)
		if (k != NB_PHASE_HENYEY_GREENSTEIN)
			list[n++] = make(k, 0);
	const double gs[] = {-0.7, 0, 0.3, 0.9};
	for (int i = 0; i < 4; i++)
		list[n++] = make(NB_PHASE_HENYEY_GREENSTEIN, gs[i]);
	return n;
}

static void test_normalised(const struct nb_phase *ph)
{
	char what[120];
	/* 2 pi * integral over mu of p = integral over the sphere. */
	double total = 2 * PI * simpson(ph, nb_phase_eval, -1, 1, 20000);
	snprintf(what, sizeof what, "%s g = %g integrates to 1 over the sphere", names[ph->kind],
		 ph->g);
	tap_near(total, 1, 1e-3, what);
}

static void test_sampling(const struct nb_phase *ph)
{
	char what[120];
	double count[NBINS] = {0};
	double maxlen = 0, maxpdf = 0, maxmu = 0;
	const double axis[3] = {0.48, -0.6, 0.64}; /* unit length, not along a coordinate axis */
	for (int i = 0; i < NSAMPLES; i++) {
		double dir[3];
		double pdf = nb_phase_sample(ph, axis, uniform(), uniform(), dir);
		double len = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
		double mu = dir[0] * axis[0] + dir[1] * axis[1] + dir[2] * axis[2];
		maxlen = fmax(maxlen, fabs(len - 1));
		maxpdf = fmax(maxpdf, fabs(pdf - nb_phase_eval(ph, mu)) / nb_phase_eval(ph, mu));
		maxpdf = fmax(maxpdf, fabs(nb_phase_pdf(ph, mu) - nb_phase_eval(ph, mu)));
		maxmu = fmax(maxmu, fabs(mu) - 1);
		int b = (int)((mu + 1) * 0.5 * NBINS);
		count[b < 0 ? 0 : b >= NBINS ? NBINS - 1 : b] += 1;
	}
	snprintf(what, sizeof what, "%s g = %g: sampled directions are unit length",
		 names[ph->kind], ph->g);
	if (!tap_ok(maxlen < 1e-12, "%s", what))
		printf("# max | |dir| - 1 | = %g\n", maxlen);
	snprintf(what, sizeof what, "%s g = %g: returned pdf == eval (relative)", names[ph->kind],
		 ph->g);
	if (!tap_ok(maxpdf < 1e-9, "%s", what))
		printf("# max relative difference %g\n", maxpdf);

	/* Chi-square over mu bins; bins expecting fewer than 5 samples are pooled with the next
	 * so the statistic stays chi-square distributed. */
	double chi2 = 0, exp_acc = 0, obs_acc = 0;
	int used = 0;
	for (int b = 0; b < NBINS; b++) {
		double a = -1 + 2.0 * b / NBINS, c = a + 2.0 / NBINS;
		exp_acc += NSAMPLES * 2 * PI * simpson(ph, nb_phase_eval, a, c, 2000);
		obs_acc += count[b];
		if (exp_acc >= 5 || b == NBINS - 1) {
			if (exp_acc > 0) {
				chi2 += (obs_acc - exp_acc) * (obs_acc - exp_acc) / exp_acc;
				used++;
			} else if (obs_acc > 0) {
				chi2 = INFINITY;
			}
			exp_acc = obs_acc = 0;
		}
	}
	double crit = chi2_critical(used - 1);
	snprintf(what, sizeof what, "%s g = %g: chi-square %.2f < %.2f (%d dof, p = 1e-3)",
		 names[ph->kind], ph->g, chi2, crit, used - 1);
	tap_ok(chi2 < crit, "%s", what);
}

/* A wrong sampler must fail the chi-square test: sample HG g = 0.3 against g = 0.35. */
static void test_chi2_can_fail(void)
{
	struct nb_phase want = make(NB_PHASE_HENYEY_GREENSTEIN, 0.35);
	struct nb_phase got = make(NB_PHASE_HENYEY_GREENSTEIN, 0.3);
	double count[NBINS] = {0}, chi2 = 0;
	for (int i = 0; i < NSAMPLES; i++) {
		int b = (int)((nb_phase_sample_mu(&got, uniform()) + 1) * 0.5 * NBINS);
		count[b < 0 ? 0 : b >= NBINS ? NBINS - 1 : b] += 1;
	}
	for (int b = 0; b < NBINS; b++) {
		double a = -1 + 2.0 * b / NBINS;
		double e = NSAMPLES * 2 * PI * simpson(&want, nb_phase_eval, a, a + 2.0 / NBINS, 2000);
		chi2 += (count[b] - e) * (count[b] - e) / e;
	}
	tap_ok(chi2 > chi2_critical(NBINS - 1), "chi-square rejects HG 0.3 samples as HG 0.35 "
	       "(%.1f)", chi2);
}

static void test_init(void)
{
	struct nb_phase ph;
	struct nb_error err;
	tap_ok(nb_phase_init(&ph, 7, 0, &err) == NB_ERR_INVALID, "type 7 rejected: %s",
	       err.message);
	tap_ok(nb_phase_init(&ph, 0, 0, NULL) == NB_ERR_INVALID, "type 0 rejected");
	tap_ok(nb_phase_init(&ph, 5, 1.0, &err) == NB_ERR_INVALID, "HG g = 1 rejected: %s",
	       err.message);
	tap_ok(nb_phase_init(&ph, 5, -1.0, NULL) == NB_ERR_INVALID, "HG g = -1 rejected");
	tap_ok(nb_phase_init(&ph, 4, 0.5, NULL) == NB_OK && ph.g == 0, "g ignored for Rayleigh");
	ph = make(NB_PHASE_LAMBERT, 0);
	tap_near(nb_phase_eval(&ph, -1), 2 / (3 * PI), 1e-15, "Lambert p(-1) = 2 / (3 pi)");
	tap_near(nb_phase_eval(&ph, 1), 0, 1e-15, "Lambert p(1) = 0");
	tap_near(nb_phase_pov(&ph, -1), 8 / 3.0, 1e-14, "Lambert POV face = 4 pi p");
}

int main(void)
{
	struct nb_phase list[16];
	int n = nkinds(list);
	test_init();
	test_pov_values();
	for (int i = 0; i < n; i++)
		test_normalised(&list[i]);
	for (int i = 0; i < n; i++)
		test_sampling(&list[i]);
	test_chi2_can_fail();
	return tap_done();
}
