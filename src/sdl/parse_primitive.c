/* parse_primitive.c: the primitive shapes and their parameters as POV-Ray 3.7 reads them:
 * sphere, box, plane, cylinder, cone, disc, torus, quadric, polygon and prism (and
 * isosurface, whose parameters parse_isosurface.c reads), with
 * POV-Ray's checks for degenerate input and its closing of open polygons and linear prisms.
 * The modifiers after the parameters are parse_object.c's.
 */
#include "scene/shape.h"
#include "sdl/grammar.h"

static int parse_open(struct nb_parser *p, int *open)
{
	struct nb_token t;
	int rc = nb_parser_next(p, &t);
	if (rc == NB_OK) {
		if (nb_tok_is_kw(&t, "open"))
			*open = 1;
		else
			nb_parser_unget(p, &t);
	}
	return rc;
}

static int sphere_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	int rc = nb_expr_vector(p, &o->u.sphere.center);
	if (!rc && !(rc = nb_grammar_comma(p)))
		rc = nb_expr_float(p, &o->u.sphere.radius);
	return rc;
}

static int box_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	nb_vec3 a, b;
	int rc = nb_expr_vector(p, &a);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &b)))
		return rc;
	o->u.box.lo = nb_v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
	o->u.box.hi = nb_v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
	return NB_OK;
}

static int plane_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	nb_vec3 n;
	int rc = nb_expr_vector(p, &n);
	if (rc || (rc = nb_grammar_comma(p)))
		return rc;
	double len = nb_v3_len(n);
	if (len < NB_GRAMMAR_EPSILON)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Degenerate plane normal.");
	/* POV-Ray normalises the normal but keeps the distance as written. */
	o->u.plane.normal = nb_v3_scale(n, 1.0 / len);
	return nb_expr_float(p, &o->u.plane.distance);
}

static int cylinder_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	int rc = nb_expr_vector(p, &o->u.cylinder.base);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &o->u.cylinder.cap)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &o->u.cylinder.radius)) ||
	    (rc = parse_open(p, &o->u.cylinder.open)))
		return rc;
	if (nb_v3_len(nb_v3_sub(o->u.cylinder.cap, o->u.cylinder.base)) < NB_GRAMMAR_EPSILON)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Degenerate cylinder, base point = apex point.");
	return NB_OK;
}

/* POV-Ray's Compute_Cone_Data turns a cone whose radii (nearly) agree into a cylinder. */
static int cone_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	nb_vec3 a, b;
	double ra, rb;
	int open = 0;
	int rc = nb_expr_vector(p, &a);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &ra)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &b)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_float(p, &rb)) || (rc = parse_open(p, &open)))
		return rc;
	if (nb_v3_len(nb_v3_sub(b, a)) < NB_GRAMMAR_EPSILON)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Degenerate cone/cylinder.");
	double big = fmax(ra, rb), small = fmin(ra, rb);
	/* POV-Ray's Compute_Cone_Data (which calls the first point the apex): radii within
	 * EPSILON make a cylinder of the first point's radius; a slope too small makes one of
	 * the larger radius with the larger end first (the ends swapped when the second is the
	 * larger). cone.c builds the canonical frame, whose rounding decides coincident
	 * surfaces, from the second point towards the first, as POV-Ray does. */
	if (fabs(ra - rb) < NB_GRAMMAR_EPSILON || (big - small) * (big - small) / big < NB_GRAMMAR_EPSILON) {
		int swap = !(fabs(ra - rb) < NB_GRAMMAR_EPSILON) && rb > ra;
		o->kind = NB_SHAPE_CYLINDER;
		o->u.cylinder.base = swap ? b : a;
		o->u.cylinder.cap = swap ? a : b;
		o->u.cylinder.radius = fabs(ra - rb) < NB_GRAMMAR_EPSILON ? ra : big;
		o->u.cylinder.open = open;
		return NB_OK;
	}
	o->u.cone.base = a;
	o->u.cone.base_radius = ra;
	o->u.cone.cap = b;
	o->u.cone.cap_radius = rb;
	o->u.cone.open = open;
	return NB_OK;
}

static int disc_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	int yes, rc = nb_expr_vector(p, &o->u.disc.center);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &o->u.disc.normal)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_expr_float(p, &o->u.disc.radius)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_grammar_peek_float(p, &yes)))
		return rc;
	o->u.disc.normal = nb_v3_norm(o->u.disc.normal);
	return yes ? nb_expr_float(p, &o->u.disc.hole_radius) : NB_OK;
}

static int torus_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	/* Stored as written: POV-Ray 3.7.0 accepts negative radii without comment. */
	int rc = nb_expr_float(p, &o->u.torus.major);
	if (!rc && !(rc = nb_grammar_comma(p)))
		rc = nb_expr_float(p, &o->u.torus.minor);
	return rc;
}

static int quadric_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	int rc = nb_expr_vector(p, &o->u.quadric.sq);
	if (rc || (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &o->u.quadric.mixed)) ||
	    (rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &o->u.quadric.lin)) ||
	    (rc = nb_grammar_comma(p)))
		return rc;
	return nb_expr_float(p, &o->u.quadric.k);
}

/* `n, <p1>, ...` with n >= min: n + 1 slots (room for POV-Ray's closing point). */
static int point_count(struct nb_parser *p, const struct nb_token *kw, int min, const char *msg, int *n)
{
	double v;
	int rc = nb_expr_float(p, &v);
	if (rc)
		return rc;
	*n = v > 1e6 ? 1000000 : v < 0 ? 0 : (int)v;
	if (*n < min)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "%s", msg);
	return NB_OK;
}

static int same3(nb_vec3 a, nb_vec3 b)
{
	return fabs(a.x - b.x) < NB_GRAMMAR_EPSILON && fabs(a.y - b.y) < NB_GRAMMAR_EPSILON &&
	       fabs(a.z - b.z) < NB_GRAMMAR_EPSILON;
}

/* POV-Ray's Compute_Polygon: a frame (o; u, v, w) of the points' plane from the first
 * point, the first point apart from it and the first point off that line; the points'
 * (u, v) coordinates are kept and the frame becomes the object's transform. Colinear or
 * non-planar points make a degenerate polygon, which POV-Ray ignores without a message. */
static int polygon_project(struct nb_parser *p, struct nb_object *o, const nb_vec3 *pts, int n)
{
	nb_vec3 org = pts[0], u = nb_v3(0, 0, 0), v = u, w = u;
	int i, degenerate = 0;
	for (i = 1; i < n; i++) {
		u = nb_v3_sub(pts[i], org);
		if (nb_v3_dot(u, u) > NB_GRAMMAR_EPSILON)
			break;
	}
	degenerate |= i == n;
	for (i++; i < n; i++) {
		v = nb_v3_sub(pts[i], org);
		w = nb_v3_cross(u, v);
		if (nb_v3_dot(v, v) > NB_GRAMMAR_EPSILON && nb_v3_dot(w, w) > NB_GRAMMAR_EPSILON)
			break;
	}
	degenerate |= i >= n;
	u = nb_v3_norm(nb_v3_cross(v, w));
	v = nb_v3_norm(nb_v3_cross(w, u));
	w = nb_v3_norm(w);
	double (*q)[2] = nb_arena_alloc(p->arena, (size_t)n * sizeof *q);
	struct nb_transform *t = nb_arena_alloc(p->arena, sizeof *t);
	if (!q || !t)
		return nb_grammar_nomem(p);
	for (i = 0; i < n; i++) {
		nb_vec3 d = nb_v3_sub(pts[i], org);
		if (fabs(nb_v3_dot(d, w)) > 1e-10)
			degenerate = 1;
		q[i][0] = nb_v3_dot(d, u);
		q[i][1] = nb_v3_dot(d, v);
	}
	double m[12] = {u.x, u.y, u.z, v.x, v.y, v.z, w.x, w.y, w.z, org.x, org.y, org.z};
	if (degenerate || nb_transform_matrix(t, m) != 0) {
		o->u.polygon.n = 0;
		o->u.polygon.pts = q;
		return NB_OK;
	}
	o->u.polygon.pts = q;
	o->u.polygon.n = n;
	o->trans = t;
	return NB_OK;
}

static int polygon_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	int n, rc = point_count(p, kw, 3, "Polygon needs at least three points.", &n);
	if (rc)
		return rc;
	nb_vec3 *pts = nb_arena_alloc(p->arena, (size_t)(n + 1) * sizeof *pts);
	if (!pts)
		return nb_grammar_nomem(p);
	for (int i = 0; i < n; i++)
		if ((rc = nb_grammar_comma(p)) || (rc = nb_expr_vector(p, &pts[i])))
			return rc;
	/* A point (almost) equal to the current sub-polygon's first point closes it and the
	 * next point starts another; when the last point does not close one, POV-Ray closes
	 * the last sub-polygon with its first point. */
	nb_vec3 first = pts[0];
	int closed = 0;
	for (int i = 1; i < n; i++) {
		closed = same3(first, pts[i]);
		if (closed && ++i < n)
			first = pts[i];
	}
	if (!closed) {
		nb_parser_warning(p, NULL, "Polygon not closed. Closing it.");
		pts[n++] = first;
	}
	return polygon_project(p, o, pts, n);
}

static int prism_keywords(struct nb_parser *p, struct nb_object *o)
{
	static const char *const splines[] = {"linear_spline", "quadratic_spline", "cubic_spline",
					      "bezier_spline"};
	for (;;) {
		struct nb_token t;
		int rc = nb_parser_next(p, &t), hit = 0;
		if (rc)
			return rc;
		for (int i = 0; i < 4; i++)
			if (nb_tok_is_kw(&t, splines[i])) {
				o->u.prism.spline = i;
				hit = 1;
			}
		if (nb_tok_is_kw(&t, "linear_sweep") || nb_tok_is_kw(&t, "conic_sweep")) {
			o->u.prism.sweep = nb_tok_is_kw(&t, "conic_sweep");
			hit = 1;
		}
		if (!hit) {
			nb_parser_unget(p, &t);
			return NB_OK;
		}
	}
}

/* Whether the curve is closed as POV-Ray's Parse_Prism decides it: each sub-curve must come
 * back to its first point (point 0 for linear splines, 1 for quadratic and cubic ones,
 * after which the control points are skipped); a Bezier curve's segments must join.
 * *first is the index of the last sub-curve's first point. */
static int prism_closed(int sp, double (*pts)[2], int n, int *first)
{
	int closed = 0, i = sp == 0 ? 1 : 2;
	*first = sp == 0 ? 0 : 1;
	if (sp == 3) {
		for (i = 0; i < n; i += 4) {
			const double *q = pts[(i - 1 + n) % n];
			if (fabs(pts[i][0] - q[0]) > NB_GRAMMAR_EPSILON || fabs(pts[i][1] - q[1]) > NB_GRAMMAR_EPSILON)
				return 0;
		}
		return 1;
	}
	for (; i < n; i++) {
		const double *f = pts[*first];
		closed = fabs(f[0] - pts[i][0]) < NB_GRAMMAR_EPSILON && fabs(f[1] - pts[i][1]) < NB_GRAMMAR_EPSILON;
		if (closed) {
			i += sp == 0 ? 1 : sp == 1 ? 2 : 3;
			if (i < n)
				*first = i;
		}
	}
	return closed;
}

/* POV-Ray's Parse_Prism: splines and sweeps, heights (sorted), the point count with its
 * per-spline minimum, 2-D points, `open`; an open linear curve is closed with a warning. */
static int prism_params(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o)
{
	static const int min_points[] = {3, 5, 6, 0};
	static const char *const min_msg[] = {
		"Prism with linear splines must have at least three points.",
		"Prism with quadratic splines must have at least five points.",
		"Prism with cubic splines must have at least six points.", ""};
	double h1, h2;
	int n, first, rc = prism_keywords(p, o);
	if (rc || (rc = nb_expr_float(p, &h1)) || (rc = nb_grammar_comma(p)) ||
	    (rc = nb_expr_float(p, &h2)) || (rc = nb_grammar_comma(p)))
		return rc;
	o->u.prism.height1 = fmin(h1, h2);
	o->u.prism.height2 = fmax(h1, h2);
	int sp = o->u.prism.spline;
	if ((rc = point_count(p, kw, min_points[sp], min_msg[sp], &n)))
		return rc;
	if (sp == 3 && (n & 3) != 0)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "Prism with Bezier splines must have four points per segment.");
	double (*pts)[2] = nb_arena_alloc(p->arena, (size_t)(n + 1) * sizeof *pts);
	if (!pts)
		return nb_grammar_nomem(p);
	for (int i = 0; i < n; i++)
		if ((rc = nb_grammar_comma(p)) || (rc = nb_expr_vector_n(p, 2, pts[i])))
			return rc;
	if ((rc = parse_open(p, &o->u.prism.open)))
		return rc;
	int closed = prism_closed(sp, pts, n, &first);
	if (!closed && sp == 0) {
		nb_parser_warning(p, NULL, "Linear prism not closed. Closing it.");
		pts[n][0] = pts[first][0];
		pts[n][1] = pts[first][1];
		n++;
	} else if (!closed) {
		nb_parser_warning(p, NULL, "Prism not closed. Ignoring it.");
	}
	o->u.prism.pts = pts;
	o->u.prism.n = n;
	const char *msg;
	if (nb_prism_setup(o, p->arena, !closed && sp != 0, &msg) != 0)
		return nb_grammar_error(p, kw, NB_ERR_PARSE, "%s", msg);
	return NB_OK;
}

typedef int (*params_fn)(struct nb_parser *p, const struct nb_token *kw, struct nb_object *o);

static int parse_primitive(struct nb_parser *p, const struct nb_token *kw, enum nb_shape_kind kind,
			   params_fn params, struct nb_grammar_item *it)
{
	struct nb_grammar_object *o;
	int hit, rc = nb_grammar_begin(p, kw);
	if (rc || (rc = nb_grammar_object_id(p, kw, it, &hit)) || hit)
		return rc;
	if (!(o = nb_grammar_object_new(p, kind)))
		return nb_grammar_nomem(p);
	if ((rc = params(p, kw, &o->obj)) || (rc = nb_grammar_object_mods(p, kw, o)))
		return rc;
	it->obj = o;
	it->light = NULL;
	return NB_OK;
}

int nb_grammar_parse_primitive(struct nb_parser *p, const struct nb_token *t, struct nb_grammar_item *out,
			       int *hit)
{
	static const struct { const char *kw; enum nb_shape_kind kind; params_fn fn; } prims[] = {
		{ "sphere", NB_SHAPE_SPHERE, sphere_params },
		{ "box", NB_SHAPE_BOX, box_params },
		{ "plane", NB_SHAPE_PLANE, plane_params },
		{ "cylinder", NB_SHAPE_CYLINDER, cylinder_params },
		{ "cone", NB_SHAPE_CONE, cone_params },
		{ "disc", NB_SHAPE_DISC, disc_params },
		{ "torus", NB_SHAPE_TORUS, torus_params },
		{ "quadric", NB_SHAPE_QUADRIC, quadric_params },
		{ "polygon", NB_SHAPE_POLYGON, polygon_params },
		{ "prism", NB_SHAPE_PRISM, prism_params },
		{ "triangle", NB_SHAPE_TRIANGLE, nb_grammar_triangle_params },
		{ "smooth_triangle", NB_SHAPE_TRIANGLE, nb_grammar_smooth_triangle_params },
		{ "mesh", NB_SHAPE_MESH, nb_grammar_mesh_params },
		{ "mesh2", NB_SHAPE_MESH, nb_grammar_mesh2_params },
		{ "isosurface", NB_SHAPE_ISOSURFACE, nb_grammar_isosurface_params },
		{ "lathe", NB_SHAPE_LATHE, nb_grammar_lathe_params },
		{ "sor", NB_SHAPE_SOR, nb_grammar_sor_params },
		{ "text", NB_SHAPE_UNION, nb_grammar_text_params },
		{ "cubic", NB_SHAPE_POLY, nb_grammar_cubic_params },
		{ "quartic", NB_SHAPE_POLY, nb_grammar_quartic_params },
		{ "poly", NB_SHAPE_POLY, nb_grammar_poly_params },
		{ "polynomial", NB_SHAPE_POLY, nb_grammar_polynomial_params },
		{ "superellipsoid", NB_SHAPE_SUPERELLIPSOID, nb_grammar_superellipsoid_params },
		{ "julia_fractal", NB_SHAPE_JULIA, nb_grammar_julia_params },
		{ "sphere_sweep", NB_SHAPE_SPHERE_SWEEP, nb_grammar_sphere_sweep_params },
		{ "ovus", NB_SHAPE_OVUS, nb_grammar_ovus_params },
		{ "parametric", NB_SHAPE_PARAMETRIC, nb_grammar_parametric_params },
		{ "height_field", NB_SHAPE_HFIELD, nb_grammar_hfield_params },
		{ "bicubic_patch", NB_SHAPE_BICUBIC, nb_grammar_bicubic_params },
	};
	*hit = 1;
	for (size_t i = 0; i < sizeof prims / sizeof prims[0]; i++)
		if (nb_tok_is_kw(t, prims[i].kw))
			return parse_primitive(p, t, prims[i].kind, prims[i].fn, out);
	*hit = 0;
	return NB_OK;
}
