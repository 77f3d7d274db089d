/* csg.c: union, merge and intersection (difference is an intersection with inverted
 * children).
 *
 * What survives, as in POV-Ray: a union keeps every surface of its children, a merge keeps
 * a child's surface only where it is inside no other child, and an intersection keeps it
 * only where it is inside every other child. Inverting a CSG node follows De Morgan the
 * way POV-Ray rewrites the tree: an inverted union or merge becomes an intersection of
 * inverted children, an inverted intersection a merge of inverted children. Rather than
 * rewriting the scene, the inversion is carried down as `flip` while tracing, so one
 * object can appear both plain and inverted.
 *
 * Children are skipped cheaply when the ray misses their bounds; the surviving hits of a
 * child are filtered in place on the caller's stack, so no scratch memory is needed.
 */
#include "scene/shape_int.h"

static enum nb_shape_kind effective_kind(enum nb_shape_kind k, int inv)
{
	if (!inv)
		return k;
	return k == NB_SHAPE_INTERSECTION ? NB_SHAPE_MERGE : NB_SHAPE_INTERSECTION;
}

/* Whether hit point p of child `self` survives in a node of kind `kind`. The tests are
 * pure, so their order does not change the answer: the child that rejected the previous
 * hit (*hint, -1 for none) is asked first, since along one ray the same few children
 * (the faces of a polyhedron, say) reject most hits. */
static int survives(const struct nb_object *o, enum nb_shape_kind kind, int self, nb_vec3 p,
		    int flip, int *hint)
{
	int n = o->u.csg.n;
	int first = *hint;
	if (first >= 0 && first != self) {
		int in = nb_object_inside_flip(o->u.csg.children[first], p, flip);
		if (kind == NB_SHAPE_INTERSECTION ? !in : in)
			return 0;
	}
	for (int j = 0; j < n; j++) {
		if (j == self || j == first)
			continue;
		int in = nb_object_inside_flip(o->u.csg.children[j], p, flip);
		if (kind == NB_SHAPE_INTERSECTION ? !in : in) {
			*hint = j;
			return 0;
		}
	}
	return 1;
}

int nb_csg_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		     int flip, struct nb_isect_stack *st)
{
	int inv = o->inverse ^ NB_FLIP_INV(flip);
	enum nb_shape_kind kind = effective_kind(o->kind, inv);
	if (kind == NB_SHAPE_INTERSECTION && o->u.csg.n <= NB_CSG_PLANES_MAX)
		return nb_csg_intersect_planes(o, r, tmax, flip, inv, st);
	int mode = flip & ~1; /* the ray's kind passes down with the inversion */
	nb_vec3 inv_d = nb_shape_inv_dir(r->d);
	int total = 0, hint = -1;
	for (int i = 0; i < o->u.csg.n; i++) {
		const struct nb_object *c = o->u.csg.children[i];
		if (!nb_bbox_hit(nb_cull_box(c, flip), r->o, inv_d, 0.0, tmax))
			continue;
		int start = st->n;
		int k = nb_object_intersect_flip(c, r, tmax, inv | mode | NB_FLIP_CHILD, st);
		if (k < 0)
			return -1;
		if (kind != NB_SHAPE_UNION) {
			int keep = start;
			for (int h = start; h < st->n; h++)
				if (survives(o, kind, i, st->v[h].p, inv, &hint))
					st->v[keep++] = st->v[h];
			st->n = keep;
		}
		total += st->n - start;
	}
	return total;
}

int nb_csg_inside(const struct nb_object *o, nb_vec3 p, int flip)
{
	int inv = o->inverse ^ NB_FLIP_INV(flip);
	enum nb_shape_kind kind = effective_kind(o->kind, inv);
	int n = o->u.csg.n;
	if (kind == NB_SHAPE_INTERSECTION) {
		for (int i = 0; i < n; i++)
			if (!nb_object_inside_flip(o->u.csg.children[i], p, inv))
				return 0;
		return 1;
	}
	for (int i = 0; i < n; i++)
		if (nb_object_inside_flip(o->u.csg.children[i], p, inv))
			return 1;
	return 0;
}

/* Bounds of an object's solid (its inside), with inversion inv. Unlike POV-Ray, which takes
 * any non-inverted child's box here, unbounded solids are recognised (discs and planes are
 * half-spaces, a union with an inverted member is unbounded): POV-Ray's shortcut can cut
 * visible surfaces away, and bounds here must never do that since every CSG level culls
 * by them. */
static struct nb_bbox own_solid_bounds(const struct nb_object *c, int flip);

/* A clipped object is inside only where every clip object is (POV-Ray's Inside_Object);
 * the clip objects keep their own inversion. A bounded object's bbox may have been shrunk
 * to its bounds, which do not limit its inside, so it counts as unbounded. */
struct nb_bbox nb_csg_solid_bounds(const struct nb_object *c, int flip)
{
	struct nb_bbox b = own_solid_bounds(c, flip);
	if (c->n_bound > 0 || c->bound_bbox_only)
		b = nb_bbox_infinite();
	for (int i = 0; i < c->n_clip; i++)
		b = nb_bbox_intersect(b, nb_csg_clip_bounds(c->clip[i]));
	return b;
}

struct nb_bbox nb_csg_clip_bounds(const struct nb_object *clip)
{
	if (clip->kind == NB_SHAPE_HFIELD && !clip->inverse)
		return clip->bbox;
	return nb_csg_solid_bounds(clip, 0);
}

/* A polygon is never inside, but its surface still lies in its bbox, which is what an
 * intersection's bounds need from it (the default case). */
static struct nb_bbox own_solid_bounds(const struct nb_object *c, int flip)
{
	int inv = c->inverse ^ flip;
	switch (c->kind) {
	case NB_SHAPE_PLANE:
		return nb_shape_half_space_bounds(c->trans, c->u.plane.normal, c->u.plane.distance,
						  inv);
	case NB_SHAPE_DISC: {
		nb_vec3 n = c->u.disc.normal;
		return nb_shape_half_space_bounds(c->trans, n, nb_v3_dot(n, c->u.disc.center), inv);
	}
	case NB_SHAPE_UNION:
	case NB_SHAPE_MERGE:
	case NB_SHAPE_INTERSECTION: {
		int all = effective_kind(c->kind, inv) == NB_SHAPE_INTERSECTION;
		struct nb_bbox b = all ? nb_bbox_infinite() : nb_bbox_empty();
		for (int i = 0; i < c->u.csg.n; i++) {
			struct nb_bbox k = nb_csg_solid_bounds(c->u.csg.children[i], inv);
			b = all ? nb_bbox_intersect(b, k) : nb_bbox_union(b, k);
		}
		if (all && nb_bbox_is_infinite(b))
			b = nb_bbox_intersect(b, nb_csg_hull_bounds(c, inv));
		return b;
	}
	case NB_SHAPE_HFIELD: /* inside below its whole surface, however deep */
		return nb_bbox_infinite();
	default:
		return inv ? nb_bbox_infinite() : c->bbox;
	}
}

/* Inversion does not move surfaces, so a node's bounds are computed in its own frame
 * whatever flips it inherits: the children's surfaces, and for an intersection only where
 * every child's solid is. */
static struct nb_bbox canonical(struct nb_bbox b)
{
	if (nb_bbox_is_empty(b))
		return nb_bbox_empty();
	return nb_bbox_is_infinite(b) ? nb_bbox_infinite() : b;
}

/* The same for shadow rays, from the children's shadow boxes. */
void nb_csg_update_bbox(struct nb_object *o)
{
	struct nb_bbox surf = nb_bbox_empty(), shadow = nb_bbox_empty(), solid = nb_bbox_infinite();
	for (int i = 0; i < o->u.csg.n; i++) {
		struct nb_object *c = o->u.csg.children[i];
		nb_object_update_bbox(c);
		surf = nb_bbox_union(surf, c->bbox);
		shadow = nb_bbox_union(shadow, c->shadow_bbox);
		/* POV-Ray intersects an intersection's box with each non-inverted child's box, a
		 * disc's thin slab included (CSG::Compute_BBox): rays that miss the slab miss
		 * the whole object, however much of it lies outside the slab. Matched for discs;
		 * elsewhere the solid's bounds, which never cut surfaces away. */
		if (o->kind == NB_SHAPE_INTERSECTION && c->kind == NB_SHAPE_DISC && !c->inverse &&
		    c->n_clip == 0 && c->n_bound == 0)
			solid = nb_bbox_intersect(solid, nb_disc_povray_bbox(c));
		else if (o->kind == NB_SHAPE_INTERSECTION)
			solid = nb_bbox_intersect(solid, nb_csg_solid_bounds(c, 0));
	}
	if (o->kind == NB_SHAPE_INTERSECTION && nb_bbox_is_infinite(solid))
		solid = nb_bbox_intersect(solid, nb_csg_hull_bounds(o, 0));
	o->bbox = canonical(nb_bbox_intersect(surf, solid));
	o->shadow_bbox = canonical(nb_bbox_intersect(shadow, solid));
}
