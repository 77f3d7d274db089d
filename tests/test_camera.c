/* test_camera.c: primary rays of the perspective and orthographic cameras at corner and centre
 * pixels, against POV-Ray's pixel-centre convention worked out by hand; focal blur's rays
 * through the lens (all meet the unblurred ray on the focal plane) and its sample plan;
 * mesh_camera rays from the faces of a known mesh. */
#include <math.h>

#include "core/arena.h"
#include "render/focal_blur.h"
#include "scene/camera.h"
#include "scene/mesh_camera.h"
#include "scene/shape.h"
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
	nb_camera_default(&c);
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
	nb_camera_default(&c);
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

/* Every lens sample of every pixel passes through the point where the unblurred ray
 * meets the focal plane (at focal_distance along the direction), from an origin on the
 * lens disc (radius aperture / 2 plus the jitter) in the plane of the location. */
static void test_focal_blur(void)
{
	struct nb_camera c;
	struct nb_focal_blur fb;
	nb_camera_default(&c);
	c.location = nb_v3(1, 2, -3);
	c.direction = nb_v3(0, 0, 1.5);
	c.right = nb_v3(4.0 / 3.0, 0, 0);
	c.blur.aperture = 0.8;
	c.blur.samples = 120;
	c.blur.focal_distance = 7.0;
	tap_ok(nb_camera_has_blur(&c) && !nb_camera_shared_origin(&c),
	       "focal blur: on with an aperture, rays no longer share the origin");
	tap_ok(nb_focal_blur_init(&fb, &c) == NB_OK, "focal blur: 120-sample plan");
	tap_ok(fb.batches && fb.batches[0] == 7 && fabs(fb.max_jitter - 0.5 / sqrt(120.0)) < 1e-15,
	       "focal blur: 37-point hexagonal grid first, jitter 0.5/sqrt(n)");
	int in_disc = 1;
	for (int i = 0; i < fb.samples; i++)
		in_disc &= fb.grid[i][0] * fb.grid[i][0] + fb.grid[i][1] * fb.grid[i][1] <= 0.25 + 1e-6;
	tap_ok(in_disc, "focal blur: every lens position lies in the unit-diameter disc");
	int monotone = 1;
	for (int i = 1; i < fb.samples; i++)
		monotone &= fb.threshold[i] > fb.threshold[i - 1];
	tap_ok(monotone && fabs(fb.threshold[fb.samples - 2] - c.blur.variance) < 1e-12,
	       "focal blur: thresholds grow, reaching the variance at n - 1 degrees of freedom");
	double worst = 0.0, widest = 0.0;
	for (int px = 0; px < 160; px += 13)
		for (int py = 0; py < 120; py += 11)
			for (int i = 0; i < fb.samples; i++) {
				struct nb_ray plain, r;
				double dx, dy, lens[2];
				nb_focal_blur_offset(px, py, i, &dx, &dy);
				double x = px + dx, y = py + dy;
				nb_focal_blur_lens(&fb, i, x + 0.5, y - 0.5, lens);
				nb_camera_ray(&c, 160, 120, x, y, &plain);
				nb_camera_ray_lens(&c, 160, 120, x, y, lens, i, &r);
				nb_vec3 off = nb_v3_sub(r.o, c.location);
				/* the point on the focal plane: location + (D + uR + vU) * F / |D| */
				double k = c.blur.focal_distance / nb_v3_dot(plain.d, nb_v3_norm(c.direction));
				nb_vec3 focus = nb_v3_madd(c.location, plain.d, k);
				nb_vec3 to = nb_v3_sub(focus, r.o);
				double miss = nb_v3_len(nb_v3_sub(to, nb_v3_scale(r.d, nb_v3_dot(to, r.d))));
				worst = miss > worst ? miss : worst;
				double w = nb_v3_len(off);
				widest = w > widest ? w : widest;
				if (fabs(nb_v3_dot(off, c.direction)) > 1e-12)
					worst = 1.0;
			}
	tap_ok(worst < 1e-9, "focal blur: every lens ray meets the unblurred one on the focal plane "
	       "(worst miss %.3g)", worst);
	/* lens positions in [-0.5, 0.5] times aperture / 2: a disc of diameter aperture / 2 */
	tap_ok(widest > 0.15 && widest < 0.2 * (1.0 + 4.0 * fb.max_jitter),
	       "focal blur: origins spread over a quarter of the aperture (widest %.3f)", widest);
	nb_focal_blur_release(&fb);
}

/* A two-face mesh seen by mesh_camera distribution type 0: pixel i's ray starts at face
 * i's centroid, moved location.z along its normal, and leaves along the normal (flipped
 * by a negative direction.z); pixels past the last face shoot none. */
static void test_mesh_camera(void)
{
	static const float vert[4][3] = { { 0, 0, 0 }, { 3, 0, 0 }, { 0, 3, 0 }, { 3, 3, 1 } };
	struct nb_mesh_face faces[2] = { { { 0, 1, 2 }, { -1, -1, -1 }, { 0, 0, 0 }, -1, 0, { -1, -1 } },
					  { { 1, 3, 2 }, { -1, -1, -1 }, { 0, 0, 0 }, -1, 0, { -1, -1 } } };
	struct nb_mesh_input in = { .vert = vert, .n_verts = 4, .faces = faces, .n_faces = 2 };
	struct nb_arena arena;
	nb_arena_init(&arena);
	struct nb_mesh *m = nb_mesh_new(&arena, &in);
	struct nb_mesh_camera_mesh mm = { m, NULL };
	struct nb_mesh_camera mc = { .rays_per_pixel = 1, .method = 0, .n_meshes = 1, .meshes = &mm };
	tap_ok(m && nb_mesh_camera_index(&mc, &arena) == 0 && mc.face_end[0] == 2,
	       "mesh camera: two faces indexed");
	struct nb_camera c;
	nb_camera_default(&c);
	c.kind = NB_CAMERA_MESH;
	c.mesh = &mc;
	c.location = nb_v3(0, 0, 0.5);
	struct nb_ray r;
	tap_ok(nb_camera_ray(&c, 2, 2, 0, 0, &r) == 1, "mesh camera: pixel 0 has a ray");
	nb_vec3 n0 = nb_v3_norm(nb_v3_cross(nb_v3(3, 0, 0), nb_v3(0, 3, 0)));
	if (nb_v3_dot(n0, r.d) < 0)
		n0 = nb_v3_scale(n0, -1);
	check_vec(r.d, n0, 1e-7, "mesh camera: face 0's ray leaves along its normal");
	check_vec(r.o, nb_v3_madd(nb_v3(1, 1, 0), n0, 0.5), 1e-6,
		  "mesh camera: face 0's ray starts at its centroid, 0.5 along the normal");
	nb_camera_ray(&c, 2, 2, 1, 0, &r);
	nb_vec3 n1 = nb_v3_norm(nb_v3_cross(nb_v3(0, 3, 1), nb_v3(-3, 3, 0)));
	if (nb_v3_dot(n1, r.d) < 0)
		n1 = nb_v3_scale(n1, -1);
	check_vec(r.d, n1, 1e-7, "mesh camera: face 1's ray leaves along its normal");
	check_vec(r.o, nb_v3_madd(nb_v3(2, 2, 1.0 / 3.0), n1, 0.5), 1e-6,
		  "mesh camera: face 1's ray starts at its centroid");
	/* POV-Ray's y - 0.5 before taking whole pixels: rows 0 and 1 both read face row 0 */
	nb_camera_ray(&c, 2, 3, 0, 1, &r);
	check_vec(r.o, nb_v3_madd(nb_v3(1, 1, 0), n0, 0.5), 1e-6,
		  "mesh camera: pixel row 1 reads the faces of row 0");
	tap_ok(nb_camera_ray(&c, 2, 3, 0, 2, &r) == 0, "mesh camera: row 2 has no face, no ray");
	c.direction = nb_v3(0, 0, -1);
	nb_camera_ray(&c, 2, 2, 0, 0, &r);
	check_vec(r.d, nb_v3_scale(n0, -1), 1e-7, "mesh camera: direction.z < 0 turns the ray round");
	nb_arena_release(&arena);
}

int main(void)
{
	test_perspective();
	test_orthographic();
	test_angular();
	test_focal_blur();
	test_mesh_camera();
	return tap_done();
}
