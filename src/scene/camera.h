/* camera.h: POV-Ray 3.7's perspective and orthographic cameras: their vectors from
 * location, look_at, angle and sky, as POV-Ray's parser sets them, and the primary ray
 * through an image position (TracePixel::CreateCameraRay). Included by the grammar
 * (parse_camera.c), the scene builder (build.c) and the renderer.
 */
#ifndef NB_SCENE_CAMERA_H
#define NB_SCENE_CAMERA_H

#include "math/vec.h"
#include "nimbus/scene.h"

struct nb_normal;
struct nb_pigment;
struct nb_mesh_camera;

/* Focal blur (docs/povray-behaviour.md, "Focal blur"): on when aperture != 0 and samples > 0.
 * focal_distance is POV-Ray's: the distance from the location to focal_point measured
 * before the camera's transforms, or the direction's length when no focal_point was
 * given (1 when that is 0). */
struct nb_camera_blur {
	double aperture;        /* 0 = no blur */
	int samples, samples_min; /* blur_samples [min,] max; min 0 = none */
	double confidence;      /* default 0.9 */
	double variance;        /* default 1/10000 */
	double focal_distance;
	const struct nb_pigment *bokeh; /* NULL: POV-Ray's hexagonal grids */
};

/* Final camera vectors. A primary ray through image coordinates (u, v) in [-0.5, 0.5] (u to
 * the right, v up) is: perspective: origin = location, direction = direction + u*right +
 * v*up; orthographic: origin = location + u*right + v*up, direction = direction. The other
 * types map the image to angles (docs/povray-behaviour.md, "Cameras"): `angle` (degrees,
 * default 90) is their field of view, and the spherical camera's h_angle and v_angle
 * (default 360 and 180). */
struct nb_camera {
	enum nb_camera_kind kind;
	nb_vec3 location, direction, up, right;
	double angle, h_angle, v_angle;
	struct nb_camera_blur blur;
	/* `normal { }` perturbing every primary ray (NULL: none); in the scene's arena. */
	const struct nb_normal *normal;
	/* mesh_camera's meshes and settings (NULL unless kind is NB_CAMERA_MESH). */
	const struct nb_mesh_camera *mesh;
	/* The lens frame focal blur uses for every sample (the two unit vectors perpendicular
	 * to the view and the focal distance in direction lengths), filled by
	 * nb_camera_prepare; lens_ready 0: through_lens works them out per ray. */
	nb_vec3 lens_xperp, lens_yperp;
	double lens_focal;
	int lens_ready;
};

/* POV-Ray's default camera: at the origin looking along +z, direction <0,0,1>, up y and
 * right <1.33,0,0> (POV-Ray 3.7 keeps 1.33 whatever the image's aspect ratio: a 1600x1200
 * render puts an edge at x = 6.6 on the plane z = 10 on column 1594, not 1592). */
void nb_camera_default(struct nb_camera *c);
/* `angle`: the direction's length becomes |right| / (2 tan(angle/2)), angle in degrees. */
void nb_camera_angle(struct nb_camera *c, double angle);
/* `look_at`: direction, up and right turn towards `at` with `sky` up, keeping their lengths
 * and the handedness of right. Returns NB_ERR_INVALID (camera unchanged) when at is the
 * location; *degenerate is set when sky is parallel to the view, in which case right keeps
 * its direction (POV-Ray warns). */
int nb_camera_look_at(struct nb_camera *c, nb_vec3 sky, nb_vec3 at, int *degenerate);
/* An orthographic camera sees the area the perspective one would at the look_at point: up
 * and right scale by |at - location| / |direction|. */
void nb_camera_ortho_resize(struct nb_camera *c, nb_vec3 at);
/* Moves the camera by t (location, direction, up and right). */
void nb_camera_transform(struct nb_camera *c, const struct nb_transform *t);

/* The camera ray for image position (x, y) of a width x height image, row 0 at the top:
 * integer x, y give the ray through the centre of that pixel, as POV-Ray shoots it without
 * anti-aliasing (fractional values address sub-pixel positions). The direction is unit
 * length; for orthographic cameras (and cylinder 3 and 4) the origin moves across the
 * image instead. Returns 0 where the camera sees nothing (outside a fisheye's or omnimax's
 * circle): POV-Ray traces no ray there and the pixel is black and fully transparent. */
int nb_camera_ray(const struct nb_camera *cam, int width, int height, double x, double y,
		  struct nb_ray *out);

/* The same ray seen through a point of the lens: `lens` (two numbers, in units of the
 * aperture's radius, NULL for none) moves the origin across the lens, perpendicular to the
 * view, and turns the direction so that it still meets the unblurred ray at the focal
 * distance (TracePixel::JitterCameraRay). ray_number picks a mesh camera's mesh. */
int nb_camera_ray_lens(const struct nb_camera *cam, int width, int height, double x, double y,
		       const double *lens, int ray_number, struct nb_ray *out);

/* Works out the camera's per-render constants (the lens frame above); nb_scene_prepare
 * calls it after the camera's last change. */
void nb_camera_prepare(struct nb_camera *cam);

/* Whether focal blur is on. */
int nb_camera_has_blur(const struct nb_camera *cam);

/* Whether every primary ray of the camera starts at its location (so the interiors the
 * camera is in can be found once). */
int nb_camera_shared_origin(const struct nb_camera *cam);

#endif
