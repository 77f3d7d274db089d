/* disc.c: a flat ring (hole_radius <= r <= radius) around `center`, facing `normal`.
 *
 * POV-Ray solves it in a rigid frame with z along the normal and the direction normalised
 * there; hits need hole^2 <= r^2 <= radius^2 and a direction more than EPSILON off the
 * plane. Its inside is the half-space behind the disc (the side the normal points away
 * from), which matters only in CSG. The frame is POV-Ray's own matrix (its
 * Compute_Coordinate_Transform with the object's transform composed after it), so a disc
 * lying on a plane rounds as in POV-Ray and the same pixels show the one or the other;
 * nb_scene_prepare caches it, as cone.c does.
 */
#include "scene/shape_int.h"

struct nb_disc_frame {
	struct nb_transform t;                /* disc space to world space */
	const struct nb_transform *for_trans; /* the object's trans when built */
};

static void frame_build(struct nb_disc_frame *f, const struct nb_object *o)
{
	struct nb_transform canon;
	nb_transform_coordinate_frame(&canon, o->u.disc.center, nb_v3_norm(o->u.disc.normal), 1.0,
				      1.0);
	if (o->trans)
		nb_transform_compose(&f->t, &canon, o->trans);
	else
		f->t = canon;
	f->for_trans = o->trans;
}

static const struct nb_disc_frame *frame_of(const struct nb_object *o, struct nb_disc_frame *tmp)
{
	const struct nb_disc_frame *c = o->u.disc.frame;
	if (c && c->for_trans == o->trans)
		return c;
	frame_build(tmp, o);
	return tmp;
}

void nb_disc_prepare(struct nb_object *o)
{
	struct nb_disc_frame *f = o->scene ? nb_arena_alloc(&o->scene->arena, sizeof *f) : NULL;
	if (f)
		frame_build(f, o);
	o->u.disc.frame = f;
}

static nb_vec3 unit_normal(const struct nb_object *o)
{
	return nb_v3_norm(o->u.disc.normal);
}

int nb_disc_intersect(const struct nb_object *o, const struct nb_ray *r, double tmax,
		      int inv, struct nb_isect_stack *st)
{
	struct nb_disc_frame tmp;
	const struct nb_disc_frame *f = frame_of(o, &tmp);
	nb_vec3 P = nb_transform_inv_point(&f->t, r->o);
	nb_vec3 D = nb_transform_inv_direction(&f->t, r->d);
	double len = nb_v3_len(D);
	if (!(len > 0))
		return 0;
	D = nb_v3_scale(D, 1.0 / len);
	if (!(fabs(D.z) > NB_EPSILON))
		return 0;
	double t = -P.z / D.z;
	if (!(t >= 0.0))
		return 0;
	double u = P.x + t * D.x, v = P.y + t * D.y, r2 = u * u + v * v;
	double ro = o->u.disc.radius, ri = o->u.disc.hole_radius;
	if (!(r2 >= ri * ri && r2 <= ro * ro))
		return 0;
	t /= len;
	if (!(t < NB_MAX_DISTANCE))
		return 0;
	return nb_shape_push(st, o, r, t, tmax, inv ? NB_PART_INVERTED : 0);
}

int nb_disc_inside(const struct nb_object *o, nb_vec3 p, int inv)
{
	struct nb_disc_frame tmp;
	int in = nb_transform_inv_point(&frame_of(o, &tmp)->t, p).z < 0.0;
	return in != !!inv;
}

nb_vec3 nb_disc_normal(const struct nb_object *o, const struct nb_isect *h)
{
	return nb_shape_world_normal(o, unit_normal(o));
}

struct nb_bbox nb_disc_bbox(const struct nb_object *o)
{
	return nb_shape_disc_bounds(o->trans, o->u.disc.center, unit_normal(o), o->u.disc.radius);
}

struct nb_bbox nb_disc_povray_bbox(const struct nb_object *o)
{
	struct nb_disc_frame tmp;
	const struct nb_disc_frame *f = frame_of(o, &tmp);
	double r = o->u.disc.radius;
	struct nb_bbox local = {nb_v3(-r, -r, -NB_SMALL_TOLERANCE), nb_v3(r, r, NB_SMALL_TOLERANCE)};
	return nb_transform_bbox(&f->t, local);
}
