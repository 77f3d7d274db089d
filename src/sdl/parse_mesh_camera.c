/* parse_mesh_camera.c: `mesh_camera { rays_per_pixel, distribution_type [, max_distance]
 * mesh { } ... [smooth] }` (POV-Ray's Parse_Mesh_Camera) with its checks and messages. */
#include "scene/mesh_camera.h"
#include "sdl/grammar.h"

/* Meshes are few; the array doubles as it grows. */
static int push_mesh(struct nb_parser *p, struct nb_mesh_camera *mc, int *cap,
		     const struct nb_object *o)
{
	if (mc->n_meshes == *cap) {
		int n = *cap ? *cap * 2 : 8;
		struct nb_mesh_camera_mesh *m = nb_arena_alloc(p->arena, (size_t)n * sizeof *m);
		if (!m)
			return nb_grammar_nomem(p);
		for (int i = 0; i < mc->n_meshes; i++)
			m[i] = mc->meshes[i];
		mc->meshes = m;
		*cap = n;
	}
	mc->meshes[mc->n_meshes].data = o->u.mesh.data;
	mc->meshes[mc->n_meshes].trans = o->trans;
	mc->n_meshes++;
	return NB_OK;
}

static int parse_numbers(struct nb_parser *p, const struct nb_token *kw, struct nb_mesh_camera *mc)
{
	double v;
	int rc = nb_expr_float(p, &v);
	if (rc)
		return rc;
	mc->rays_per_pixel = (int)(unsigned)v;
	if (mc->rays_per_pixel == 0)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Rays per pixel may not be 0");
	/* POV-Ray reads the numbers without commas between them (one would end the block). */
	if ((rc = nb_expr_float(p, &v)))
		return rc;
	if (v < 0 || v >= 4)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Unrecognized distribution method");
	mc->method = (int)v;
	if (mc->method >= 2 && mc->rays_per_pixel != 1)
		return nb_grammar_error(p, kw, NB_ERR_PARSE,
					"Rays per pixel must be 1 for distribution method #2 or #3");
	return nb_grammar_allow_float(p, 0.0, &mc->max_distance);
}

int nb_grammar_parse_mesh_camera(struct nb_parser *p, const struct nb_token *kw,
				 struct nb_camera_decl *c)
{
	struct nb_mesh_camera *mc = nb_arena_alloc(p->arena, sizeof *mc);
	struct nb_token t;
	int rc, cap = 0;
	if (!mc)
		return nb_grammar_nomem(p);
	*mc = (struct nb_mesh_camera){ 0 };
	if ((rc = nb_grammar_begin(p, kw)) || (rc = parse_numbers(p, kw, mc)))
		return rc;
	for (;;) {
		struct nb_grammar_item it = { 0 };
		int hit;
		if ((rc = nb_parser_next(p, &t)))
			return rc;
		if (!nb_tok_is_kw(&t, "mesh") && !nb_tok_is_kw(&t, "mesh2"))
			break;
		if ((rc = nb_grammar_parse_item(p, &t, &it, &hit, 1)))
			return rc;
		if (!it.obj || it.obj->obj.kind != NB_SHAPE_MESH)
			return nb_parser_expected(p, &t, "mesh or mesh2");
		if ((rc = push_mesh(p, mc, &cap, &it.obj->obj)))
			return rc;
	}
	if (nb_tok_is_kw(&t, "smooth")) {
		mc->smooth = 1;
		if (mc->method != 3)
			return nb_grammar_error(p, &t, NB_ERR_PARSE,
						"Smooth can only be used with distribution method #3");
		if ((rc = nb_parser_next(p, &t)))
			return rc;
	}
	if (!nb_tok_is_punct(&t, '}'))
		return nb_grammar_end_error(p, kw, &t);
	if (mc->n_meshes == 0)
		return nb_parser_expected(p, &t, "mesh or mesh2");
	if (mc->method == 0 && mc->rays_per_pixel > mc->n_meshes)
		return nb_grammar_error(p, kw, NB_ERR_PARSE,
					"Rays per pixel must be <= number of meshes for distribution method #0");
	if (mc->method == 3 && mc->n_meshes > 1)
		nb_parser_warning(p, kw, "Additional meshes after the first are ignored for "
				  "distribution method #3");
	if (mc->max_distance != 0.0)
		return nb_grammar_error(p, kw, NB_ERR_UNSUPPORTED,
					"mesh_camera's max_distance is not supported yet");
	if (nb_mesh_camera_index(mc, p->arena) != 0)
		return nb_grammar_nomem(p);
	c->cam.kind = NB_CAMERA_MESH;
	c->cam.mesh = mc;
	return NB_OK;
}
