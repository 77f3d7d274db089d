/* mesh_camera.h: POV-Ray 3.7's mesh_camera: primary rays that start on the faces of
 * meshes and leave along their normals (TracePixel::CreateCameraRay, MESH_CAMERA), one
 * face per pixel (distribution types 0, 1 and 2) or looked up by the faces' uv
 * coordinates (type 3). Built by the grammar (parse_camera.c), read by the renderer
 * through nb_camera_ray_lens. docs/povray-behaviour.md, "mesh_camera".
 */
#ifndef NB_SCENE_MESH_CAMERA_H
#define NB_SCENE_MESH_CAMERA_H

#include <stdint.h>

#include "math/vec.h"

struct nb_camera;
struct nb_mesh;
struct nb_arena;

/* One mesh of the camera: its shared geometry and its object-to-world transform (NULL =
 * identity). */
struct nb_mesh_camera_mesh {
	const struct nb_mesh *data;
	const struct nb_transform *trans;
};

/* Everything in the scene's arena. */
struct nb_mesh_camera {
	int rays_per_pixel;     /* >= 1 */
	int method;             /* distribution type 0..3 */
	int smooth;             /* type 3: interpolated vertex normals */
	double max_distance;    /* 0 = unlimited */
	int n_meshes;
	struct nb_mesh_camera_mesh *meshes;
	unsigned *face_end;     /* running face counts: faces of meshes 0..i */
	/* type 3: bit f of word f/32 of u_xref[i] (v_xref[i]) is set when face f's uv
	 * bounding box meets the column u in [i/10, (i+1)/10) (row in v). */
	int words;
	uint32_t *u_xref[10], *v_xref[10];
};

/* Fills the face counts and, for type 3, the uv index. Returns 0, or -1 out of memory. */
int nb_mesh_camera_index(struct nb_mesh_camera *mc, struct nb_arena *arena);

/* Number of faces of mesh `data`. */
int nb_mesh_camera_faces(const struct nb_mesh *data);

/* The ray of pixel position (px, py) (already moved to the pixel centre as POV-Ray does:
 * x + 0.5, y - 0.5) for ray_number; returns 0 where the camera shoots no ray. The origin
 * moves cam->location.z along the face normal and the direction flips when
 * cam->direction.z < -1e-10. Unit direction. */
int nb_mesh_camera_ray(const struct nb_camera *cam, int width, int height, double px,
		       double py, int ray_number, struct nb_ray *out);

#endif
