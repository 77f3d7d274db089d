/* camera.c: POV-Ray 3.7's cameras: setting their vectors (the parser's rules for angle,
 * look_at and the orthographic resize) and primary rays (TracePixel::CreateCameraRay). */
#include "scene/camera.h"

#include <math.h>

#include "math/transform.h"
#include "scene/mesh_camera.h"
#include "texture/normal.h"

/* POV-Ray's EPSILON for degenerate camera vectors. */
#define CAMERA_EPSILON 1e-10

void nb_camera_default(struct nb_camera *c)
{
	c->kind = NB_CAMERA_PERSPECTIVE;
	c->location = nb_v3(0, 0, 0);
	c->direction = nb_v3(0, 0, 1);
	c->up = nb_v3(0, 1, 0);
	c->right = nb_v3(1.33, 0, 0);
	c->angle = 90;
	c->h_angle = 360;
	c->v_angle = 180;
	c->blur = (struct nb_camera_blur){ .confidence = 0.9, .variance = 1.0 / 10000.0,
					   .focal_distance = 1.0 };
	c->normal = NULL;
	c->mesh = NULL;
	c->lens_ready = 0;
}

void nb_camera_angle(struct nb_camera *c, double angle)
{
	c->lens_ready = 0;
	double rl = nb_v3_len(c->right);
	c->direction = nb_v3_scale(nb_v3_norm(c->direction), rl / tan(angle * M_PI / 360.0) / 2.0);
}

int nb_camera_look_at(struct nb_camera *c, nb_vec3 sky, nb_vec3 at, int *degenerate)
{
	double dl = nb_v3_len(c->direction), ul = nb_v3_len(c->up), rl = nb_v3_len(c->right);
	double hand = nb_v3_dot(nb_v3_cross(c->up, c->direction), c->right);
	nb_vec3 d = nb_v3_sub(at, c->location), saved = c->right;

	*degenerate = 0;
	c->lens_ready = 0;
	if (nb_v3_dot(d, d) < CAMERA_EPSILON)
		return NB_ERR_INVALID;
	d = nb_v3_norm(d);
	c->right = nb_v3_cross(sky, d);
	if (fabs(c->right.x) < CAMERA_EPSILON && fabs(c->right.y) < CAMERA_EPSILON &&
	    fabs(c->right.z) < CAMERA_EPSILON) {
		*degenerate = 1;
		c->right = saved;
	}
	c->right = nb_v3_norm(c->right);
	c->up = nb_v3_cross(d, c->right);
	c->direction = nb_v3_scale(d, dl);
	c->right = nb_v3_scale(c->right, hand > 0 ? rl : -rl);
	c->up = nb_v3_scale(c->up, ul);
	return NB_OK;
}

void nb_camera_ortho_resize(struct nb_camera *c, nb_vec3 at)
{
	c->lens_ready = 0;
	double k1 = nb_v3_len(nb_v3_sub(at, c->location));
	double k2 = nb_v3_len(c->direction);
	if (k1 > CAMERA_EPSILON && k2 > CAMERA_EPSILON) {
		c->right = nb_v3_scale(c->right, k1 / k2);
		c->up = nb_v3_scale(c->up, k1 / k2);
	}
}

void nb_camera_transform(struct nb_camera *c, const struct nb_transform *t)
{
	c->lens_ready = 0;
	c->location = nb_transform_point(t, c->location);
	c->direction = nb_transform_direction(t, c->direction);
	c->up = nb_transform_direction(t, c->up);
	c->right = nb_transform_direction(t, c->right);
}

int nb_camera_shared_origin(const struct nb_camera *cam)
{
	if (nb_camera_has_blur(cam) || cam->kind == NB_CAMERA_MESH)
		return 0;
	return cam->kind != NB_CAMERA_ORTHOGRAPHIC && cam->kind != NB_CAMERA_CYLINDER_3 &&
	       cam->kind != NB_CAMERA_CYLINDER_4;
}

/* Vector3d::normalize: each component divided by the length (not multiplied by its
 * inverse, which rounds differently). */
static nb_vec3 divide_normalize(nb_vec3 a)
{
	double l = nb_v3_len(a);
	return l != 0 ? nb_v3(a.x / l, a.y / l, a.z / l) : a;
}

static nb_vec3 comb3(double a, nb_vec3 va, double b, nb_vec3 vb, double c, nb_vec3 vc)
{
	return nb_v3(a * va.x + b * vb.x + c * vc.x, a * va.y + b * vb.y + c * vc.y,
		     a * va.z + b * vb.z + c * vc.z);
}

/* p rotated about the axis by angle (radians) as POV-Ray's Compute_Axis_Rotation_Transform
 * and MTransPoint do (the axis normalised by multiplying with the inverse length). */
static nb_vec3 axis_rotate(nb_vec3 axis, double angle, nb_vec3 p)
{
	nb_vec3 a = nb_v3_norm(axis);
	double cosx = cos(angle), sinx = sin(angle);
	double m[3][3] = {
		{a.x * a.x + cosx * (1.0 - a.x * a.x), a.x * a.y * (1.0 - cosx) + a.z * sinx,
		 a.x * a.z * (1.0 - cosx) - a.y * sinx},
		{a.x * a.y * (1.0 - cosx) - a.z * sinx, a.y * a.y + cosx * (1.0 - a.y * a.y),
		 a.y * a.z * (1.0 - cosx) + a.x * sinx},
		{a.x * a.z * (1.0 - cosx) + a.y * sinx, a.y * a.z * (1.0 - cosx) - a.x * sinx,
		 a.z * a.z + cosx * (1.0 - a.z * a.z)}};
	return nb_v3(p.x * m[0][0] + p.y * m[1][0] + p.z * m[2][0],
		     p.x * m[0][1] + p.y * m[1][1] + p.z * m[2][1],
		     p.x * m[0][2] + p.y * m[1][2] + p.z * m[2][2]);
}

/* The fisheye's and omnimax's angle from the image's polar angle, or 0 at the centre. */
static double polar_phi(double x0, double y0, double rad)
{
	if (rad == 0.0)
		return 0.0;
	return x0 < 0.0 ? M_PI - asin(y0 / rad) : asin(y0 / rad);
}

/* The angular cameras (TracePixel::CreateCameraRay of POV-Ray 3.7): px, py are the pixel
 * position moved to the pixel's centre. */
static int angular_ray(const struct nb_camera *cam, int width, int height, double px, double py,
		       struct nb_ray *out, double *nx, double *ny)
{
	const double deg = 0.01745329251994329576; /* POV-Ray's M_PI_180 */
	double lr = nb_v3_len(cam->right), lu = nb_v3_len(cam->up);
	nb_vec3 r = divide_normalize(cam->right), u = divide_normalize(cam->up);
	nb_vec3 d = divide_normalize(cam->direction);
	double x0 = px / width - 0.5, y0 = ((height - 1) - py) / height - 0.5;
	double x1 = 2.0 * px / width - 1.0, y1 = 2.0 * ((height - 1) - py) / height - 1.0;
	double rad, phi, th;
	nb_vec3 dir;
	out->o = cam->location;
	switch (cam->kind) {
	case NB_CAMERA_FISHEYE:
		x1 *= lr;
		y1 *= lu;
		rad = sqrt(x1 * x1 + y1 * y1);
		if (rad > 1.0)
			return 0;
		phi = polar_phi(x1, y1, rad);
		th = rad * cam->angle * 0.00872664625997164788; /* M_PI_360 */
		*nx = phi, *ny = th;
		dir = comb3(cos(phi) * sin(th), r, sin(phi) * sin(th), u, cos(th), d);
		break;
	case NB_CAMERA_OMNIMAX: {
		double aspect = lr / lu;
		if (aspect > 1.0) {
			if (aspect > 1.283458) {
				x1 *= aspect / 1.283458;
				y1 = (y1 - 1.0) / 1.283458 + 1.0;
			} else {
				y1 = (y1 - 1.0) / aspect + 1.0;
			}
		} else {
			y1 /= aspect;
		}
		rad = sqrt(x1 * x1 + y1 * y1);
		if (rad > 1.0)
			return 0;
		phi = polar_phi(x1, y1, rad);
		th = 1.411269 * rad - 0.09439 * rad * rad * rad + 0.25674 * rad * rad * rad * rad * rad;
		/* nothing below 45 degrees under the projection axis */
		if (sin(phi) * sin(th) < tan(135.0 * deg) * cos(th))
			return 0;
		*nx = phi, *ny = th;
		dir = comb3(cos(phi) * sin(th), r, sin(phi) * sin(th), u, cos(th), d);
		break;
	}
	case NB_CAMERA_PANORAMIC: {
		double a = (1.0 - px / width) * M_PI, b = M_PI / 2 * y1, ty;
		if (fabs(M_PI / 2 - fabs(b)) < 1.0e-10)
			ty = b > 0.0 ? 2.0e10 : -2.0e10;
		else
			ty = tan(b);
		/* POV-Ray's panoramic camera keeps right, up and direction as they are */
		*nx = a, *ny = b;
		dir = comb3(cos(a), cam->right, ty, cam->up, sin(a), cam->direction);
		break;
	}
	case NB_CAMERA_ULTRA_WIDE_ANGLE: {
		double a = x0 * (cam->angle * deg), b = y0 * (cam->angle * (lu / lr) * deg);
		*nx = a, *ny = b;
		dir = comb3(sin(a), r, sin(b), u, cos(a) * cos(b), d);
		break;
	}
	case NB_CAMERA_CYLINDER_1:
	case NB_CAMERA_CYLINDER_3: {
		double a = x0 * (cam->angle * deg), h = y0 * lu;
		*nx = a, *ny = h;
		if (cam->kind == NB_CAMERA_CYLINDER_1) {
			dir = comb3(sin(a), r, h, u, cos(a), d);
		} else {
			dir = nb_v3_add(nb_v3_scale(r, sin(a)), nb_v3_scale(d, cos(a)));
			out->o = nb_v3_add(cam->location, nb_v3_scale(u, h));
		}
		break;
	}
	case NB_CAMERA_CYLINDER_2:
	case NB_CAMERA_CYLINDER_4: {
		double b = y0 * (cam->angle * deg), w = x0 * lr;
		*nx = w, *ny = b;
		if (cam->kind == NB_CAMERA_CYLINDER_2) {
			dir = comb3(w, r, sin(b), u, cos(b), d);
		} else {
			dir = nb_v3_add(nb_v3_scale(u, sin(b)), nb_v3_scale(d, cos(b)));
			out->o = nb_v3_add(cam->location, nb_v3_scale(r, w));
		}
		break;
	}
	case NB_CAMERA_SPHERICAL: {
		/* latitude about right, then longitude about up; the vectors as written */
		const double two_pi = 6.283185307179586476925286766560;
		double b = y0 * (cam->v_angle / 360 * two_pi);
		double a = x0 * (cam->h_angle / 360 * two_pi);
		*nx = a, *ny = b;
		dir = axis_rotate(cam->up, a, axis_rotate(cam->right, -b, cam->direction));
		break;
	}
	default:
		return 0;
	}
	out->d = dir;
	return 1;
}

int nb_camera_has_blur(const struct nb_camera *cam)
{
	return cam->blur.aperture != 0.0 && cam->blur.samples > 0;
}

/* TracePixel::JitterCameraRay: the origin moves across the lens in the plane through the
 * location perpendicular to the view ("+" of up x direction and direction x that), and
 * the direction turns back by as much, so the ray still passes where the unblurred one
 * is at the focal distance (measured along the direction). */
static void lens_frame(const struct nb_camera *cam, nb_vec3 *xperp, nb_vec3 *yperp,
		       double *focal)
{
	*xperp = nb_v3_norm(nb_v3_cross(cam->up, cam->direction));
	*yperp = nb_v3_norm(nb_v3_cross(cam->direction, *xperp));
	*focal = cam->blur.focal_distance / nb_v3_len(cam->direction);
}

void nb_camera_prepare(struct nb_camera *cam)
{
	lens_frame(cam, &cam->lens_xperp, &cam->lens_yperp, &cam->lens_focal);
	cam->lens_ready = 1;
}

static void through_lens(const struct nb_camera *cam, const double *lens, struct nb_ray *r)
{
	double radius = cam->blur.aperture * 0.5;
	nb_vec3 xperp = cam->lens_xperp, yperp = cam->lens_yperp;
	double focal = cam->lens_focal;
	if (!cam->lens_ready)
		lens_frame(cam, &xperp, &yperp, &focal);
	double xlen = radius * lens[0], ylen = radius * lens[1];
	nb_vec3 deflection = nb_v3_sub(nb_v3_scale(xperp, xlen), nb_v3_scale(yperp, ylen));
	/* POV-Ray sets the origin from the location for every camera type, orthographic
	 * included (whose rays then all start near the location). */
	r->o = nb_v3_add(cam->location, deflection);
	r->d = nb_v3_norm(nb_v3_sub(nb_v3_scale(r->d, focal), deflection));
}

/* The end of CreateCameraRay: the lens, the camera's normal perturbation (evaluated at
 * the image-plane point (nx, ny, 0) of the camera type) and the final normalisation. */
static void finish_ray(const struct nb_camera *cam, const double *lens, double nx, double ny,
		       struct nb_ray *out)
{
	if (lens)
		through_lens(cam, lens, out);
	if (cam->normal) {
		out->d = nb_v3_norm(out->d);
		out->d = nb_normal_perturb(cam->normal, out->d, nb_v3(nx, ny, 0.0));
	}
	out->d = nb_v3_norm(out->d);
}

int nb_camera_ray(const struct nb_camera *cam, int width, int height, double x, double y,
		  struct nb_ray *out)
{
	return nb_camera_ray_lens(cam, width, height, x, y, NULL, 0, out);
}

int nb_camera_ray_lens(const struct nb_camera *cam, int width, int height, double x, double y,
		       const double *lens, int ray_number, struct nb_ray *out)
{
	/* POV-Ray moves to the pixel centre with x + 0.5 and y - 0.5 and then flips y with
	 * (height - 1 - y); the same operations in the same order keep us bit-compatible with
	 * its image-plane coordinates u, v in [-0.5, 0.5]. */
	double px = x + 0.5;
	double py = y - 0.5;
	double nx = 0.0, ny = 0.0;
	if (cam->kind == NB_CAMERA_MESH)
		return nb_mesh_camera_ray(cam, width, height, px, py, ray_number, out);
	if (cam->kind != NB_CAMERA_PERSPECTIVE && cam->kind != NB_CAMERA_ORTHOGRAPHIC) {
		if (!angular_ray(cam, width, height, px, py, out, &nx, &ny))
			return 0;
		finish_ray(cam, lens, nx, ny, out);
		return 1;
	}
	double u = px / width - 0.5;
	double v = ((height - 1) - py) / height - 0.5;
	/* Summed left to right as POV-Ray's VLinComb3 does: (base + u right) + v up; the other
	 * grouping differs in the last bits, which decides pixels on surfaces where a
	 * pattern jumps (an onion ring on a unit sphere). */
	nb_vec3 ur = nb_v3_scale(cam->right, u), vu = nb_v3_scale(cam->up, v);

	switch (cam->kind) {
	case NB_CAMERA_ORTHOGRAPHIC:
		out->o = nb_v3_add(nb_v3_add(cam->location, ur), vu);
		out->d = cam->direction;
		break;
	case NB_CAMERA_PERSPECTIVE:
	default:
		out->o = cam->location;
		out->d = nb_v3_add(nb_v3_add(cam->direction, ur), vu);
		break;
	}
	finish_ray(cam, lens, u, v, out);
	return 1;
}
