// test_glm.cpp: nimbus's vec.h and transform.h against GLM (headers only) on many random
// transforms, points, directions and normals; relative tolerance 1e-12.
//
// POV-Ray's rotate <x,y,z> is GLM's right-handed rotations about x, then y, then z (the
// left-handedness is in the coordinate system, not in the matrices), its matrix keyword
// lists GLM's columns, and scale/translate are GLM's.
#include <cmath>
#include <cstdint>
#include <cstdio>

#define GLM_FORCE_CTOR_INIT
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

extern "C" {
#include "math/transform.h"
#include "math/vec.h"
}

static int n_tests, n_failed;

static void ok(bool pass, const char *what, int detail)
{
	std::printf("%s %d - %s (%d)\n", pass ? "ok" : "not ok", ++n_tests, what, detail);
	if (!pass)
		n_failed++;
}

static uint64_t state = 0x243f6a8885a308d3ull;
static double rnd()
{
	state ^= state << 13;
	state ^= state >> 7;
	state ^= state << 17;
	return (double)(state >> 11) / 9007199254740992.0;
}
static double rnd_in(double a, double b) { return a + (b - a) * rnd(); }
static nb_vec3 rnd_vec(double a, double b) { return nb_v3(rnd_in(a, b), rnd_in(a, b), rnd_in(a, b)); }
static glm::dvec3 g(nb_vec3 v) { return glm::dvec3(v.x, v.y, v.z); }

// |a - b| <= tol * max(1, |b|), per component.
static bool close(nb_vec3 a, glm::dvec3 b, double tol = 1e-12)
{
	double s = std::fmax(1.0, std::fmax(std::fabs(b.x), std::fmax(std::fabs(b.y), std::fabs(b.z))));
	return std::fabs(a.x - b.x) <= tol * s && std::fabs(a.y - b.y) <= tol * s &&
	       std::fabs(a.z - b.z) <= tol * s;
}

// One random elementary transform, built both ways.
static void random_step(struct nb_transform *t, glm::dmat4 *m)
{
	glm::dmat4 id(1.0);
	switch ((int)(rnd() * 5)) {
	case 0: {
		nb_vec3 v = rnd_vec(-5, 5);
		nb_transform_translate(t, v);
		*m = glm::translate(id, g(v));
		break;
	}
	case 1: {
		nb_vec3 v = rnd_vec(0.3, 3);
		if (rnd() < 0.3)
			v.y = -v.y; // mirror
		nb_transform_scale(t, v);
		*m = glm::scale(id, g(v));
		break;
	}
	case 2: {
		nb_vec3 a = rnd_vec(-360, 360);
		nb_transform_rotate(t, a);
		*m = glm::rotate(id, glm::radians(a.z), glm::dvec3(0, 0, 1)) *
		     glm::rotate(id, glm::radians(a.y), glm::dvec3(0, 1, 0)) *
		     glm::rotate(id, glm::radians(a.x), glm::dvec3(1, 0, 0));
		break;
	}
	case 3: {
		nb_vec3 axis = rnd_vec(-1, 1);
		double deg = rnd_in(-360, 360);
		nb_transform_axis_rotate(t, axis, deg);
		*m = glm::rotate(id, glm::radians(deg), glm::normalize(g(axis)));
		break;
	}
	default: {
		// A well-conditioned general matrix: identity plus a perturbation.
		double v[12];
		for (;;) {
			for (int i = 0; i < 12; i++)
				v[i] = (i < 9 && i % 4 == 0 ? 1.0 : 0.0) + rnd_in(-0.4, 0.4);
			glm::dmat4 c(1.0);
			for (int col = 0; col < 4; col++)
				for (int row = 0; row < 3; row++)
					c[col][row] = v[col * 3 + row];
			if (std::fabs(glm::determinant(c)) > 0.2) {
				*m = c;
				break;
			}
		}
		nb_transform_matrix(t, v);
		break;
	}
	}
}

int main()
{
	const int N = 2000;
	int bad_point = 0, bad_dir = 0, bad_inv = 0, bad_normal = 0, bad_bbox = 0, bad_inverse = 0;
	for (int i = 0; i < N; i++) {
		// A chain of 1..4 steps, composed in POV-Ray's order (each applies after the last).
		struct nb_transform t, step, tmp;
		glm::dmat4 m(1.0), ms;
		nb_transform_identity(&t);
		int steps = 1 + (int)(rnd() * 4);
		for (int k = 0; k < steps; k++) {
			random_step(&step, &ms);
			nb_transform_compose(&tmp, &t, &step);
			t = tmp;
			m = ms * m;
		}
		glm::dmat4 mi = glm::inverse(m);
		glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(m)));
		for (int k = 0; k < 5; k++) {
			nb_vec3 p = rnd_vec(-10, 10), d = rnd_vec(-1, 1), n = rnd_vec(-1, 1);
			glm::dvec4 gp = m * glm::dvec4(g(p), 1.0);
			bad_point += !close(nb_transform_point(&t, p), glm::dvec3(gp));
			bad_dir += !close(nb_transform_direction(&t, d), glm::dvec3(m * glm::dvec4(g(d), 0.0)));
			glm::dvec4 gq = mi * glm::dvec4(g(p), 1.0);
			bad_inv += !close(nb_transform_inv_point(&t, p), glm::dvec3(gq), 1e-12);
			bad_inv += !close(nb_transform_inv_direction(&t, d),
					  glm::dvec3(mi * glm::dvec4(g(d), 0.0)), 1e-12);
			bad_normal += !close(nb_transform_normal(&t, n), nm * g(n), 1e-12);
		}
		// The stored inverse against GLM's.
		double worst = 0;
		for (int r = 0; r < 4; r++)
			for (int c = 0; c < 4; c++)
				worst = std::fmax(worst, std::fabs(t.inv[r][c] - mi[c][r]) /
							 std::fmax(1.0, std::fabs(mi[c][r])));
		bad_inverse += worst > 1e-12;
		// Bounds: the box of the 8 transformed corners.
		struct nb_bbox b = {rnd_vec(-2, 0), rnd_vec(0, 2)};
		struct nb_bbox r = nb_transform_bbox(&t, b);
		glm::dvec3 lo(INFINITY), hi(-INFINITY);
		for (int c = 0; c < 8; c++) {
			glm::dvec3 q(c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z);
			glm::dvec3 w = glm::dvec3(m * glm::dvec4(q, 1.0));
			lo = glm::min(lo, w);
			hi = glm::max(hi, w);
		}
		bad_bbox += !close(r.lo, lo) || !close(r.hi, hi);
	}
	ok(bad_point == 0, "points agree with GLM", bad_point);
	ok(bad_dir == 0, "directions agree with GLM", bad_dir);
	ok(bad_inv == 0, "inverse point/direction agree with GLM's inverse (1e-12)", bad_inv);
	ok(bad_inverse == 0, "stored inverse matrices agree with GLM's (1e-12)", bad_inverse);
	ok(bad_normal == 0, "normals agree with GLM's inverse transpose (1e-12)", bad_normal);
	ok(bad_bbox == 0, "bounds agree with GLM's transformed corners", bad_bbox);

	// vec.h against GLM.
	int bad_vec = 0;
	for (int i = 0; i < 10000; i++) {
		nb_vec3 a = rnd_vec(-100, 100), b = rnd_vec(-100, 100);
		double s = rnd_in(-3, 3);
		glm::dvec3 ga = g(a), gb = g(b);
		bad_vec += !close(nb_v3_add(a, b), ga + gb) + !close(nb_v3_sub(a, b), ga - gb) +
			   !close(nb_v3_mul(a, b), ga * gb) + !close(nb_v3_scale(a, s), ga * s) +
			   !close(nb_v3_cross(a, b), glm::cross(ga, gb)) +
			   !close(nb_v3_norm(a), glm::normalize(ga)) + !close(nb_v3_madd(a, b, s), ga + gb * s) +
			   !close(nb_v3_neg(a), -ga);
		bad_vec += std::fabs(nb_v3_dot(a, b) - glm::dot(ga, gb)) > 1e-12 * std::fmax(1.0, std::fabs(glm::dot(ga, gb)));
		bad_vec += std::fabs(nb_v3_len(a) - glm::length(ga)) > 1e-12 * glm::length(ga);
	}
	ok(bad_vec == 0, "vec.h operations agree with GLM", bad_vec);
	std::printf("1..%d\n", n_tests);
	return n_failed ? 1 : 0;
}
