/* test_camera.c: primary rays of the perspective and orthographic cameras at corner and centre
 * pixels, against POV-Ray's pixel-centre convention worked out by hand. */
#include <math.h>

#include "scene/camera.h"
#include "tap.h"

static void check_vec(nb_vec3 got, nb_vec3 want, double tol, const char *what)
{
	int ok = fabs(got.x - want.x) <= tol && fabs(got.y - want.y) <= tol &&
		 fabs(got.z - want.z) <= tol;
	if (!tap_ok(ok, "%s", what))
		printf("# got <%.17g, %.17g, %.17g>, want <%.17g, %.17g, %.17g>\n", got.x, got.y,
		       got.z, want.x, want.y, want.z);
}

static struct nb_camera default_perspective(void)
{
	struct nb_camera c;
	c.kind = NB_CAMERA_PERSPECTIVE;
	c.location = nb_v3(0, 0, 0);
	c.direction = nb_v3(0, 0, 1);
	c.up = nb_v3(0, 1, 0);
	c.right = nb_v3(1.33, 0, 0);
	return c;
}

static void test_perspective(void)
{
	struct nb_camera c = default_perspective();
	struct nb_ray r;

	/* 4x3 image: pixel (0,0) is centred at u = 0.5/4 - 0.5, v = 0.5 - 0.5/3. */
	nb_camera_ray(&c, 4, 3, 0, 0, &r);
	check_vec(r.o, nb_v3(0, 0, 0), 0, "perspective: rays start at the camera");
	check_vec(r.d, nb_v3_norm(nb_v3(-0.375 * 1.33, 1.0 / 3.0, 1)), 1e-15,
		  "perspective: top-left pixel centre");
	check_vec(r.d, nb_v3_norm(r.d), 1e-15, "perspective: direction is unit length");

	nb_camera_ray(&c, 4, 3, 3, 2, &r);
	check_vec(r.d, nb_v3_norm(nb_v3(0.375 * 1.33, -1.0 / 3.0, 1)), 1e-15,
		  "perspective: bottom-right pixel centre");

	/* An odd-sized image has a pixel centred exactly on the view direction. */
	nb_camera_ray(&c, 5, 5, 2, 2, &r);
	check_vec(r.d, nb_v3(0, 0, 1), 1e-15, "perspective: centre pixel looks along direction");

	/* Camera vectors need not be axis-aligned: a camera turned 90 degrees to the right. */
	c.location = nb_v3(1, 2, 3);
	c.direction = nb_v3(2, 0, 0);
	c.right = nb_v3(0, 0, -1.5);
	c.up = nb_v3(0, 1, 0);
	nb_camera_ray(&c, 2, 2, 0, 1, &r);
	check_vec(r.o, nb_v3(1, 2, 3), 0, "perspective turned: origin");
	check_vec(r.d, nb_v3_norm(nb_v3(2, -0.25, 0.375)), 1e-15,
		  "perspective turned: bottom-left pixel centre");
}

static void test_orthographic(void)
{
	struct nb_camera c;
	struct nb_ray r;
	c.kind = NB_CAMERA_ORTHOGRAPHIC;
	c.location = nb_v3(0, 1, -10);
	c.direction = nb_v3(0, 0, 3);
	c.right = nb_v3(8, 0, 0);
	c.up = nb_v3(0, 6, 0);

	nb_camera_ray(&c, 160, 120, 0, 0, &r);
	check_vec(r.d, nb_v3(0, 0, 1), 0, "orthographic: direction is the unit view direction");
	check_vec(r.o, nb_v3(8 * (0.5 / 160 - 0.5), 1 + 6 * (0.5 - 0.5 / 120), -10), 1e-14,
		  "orthographic: top-left pixel origin");

	nb_camera_ray(&c, 160, 120, 159, 119, &r);
	check_vec(r.o, nb_v3(8 * (0.5 - 0.5 / 160), 1 - 6 * (0.5 - 0.5 / 120), -10), 1e-14,
		  "orthographic: bottom-right pixel origin");
	check_vec(r.d, nb_v3(0, 0, 1), 0, "orthographic: all rays are parallel");

	nb_camera_ray(&c, 161, 121, 80, 60, &r);
	check_vec(r.o, nb_v3(0, 1, -10), 1e-15, "orthographic: centre pixel starts at location");
}

/* The angular cameras against their definitions: a fisheye of angle A maps the radius r of
 * the image's unit circle to the angle r * A / 2 from the view axis; a panoramic camera's
 * columns are longitudes over 180 degrees; a spherical camera's over h_angle. */
static void test_angular(void)
{
	struct nb_camera c;
	struct nb_ray r;
	nb_camera_default(&c);
	c.right = nb_v3(1, 0, 0); /* a square image: the unit circle touches the edges */
	c.kind = NB_CAMERA_FISHEYE;
	c.angle = 180;
	tap_ok(nb_camera_ray(&c, 101, 101, 50, 50, &r) == 1, "fisheye: the centre has a ray");
	check_vec(r.d, nb_v3(0, 0, 1), 1e-12, "fisheye: the centre looks along direction");
	tap_ok(nb_camera_ray(&c, 101, 101, 0, 0, &r) == 0, "fisheye: a corner is outside the circle");
	/* the pixel centre at x = 100 of 101 lies at radius 2 * 100.5 / 101 - 1 */
	nb_camera_ray(&c, 101, 101, 100, 50, &r);
	double rad = 2.0 * 100.5 / 101 - 1, th = rad * M_PI / 2;
	check_vec(r.d, nb_v3(sin(th), 0, cos(th)), 1e-9, "fisheye: radius to angle, rad * angle / 2");
	c.kind = NB_CAMERA_PANORAMIC;
	nb_camera_ray(&c, 100, 50, 49.5, 24.5, &r);
	check_vec(r.d, nb_v3(0, 0, 1), 1e-9, "panoramic: the middle looks along direction");
	nb_camera_ray(&c, 100, 50, -0.5, 24.5, &r);
	check_vec(r.d, nb_v3(-1, 0, 0), 1e-9, "panoramic: the left edge looks 90 degrees left");
	c.kind = NB_CAMERA_SPHERICAL;
	c.h_angle = 360;
	c.v_angle = 180;
	nb_camera_ray(&c, 100, 50, 74.5, 24.5, &r);
	check_vec(r.d, nb_v3(1, 0, 0), 1e-9, "spherical: three quarters across is 90 degrees right");
	c.kind = NB_CAMERA_CYLINDER_3;
	c.angle = 180;
	nb_camera_ray(&c, 100, 50, 49.5, -0.5, &r);
	check_vec(r.o, nb_v3(0, 0.5, 0), 1e-12, "cylinder 3: the top row starts half an up higher");
	tap_ok(!nb_camera_shared_origin(&c), "cylinder 3: its rays do not share an origin");
}

int main(void)
{
	test_perspective();
	test_orthographic();
	test_angular();
	return tap_done();
}
