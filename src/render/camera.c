/* camera.c: primary rays for the perspective and orthographic cameras, as POV-Ray 3.7 places
 * them (TracePixel::CreateCameraRay). */
#include "render/render_int.h"

void nb_camera_ray(const struct nb_camera *cam, int width, int height, double x, double y,
		   struct nb_ray *out)
{
	/* POV-Ray moves to the pixel centre with x + 0.5 and y - 0.5 and then flips y with
	 * (height - 1 - y); the same operations in the same order keep us bit-compatible with
	 * its image-plane coordinates u, v in [-0.5, 0.5]. */
	double px = x + 0.5;
	double py = y - 0.5;
	double u = px / width - 0.5;
	double v = ((height - 1) - py) / height - 0.5;
	nb_vec3 offset = nb_v3_add(nb_v3_scale(cam->right, u), nb_v3_scale(cam->up, v));

	switch (cam->kind) {
	case NB_CAMERA_ORTHOGRAPHIC:
		out->o = nb_v3_add(cam->location, offset);
		out->d = nb_v3_norm(cam->direction);
		break;
	case NB_CAMERA_PERSPECTIVE:
	default:
		out->o = cam->location;
		out->d = nb_v3_norm(nb_v3_add(cam->direction, offset));
		break;
	}
}
