/* focal_blur.h (private to src/render/): POV-Ray 3.7's focal blur (TracePixel's
 * TraceRayWithFocalBlur and FocalBlurData): the lens sample positions fixed per render,
 * the confidence thresholds that stop sampling early, and one blurred camera sample.
 * docs/povray-behaviour.md, "Focal blur".
 */
#ifndef NB_RENDER_FOCAL_BLUR_H
#define NB_RENDER_FOCAL_BLUR_H

#include "scene/camera.h"

/* Read-only while rendering and shared by the workers. */
struct nb_focal_blur {
	int samples, samples_min;
	double max_jitter;   /* the lens jitter's half-width in units of the radius */
	double (*grid)[2];   /* samples lens positions in [-0.5, 0.5]^2 */
	double *threshold;   /* variance bound after i + 1 samples */
	const int *batches;  /* samples per confidence test, ending in 0 (then 4), or NULL */
};

/* Builds the plan for cam (nb_camera_has_blur must hold). Returns NB_OK or NB_ERR_NOMEM;
 * release with nb_focal_blur_release either way. */
int nb_focal_blur_init(struct nb_focal_blur *fb, const struct nb_camera *cam);
void nb_focal_blur_release(struct nb_focal_blur *fb);
/* A box holding every ray origin the plan's lens positions give the camera (location plus
 * up to the aperture's radius times the largest |lens x| + |lens y| along each axis),
 * widened a little. */
struct nb_bbox nb_focal_blur_origin_box(const struct nb_focal_blur *fb,
					const struct nb_camera *cam);

/* Lens position of sample i at image position (x, y) (already moved to the pixel centre as
 * the camera does), in units of the radius, as nb_camera_ray_lens takes it. */
void nb_focal_blur_lens(const struct nb_focal_blur *fb, int i, double x, double y,
			double lens[2]);

/* Sub-pixel offset of sample nr of the pixel sample at (x, y) (POV-Ray's 16 x 16 grid of
 * hashed cells, jittered). */
void nb_focal_blur_offset(double x, double y, int nr, double *dx, double *dy);

#endif
