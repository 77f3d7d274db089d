/* test_transform.c: src/math/transform.c against hand-computed values and values printed
 * by POV-Ray 3.7 (#debug of vrotate and vaxis_rotate): translate, rotate (x then y then z,
 * left-handed sign), scale, matrix, axis_rotate, compose, invert, normals, bounds. */
#include <math.h>
#include <stdint.h>

#include "math/transform.h"
#include "tap.h"

static int near3(nb_vec3 a, nb_vec3 b, double tol)
{
	return fabs(a.x - b.x) <= tol && fabs(a.y - b.y) <= tol && fabs(a.z - b.z) <= tol;
}

static void expect3(nb_vec3 got, nb_vec3 want, double tol, const char *what)
{
	if (!tap_ok(near3(got, want, tol), "%s", what))
		printf("# got <%.17g, %.17g, %.17g>\n# want <%.17g, %.17g, %.17g>\n", got.x, got.y,
		       got.z, want.x, want.y, want.z);
}

/* m * inv is the identity. */
static int consistent(const struct nb_transform *t)
{
	double worst = 0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double s = 0;
			for (int k = 0; k < 4; k++)
				s += t->m[i][k] * t->inv[k][j];
			worst = fmax(worst, fabs(s - (i == j)));
		}
	return worst < 1e-12;
}

static void test_basic(void)
{
	struct nb_transform t;
	nb_transform_identity(&t);
	expect3(nb_transform_point(&t, nb_v3(1, 2, 3)), nb_v3(1, 2, 3), 0, "identity");

	nb_transform_translate(&t, nb_v3(1, -2, 3));
	expect3(nb_transform_point(&t, nb_v3(1, 1, 1)), nb_v3(2, -1, 4), 0, "translate point");
	expect3(nb_transform_direction(&t, nb_v3(1, 1, 1)), nb_v3(1, 1, 1), 0,
		"translate leaves directions");
	expect3(nb_transform_inv_point(&t, nb_v3(2, -1, 4)), nb_v3(1, 1, 1), 0, "translate inverse");
	tap_ok(consistent(&t), "translate: m * inv = I");

	nb_transform_scale(&t, nb_v3(2, 3, -4));
	expect3(nb_transform_point(&t, nb_v3(1, 1, 1)), nb_v3(2, 3, -4), 0, "scale point");
	expect3(nb_transform_inv_point(&t, nb_v3(2, 3, -4)), nb_v3(1, 1, 1), 1e-15, "scale inverse");
	tap_ok(consistent(&t), "scale: m * inv = I");
	/* POV-Ray's parser turns a zero scale factor into 1 (with a warning); the transform
	 * must at least stay invertible and consistent. */
	nb_transform_scale(&t, nb_v3(0, 2, 1));
	tap_ok(consistent(&t), "scale with a zero factor: m * inv = I");
	expect3(nb_transform_point(&t, nb_v3(5, 1, 1)), nb_v3(5, 2, 1), 0,
		"scale with a zero factor: that axis is left alone");
}

static void test_rotate(void)
{
	struct nb_transform t;
	/* POV-Ray: vrotate(<1,0,0>, <0,0,90>) = <0,1,0>; vrotate(<0,1,0>, <90,0,0>) = <0,0,1>;
	 * vrotate(<0,0,1>, <0,90,0>) = <1,0,0> (printed by povray #debug). */
	nb_transform_rotate(&t, nb_v3(0, 0, 90));
	expect3(nb_transform_point(&t, nb_v3(1, 0, 0)), nb_v3(0, 1, 0), 1e-15, "rotate z 90: x to y");
	nb_transform_rotate(&t, nb_v3(90, 0, 0));
	expect3(nb_transform_point(&t, nb_v3(0, 1, 0)), nb_v3(0, 0, 1), 1e-15, "rotate x 90: y to z");
	nb_transform_rotate(&t, nb_v3(0, 90, 0));
	expect3(nb_transform_point(&t, nb_v3(0, 0, 1)), nb_v3(1, 0, 0), 1e-15, "rotate y 90: z to x");
	/* vrotate(<1,2,3>, <30,40,50>) from POV-Ray 3.7: x first, then y, then z. */
	nb_transform_rotate(&t, nb_v3(30, 40, 50));
	expect3(nb_transform_point(&t, nb_v3(1, 2, 3)),
		nb_v3(1.801281061919234, 2.507690147191264, 2.113498677939254), 1e-14,
		"rotate <30,40,50> matches POV-Ray's vrotate");
	tap_ok(consistent(&t), "rotate: m * inv = I");
	/* The same as three rotations composed in order. */
	struct nb_transform rx, ry, rz, a, b;
	nb_transform_rotate(&rx, nb_v3(30, 0, 0));
	nb_transform_rotate(&ry, nb_v3(0, 40, 0));
	nb_transform_rotate(&rz, nb_v3(0, 0, 50));
	nb_transform_compose(&a, &rx, &ry);
	nb_transform_compose(&b, &a, &rz);
	expect3(nb_transform_point(&b, nb_v3(1, 2, 3)), nb_transform_point(&t, nb_v3(1, 2, 3)), 1e-14,
		"rotate <30,40,50> = rotate x, then y, then z");
	/* vaxis_rotate(<1,2,3>, <1,1,0>, 33) from POV-Ray 3.7. */
	nb_transform_axis_rotate(&t, nb_v3(1, 1, 0), 33);
	expect3(nb_transform_point(&t, nb_v3(1, 2, 3)),
		nb_v3(2.236018580901358, 0.763981419098642, 2.901129658794295), 1e-14,
		"axis_rotate matches POV-Ray's vaxis_rotate");
	tap_ok(consistent(&t), "axis_rotate: m * inv = I");
	nb_transform_axis_rotate(&a, nb_v3(1, 0, 0), 27);
	nb_transform_rotate(&b, nb_v3(27, 0, 0));
	expect3(nb_transform_point(&a, nb_v3(0.3, -1, 2)), nb_transform_point(&b, nb_v3(0.3, -1, 2)),
		1e-15, "axis_rotate about x = rotate <a,0,0>");
}

static void test_matrix(void)
{
	struct nb_transform t;
	/* matrix <1,0,0, 0,1,0, 0.5,0,1, 1,2,3>: a shear x += 0.5 z, then translate. */
	const double v[12] = {1, 0, 0, 0, 1, 0, 0.5, 0, 1, 1, 2, 3};
	tap_ok(nb_transform_matrix(&t, v) == 0, "matrix accepted");
	expect3(nb_transform_point(&t, nb_v3(1, 1, 2)), nb_v3(3, 3, 5), 1e-15, "matrix: shear + move");
	expect3(nb_transform_inv_point(&t, nb_v3(3, 3, 5)), nb_v3(1, 1, 2), 1e-15, "matrix inverse");
	tap_ok(consistent(&t), "matrix: m * inv = I");
	/* The defining property of a normal transform: it stays perpendicular to the images of
	 * the surface's tangents. */
	nb_vec3 n = nb_transform_normal(&t, nb_v3(0.3, -0.4, 0.8));
	nb_vec3 t1 = nb_transform_direction(&t, nb_v3(0.4, 0.3, 0));
	nb_vec3 t2 = nb_transform_direction(&t, nb_v3(0.8, 0, -0.3));
	tap_ok(fabs(nb_v3_dot(n, t1)) < 1e-15 && fabs(nb_v3_dot(n, t2)) < 1e-15,
	       "normal stays perpendicular to transformed tangents");
	const double sing[12] = {1, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0};
	tap_ok(nb_transform_matrix(&t, sing) == -1, "singular matrix rejected");
}

static void test_compose_invert(void)
{
	struct nb_transform s, r, tr, a, b;
	nb_transform_scale(&s, nb_v3(2, 2, 2));
	nb_transform_translate(&tr, nb_v3(1, 0, 0));
	/* scale 2 then translate x 1: <1,1,1> -> <2,2,2> -> <3,2,2>. */
	nb_transform_compose(&a, &s, &tr);
	expect3(nb_transform_point(&a, nb_v3(1, 1, 1)), nb_v3(3, 2, 2), 0, "compose: a then b");
	nb_transform_compose(&b, &tr, &s);
	expect3(nb_transform_point(&b, nb_v3(1, 1, 1)), nb_v3(4, 2, 2), 0, "compose: order matters");
	expect3(nb_transform_inv_point(&a, nb_v3(3, 2, 2)), nb_v3(1, 1, 1), 0, "compose inverse");
	tap_ok(consistent(&a), "compose: m * inv = I");
	nb_transform_rotate(&r, nb_v3(10, 20, 30));
	nb_transform_compose(&b, &a, &r);
	struct nb_transform c = b;
	nb_transform_invert(&c);
	nb_vec3 p = nb_v3(0.7, -2, 5);
	expect3(nb_transform_point(&c, nb_transform_point(&b, p)), p, 1e-14, "invert undoes");
	expect3(nb_transform_point(&c, p), nb_transform_inv_point(&b, p), 0, "invert swaps m and inv");
	/* Normals: a sphere squashed in y, normal at <0,1,0> stays <0,1,0>, at <1,1,0>/sqrt2 it
	 * tilts towards y. */
	nb_transform_scale(&s, nb_v3(1, 0.5, 1));
	expect3(nb_v3_norm(nb_transform_normal(&s, nb_v3(1, 1, 0))), nb_v3_norm(nb_v3(1, 2, 0)), 1e-15,
		"normal of a squashed surface");
}

static void test_bbox(void)
{
	struct nb_transform t;
	struct nb_bbox b = {nb_v3(-1, -1, -1), nb_v3(1, 1, 1)};
	nb_transform_rotate(&t, nb_v3(0, 45, 0));
	struct nb_bbox r = nb_transform_bbox(&t, b);
	double h = sqrt(2.0);
	expect3(r.lo, nb_v3(-h, -1, -h), 1e-15, "bbox of a turned cube: low corner");
	expect3(r.hi, nb_v3(h, 1, h), 1e-15, "bbox of a turned cube: high corner");
	nb_transform_translate(&t, nb_v3(1, 2, 3));
	r = nb_transform_bbox(&t, b);
	expect3(r.lo, nb_v3(0, 1, 2), 0, "bbox moved");
	struct nb_bbox inf = {nb_v3(-INFINITY, 0, 0), nb_v3(1, 1, 1)};
	r = nb_transform_bbox(&t, inf);
	tap_ok(isinf(r.lo.x) && isinf(r.hi.z) && !isnan(r.lo.y), "infinite bbox stays infinite");
}

/* POV-Ray's Compute_Coordinate_Transform, which cones, cylinders and discs use. */
static void test_coordinate_frame(void)
{
	struct nb_transform t;
	nb_vec3 up = nb_v3_norm(nb_v3(0.2, 1, 0.1)), o = nb_v3(1, 2, 3);
	nb_transform_coordinate_frame(&t, o, up, 0.5, 2.0);
	tap_ok(consistent(&t), "coordinate frame: m * inv = identity");
	expect3(nb_transform_point(&t, nb_v3(0, 0, 1)), nb_v3_madd(o, up, 2.0), 1e-12,
		"canonical z = 1 is origin + length * up");
	nb_vec3 x = nb_v3_sub(nb_transform_point(&t, nb_v3(1, 0, 0)), o);
	tap_ok(fabs(nb_v3_len(x) - 0.5) < 1e-12 && fabs(nb_v3_dot(x, up)) < 1e-12,
	       "canonical x is a radius across the axis");
	nb_transform_coordinate_frame(&t, o, nb_v3(0, 0, -1), 1.0, 1.0);
	expect3(nb_transform_point(&t, nb_v3(0, 0, 1)), nb_v3(1, 2, 2), 1e-15,
		"up within EPSILON of -z: rotation about x by pi");
	/* The rotation by acos(0) keeps cos(pi/2) = 6.1e-17 where an exact frame has 0: the
	 * residue that decides which of two coincident surfaces a ray meets first. */
	nb_transform_coordinate_frame(&t, nb_v3(0, 0, 0), nb_v3(0, 1, 0), 1.0, 1.0);
	double zz = nb_transform_inv_direction(&t, nb_v3(0, 0, 1)).z;
	tap_ok(zz != 0.0 && fabs(zz) < 1e-16, "up = y: POV-Ray's cos(pi/2) residue kept (%g)", zz);
}

int main(void)
{
	test_basic();
	test_rotate();
	test_matrix();
	test_compose_invert();
	test_bbox();
	test_coordinate_frame();
	return tap_done();
}
