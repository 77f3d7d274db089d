/* blob.c: POV-Ray 3.7's blob (see blob.h): building the elements from the components as
 * written, the field, the inside test, the normal from the field's gradient, the bounds,
 * and the texture blend. The ray intersection is blob_ray.c's.
 *
 * With `hierarchy` (POV-Ray's default) POV-Ray looks elements up through a tree of
 * bounding spheres, so an element counts only where its own bounding sphere says it can;
 * the bounding sphere of a transformed element is a little odd (blob.h), and where it is
 * too small POV-Ray cuts the element off. nimbus keeps the spheres and tests them per
 * element, which gives the same elements whatever the tree, and finds the candidates
 * through a box tree of its own over the spheres (docs/povray-behaviour.md, "Blobs").
 */
#include "scene/blob.h"

#include <math.h>
#include <string.h>

#include "scene/shape_int.h"

/* ---- components ---- */

int nb_blob_component_move(struct nb_blob_component *c, const char *kw,
			   const struct nb_transform *t, struct nb_arena *arena)
{
	int similar = !strcmp(kw, "translate") || !strcmp(kw, "rotate");
	if (!strcmp(kw, "scale") && t->m[0][0] == t->m[1][1] && t->m[0][0] == t->m[2][2])
		similar = 2;
	if (!c->trans && similar) {
		/* A sphere stays a sphere: its centre moves, a scale scales its radius. */
		c->center = nb_transform_point(t, c->center);
		if (similar == 2)
			c->radius2 *= t->m[0][0] * t->m[0][0];
		return 0;
	}
	struct nb_transform *r = nb_arena_alloc(arena, sizeof *r);
	if (!r)
		return -1;
	if (c->trans)
		nb_transform_compose(r, c->trans, t);
	else
		*r = *t;
	c->trans = r;
	return 0;
}

/* Rotation by `angle` radians about unit axis a, the same matrix as
 * nb_transform_axis_rotate without its trip through degrees. */
static void axis_rotation(struct nb_transform *t, nb_vec3 a, double angle)
{
	double c = cos(angle), s = sin(angle), k = 1.0 - c;
	double m[3][3] = {
		{a.x * a.x * k + c, a.x * a.y * k - a.z * s, a.x * a.z * k + a.y * s},
		{a.y * a.x * k + a.z * s, a.y * a.y * k + c, a.y * a.z * k - a.x * s},
		{a.z * a.x * k - a.y * s, a.z * a.y * k + a.x * s, a.z * a.z * k + c},
	};
	nb_transform_identity(t);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			t->m[i][j] = m[i][j];
			t->inv[j][i] = m[i][j];
		}
}

int nb_blob_component_cylinder(struct nb_blob_component *c, nb_vec3 base, nb_vec3 apex,
			       struct nb_arena *arena)
{
	nb_vec3 axis = nb_v3_sub(apex, base);
	c->cylinder = 1;
	c->len = nb_v3_len(axis);
	axis = nb_v3(axis.x / c->len, axis.y / c->len, axis.z / c->len);
	/* POV-Ray's Compute_Coordinate_Transform: the local z axis turned onto the axis about
	 * z x axis, then moved to the base. */
	nb_vec3 about;
	if (fabs(axis.z) > 1.0 - NB_EPSILON) {
		about = nb_v3(1, 0, 0);
		axis.z = axis.z < 0.0 ? -1.0 : 1.0;
	} else {
		about = nb_v3_norm(nb_v3(-axis.y, axis.x, 0.0));
	}
	struct nb_transform *r = nb_arena_alloc(arena, sizeof *r), move;
	if (!r)
		return -1;
	axis_rotation(r, about, acos(axis.z));
	nb_transform_translate(&move, base);
	nb_transform_compose(r, r, &move);
	c->trans = r;
	return 0;
}

/* POV-Ray's bounding sphere of an element: for a transformed one, the transformed centre
 * and the largest side of the box around the image of the cube [0, r]^3. */
static void bounding_sphere(struct nb_blob_element *e)
{
	nb_vec3 c = e->o;
	double r2 = e->rad2;
	switch (e->kind) {
	case NB_BLOB_SPHERE:
	case NB_BLOB_ELLIPSOID: break;
	case NB_BLOB_BASE: c = nb_v3(0, 0, 0); break;
	case NB_BLOB_APEX: c = nb_v3(0, 0, e->len); break;
	case NB_BLOB_CYLINDER:
		c = nb_v3(0, 0, 0.5 * e->len);
		r2 = e->rad2 + 0.25 * e->len * e->len;
		break;
	}
	if (e->trans) {
		double r = sqrt(r2), side = 0.0;
		c = nb_transform_point(e->trans, c);
		for (int k = 0; k < 3; k++) {
			const double *m = e->trans->m[k];
			side = fmax(side, r * (fabs(m[0]) + fabs(m[1]) + fabs(m[2])));
		}
		r2 = side * side + NB_EPSILON;
	}
	e->bc = c;
	e->br2 = r2;
}

static void element_init(struct nb_blob_element *e, enum nb_blob_kind kind, int comp,
			 const struct nb_blob_component *c)
{
	e->kind = kind;
	e->comp = comp;
	e->rad2 = c->radius2;
	e->len = c->len;
	e->o = c->center;
	e->trans = c->trans;
	e->c0 = c->strength / (c->radius2 * c->radius2);
	e->c1 = -(2.0 * c->strength) / c->radius2;
	e->c2 = c->strength;
	bounding_sphere(e);
}

/* ---- the box tree ---- */

static struct nb_bbox sphere_box(const struct nb_blob_element *e)
{
	double r = sqrt(e->br2) * (1.0 + 1e-12) + 1e-12;
	nb_vec3 h = nb_v3(r, r, r);
	struct nb_bbox s = {nb_v3_sub(e->bc, h), nb_v3_add(e->bc, h)};
	return s;
}

struct tree_build {
	const struct nb_blob *b;
	struct nb_blob_node *nodes;
	int *order, n_nodes;
};

/* Node `at` over order[first .. first + count - 1]: split at the median of the sphere
 * centres along the widest axis until leaves hold 4 or the depth runs out. */
static void build_node(struct tree_build *tb, int at, int first, int count, int depth)
{
	struct nb_blob_node *node = &tb->nodes[at];
	struct nb_bbox box = nb_bbox_empty(), cen = nb_bbox_empty();
	for (int i = first; i < first + count; i++) {
		const struct nb_blob_element *e = &tb->b->e[tb->order[i]];
		struct nb_bbox c = {e->bc, e->bc};
		box = nb_bbox_union(box, sphere_box(e));
		cen = nb_bbox_union(cen, c);
	}
	node->box = box;
	node->first = first;
	node->count = count;
	if (count <= 4 || depth >= NB_BLOB_TREE_DEPTH - 2)
		return;
	nb_vec3 ext = nb_v3_sub(cen.hi, cen.lo);
	int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
	/* Insertion sort on the axis: trees are built once, from modest counts. */
	for (int i = first + 1; i < first + count; i++) {
		int k = tb->order[i], j = i;
		double v = nb_v3_get(tb->b->e[k].bc, axis);
		while (j > first && nb_v3_get(tb->b->e[tb->order[j - 1]].bc, axis) > v) {
			tb->order[j] = tb->order[j - 1];
			j--;
		}
		tb->order[j] = k;
	}
	int half = count / 2, child = tb->n_nodes;
	tb->n_nodes += 2;
	node->first = child;
	node->count = 0;
	build_node(tb, child, first, half, depth + 1);
	build_node(tb, child + 1, first + half, count - half, depth + 1);
}

static int build_tree(struct nb_blob *b, struct nb_arena *arena)
{
	struct tree_build tb = {b, nb_arena_alloc(arena, (size_t)(2 * b->n) * sizeof *tb.nodes),
				nb_arena_alloc(arena, (size_t)b->n * sizeof *tb.order), 1};
	if (!tb.nodes || !tb.order)
		return -1;
	for (int i = 0; i < b->n; i++)
		tb.order[i] = i;
	build_node(&tb, 0, 0, b->n, 0);
	b->nodes = tb.nodes;
	b->order = tb.order;
	return 0;
}

struct nb_blob *nb_blob_new(struct nb_arena *arena, double threshold,
			    const struct nb_blob_component *comps, int n)
{
	struct nb_blob *b = nb_arena_alloc(arena, sizeof *b);
	int count = n;
	for (int i = 0; i < n; i++)
		count += comps[i].cylinder ? 2 : 0;
	if (!b || !(b->e = nb_arena_alloc(arena, (size_t)count * sizeof *b->e)))
		return NULL;
	b->threshold = threshold;
	b->n_components = n;
	b->n = count;
	/* POV-Ray keeps the components in a list it builds by prepending. */
	struct nb_blob_element *e = b->e;
	for (int i = n - 1; i >= 0; i--) {
		const struct nb_blob_component *c = &comps[i];
		if (!c->cylinder) {
			element_init(e++, c->trans ? NB_BLOB_ELLIPSOID : NB_BLOB_SPHERE, i, c);
			continue;
		}
		element_init(e++, NB_BLOB_CYLINDER, i, c);
		element_init(e++, NB_BLOB_BASE, i, c);
		element_init(e++, NB_BLOB_APEX, i, c);
	}
	struct nb_bbox box = nb_bbox_empty();
	for (int i = 0; i < count; i++) {
		if (!(b->e[i].c2 > 0.0))
			continue;
		double r = sqrt(b->e[i].br2);
		nb_vec3 h = nb_v3(r, r, r);
		struct nb_bbox s = {nb_v3_sub(b->e[i].bc, h), nb_v3_add(b->e[i].bc, h)};
		box = nb_bbox_union(box, s);
	}
	b->bounds = box;
	b->nodes = NULL;
	b->order = NULL;
	if (count > NB_BLOB_TREE_MIN && build_tree(b, arena) != 0)
		return NULL;
	return b;
}

/* ---- the field ---- */

/* Whether the element may count at blob-space point p (its bounding sphere holds p). */
static int near(const struct nb_blob_element *e, nb_vec3 p, int hierarchy)
{
	if (!hierarchy)
		return 1;
	nb_vec3 v = nb_v3_sub(p, e->bc);
	return nb_v3_dot(v, v) <= e->br2;
}

static int in_box(const struct nb_bbox *b, nb_vec3 p)
{
	return p.x >= b->lo.x && p.x <= b->hi.x && p.y >= b->lo.y && p.y <= b->hi.y &&
	       p.z >= b->lo.z && p.z <= b->hi.z;
}

typedef void near_fn(const struct nb_blob_element *e, nb_vec3 p, void *user);

/* fn for every element that counts at p: all of them without `hierarchy`, else those whose
 * bounding sphere holds p (found through the box tree when there is one). */
static void near_point(const struct nb_blob *b, nb_vec3 p, int hierarchy, near_fn *fn, void *user)
{
	if (!hierarchy || !b->nodes) {
		for (int i = 0; i < b->n; i++)
			if (near(&b->e[i], p, hierarchy))
				fn(&b->e[i], p, user);
		return;
	}
	int stack[NB_BLOB_TREE_DEPTH], n = 0;
	stack[n++] = 0;
	while (n > 0) {
		const struct nb_blob_node *node = &b->nodes[stack[--n]];
		if (!in_box(&node->box, p))
			continue;
		if (node->count == 0) {
			stack[n++] = node->first + 1;
			stack[n++] = node->first;
			continue;
		}
		for (int i = node->first; i < node->first + node->count; i++) {
			const struct nb_blob_element *e = &b->e[b->order[i]];
			if (near(e, p, 1))
				fn(e, p, user);
		}
	}
}

static double element_field(const struct nb_blob_element *e, nb_vec3 p)
{
	nb_vec3 q = e->trans ? nb_transform_inv_point(e->trans, p) : p;
	double d;
	switch (e->kind) {
	case NB_BLOB_SPHERE:
	case NB_BLOB_ELLIPSOID:
		q = nb_v3_sub(q, e->o);
		d = nb_v3_dot(q, q);
		return d < e->rad2 ? d * (d * e->c0 + e->c1) + e->c2 : 0.0;
	case NB_BLOB_BASE:
		if (!(q.z <= 0.0))
			return 0.0;
		break;
	case NB_BLOB_APEX:
		q.z -= e->len;
		if (!(q.z >= 0.0))
			return 0.0;
		break;
	case NB_BLOB_CYLINDER:
		if (!(q.z >= 0.0 && q.z <= e->len))
			return 0.0;
		d = q.x * q.x + q.y * q.y;
		return d <= e->rad2 ? d * (d * e->c0 + e->c1) + e->c2 : 0.0;
	}
	d = nb_v3_dot(q, q);
	return d <= e->rad2 ? d * (d * e->c0 + e->c1) + e->c2 : 0.0;
}

static void add_field(const struct nb_blob_element *e, nb_vec3 p, void *user)
{
	*(double *)user += element_field(e, p);
}

double nb_blob_field(const struct nb_blob *b, nb_vec3 p, int hierarchy)
{
	double f = 0.0;
	near_point(b, p, hierarchy, add_field, &f);
	return f;
}

int nb_blob_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	const struct nb_blob *b = o->u.blob.data;
	double f = nb_blob_field(b, nb_shape_local_point(o, p), o->u.blob.hierarchy);
	int in = f > b->threshold - 1.0e-6;
	return in != !!inv;
}

/* ---- the normal ---- */

/* Adds the element's part of minus half the gradient at p (blob space) to *n. */
static void element_normal(const struct nb_blob_element *e, nb_vec3 p, void *user)
{
	nb_vec3 *n = user;
	nb_vec3 q = e->trans ? nb_transform_inv_point(e->trans, p) : p;
	double d;
	switch (e->kind) {
	case NB_BLOB_SPHERE:
	case NB_BLOB_ELLIPSOID: q = nb_v3_sub(q, e->o); break;
	case NB_BLOB_BASE:
		if (!(q.z <= 0.0))
			return;
		break;
	case NB_BLOB_APEX:
		q.z -= e->len;
		if (!(q.z >= 0.0))
			return;
		break;
	case NB_BLOB_CYLINDER:
		if (!(q.z >= 0.0 && q.z <= e->len))
			return;
		d = q.x * q.x + q.y * q.y;
		if (!(d <= e->rad2))
			return;
		q.z = 0.0;
		q = nb_transform_normal(e->trans, q);
		*n = nb_v3_madd(*n, q, -2.0 * e->c0 * d - e->c1);
		return;
	}
	d = nb_v3_dot(q, q);
	if (!(d <= e->rad2))
		return;
	if (e->trans)
		q = nb_transform_normal(e->trans, q);
	*n = nb_v3_madd(*n, q, -2.0 * e->c0 * d - e->c1);
}

static nb_vec3 divided(nb_vec3 v, double s)
{
	return nb_v3(v.x / s, v.y / s, v.z / s);
}

nb_vec3 nb_blob_normal(const struct nb_object *o, const struct nb_isect *h)
{
	const struct nb_blob *b = o->u.blob.data;
	nb_vec3 p = nb_shape_local_point(o, h->p), n = nb_v3(0, 0, 0);
	near_point(b, p, o->u.blob.hierarchy, element_normal, &n);
	double l2 = nb_v3_dot(n, n);
	if (l2 == 0.0)
		n = nb_v3(1, 0, 0);
	else
		n = nb_v3_scale(n, 1.0 / sqrt(l2));
	if (o->trans) {
		n = nb_transform_normal(o->trans, n);
		n = divided(n, nb_v3_len(n));
	}
	return n;
}

/* ---- bounds ---- */

struct nb_bbox nb_blob_bbox(const struct nb_object *o)
{
	struct nb_bbox b = o->u.blob.data->bounds;
	if (nb_bbox_is_empty(b))
		return b;
	if (o->trans)
		b = nb_transform_bbox(o->trans, b);
	return nb_bbox_pad(b);
}

/* ---- textures ---- */

struct blend {
	const struct nb_object *o;
	const struct nb_texture *fallback;
	double bailout;
	nb_blob_texture_visit *visit;
	void *user;
	float sum, scale;
};

static void add_weight(const struct nb_blob_element *e, nb_vec3 p, void *user)
{
	struct blend *bl = user;
	double f = fabs(element_field(e, p));
	if (f > 0.0)
		bl->sum += (float)f;
}

static void visit_weight(const struct nb_blob_element *e, nb_vec3 p, void *user)
{
	struct blend *bl = user;
	double f = fabs(element_field(e, p));
	if (!(f > 0.0))
		return;
	float w = (float)f * bl->scale;
	if (w < bl->bailout)
		return;
	const struct nb_texture *tex = bl->o->u.blob.textures[e->comp];
	bl->visit(tex ? tex : bl->fallback, w, bl->user);
}

void nb_blob_textures(const struct nb_object *o, nb_vec3 p, const struct nb_texture *fallback,
		      double bailout, nb_blob_texture_visit *visit, void *user)
{
	const struct nb_blob *b = o->u.blob.data;
	struct blend bl = {o, fallback, bailout, visit, user, 0.0f, 0.0f};
	nb_vec3 q = nb_shape_local_point(o, p);
	near_point(b, q, o->u.blob.hierarchy, add_weight, &bl);
	if (!(bl.sum > 0.0f))
		return;
	bl.scale = (float)(1.0 / bl.sum);
	near_point(b, q, o->u.blob.hierarchy, visit_weight, &bl);
}
