/* test_mesh.c: triangle.c, mesh.c and mesh_tree.c against analytic cases: hits inside,
 * misses outside, edges and vertices, rays parallel to the plane, degenerate triangles,
 * smooth normal interpolation, transforms, the inside test, and the mesh's tree against
 * brute force over random rays on a random mesh. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/arena.h"
#include "scene/mesh_int.h"
#include "tap.h"

static struct nb_scene scene;

static struct nb_object tri_object(nb_vec3 a, nb_vec3 b, nb_vec3 c, struct nb_triangle *t)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	memset(t, 0, sizeof *t);
	t->p[0] = a;
	t->p[1] = b;
	t->p[2] = c;
	nb_triangle_setup(t);
	o.kind = NB_SHAPE_TRIANGLE;
	o.u.triangle.t = t;
	o.scene = &scene;
	return o;
}

/* The nearest hit's depth along (o, d), or -1. */
static double first_t(const struct nb_object *obj, nb_vec3 o, nb_vec3 d, struct nb_isect *hit)
{
	struct nb_isect_stack st;
	nb_isect_stack_init(&st);
	struct nb_ray r = {o, d};
	nb_object_intersect(obj, &r, INFINITY, &st);
	double best = -1;
	for (int i = 0; i < st.n; i++)
		if (best < 0 || st.v[i].t < best) {
			best = st.v[i].t;
			if (hit)
				*hit = st.v[i];
		}
	nb_isect_stack_release(&st);
	return best;
}

static void test_flat(void)
{
	struct nb_triangle t;
	struct nb_object o = tri_object(nb_v3(0, 0, 0), nb_v3(1, 0, 0), nb_v3(0, 1, 0), &t);
	nb_vec3 down = nb_v3(0, 0, 1);
	tap_near(first_t(&o, nb_v3(0.25, 0.25, -2), down, NULL), 2.0, 1e-12, "inside: hit at depth 2");
	tap_ok(first_t(&o, nb_v3(0.75, 0.75, -2), down, NULL) < 0, "beyond the hypotenuse: miss");
	tap_ok(first_t(&o, nb_v3(-0.1, 0.5, -2), down, NULL) < 0, "left of the y edge: miss");
	tap_near(first_t(&o, nb_v3(0.5, 0.5, -2), down, NULL), 2.0, 1e-12, "on the hypotenuse: hit");
	tap_near(first_t(&o, nb_v3(0, 0.5, -2), down, NULL), 2.0, 1e-12, "on an axis edge: hit");
	tap_near(first_t(&o, nb_v3(1, 0, -2), down, NULL), 2.0, 1e-12, "on a vertex: hit");
	tap_near(first_t(&o, nb_v3(0.25, 0.25, 3), nb_v3(0, 0, -1), NULL), 3.0, 1e-12,
		 "from the other side: hit");
	tap_ok(first_t(&o, nb_v3(0.25, 0.25, 2), down, NULL) < 0, "behind the ray: miss");
	tap_ok(first_t(&o, nb_v3(-1, 0.2, 0), nb_v3(1, 0, 0), NULL) < 0,
	       "a ray in the plane (parallel): miss");
	tap_ok(first_t(&o, nb_v3(-1, 0.2, 1e-12), nb_v3(1, 0, 1e-11), NULL) < 0,
	       "n . d below 1e-10: miss");
	tap_ok(first_t(&o, nb_v3(0.25, 0.25, -5e-7), down, NULL) < 0, "depth below 1e-6: miss");
	/* The vertex order does not matter: POV-Ray swaps the first two when needed. */
	struct nb_triangle t2;
	struct nb_object o2 = tri_object(nb_v3(1, 0, 0), nb_v3(0, 0, 0), nb_v3(0, 1, 0), &t2);
	tap_ok(t2.p[0].x == 0 && t2.p[1].x == 1, "reversed order: first two vertices swapped");
	tap_near(first_t(&o2, nb_v3(0.25, 0.25, -2), down, NULL), 2.0, 1e-12, "reversed order: hit");
	struct nb_isect h;
	first_t(&o, nb_v3(0.25, 0.25, -2), down, &h);
	nb_vec3 n = nb_object_normal(&h);
	tap_near(fabs(n.z), 1.0, 1e-15, "flat normal along z");
	tap_ok(!nb_object_inside(&o, nb_v3(0.2, 0.2, 0)), "nothing is inside a triangle");
}

static void test_degenerate(void)
{
	struct nb_triangle t;
	struct nb_object o = tri_object(nb_v3(0, 0, 0), nb_v3(1, 1, 1), nb_v3(2, 2, 2), &t);
	tap_ok(t.degenerate, "colinear vertices: degenerate");
	tap_ok(first_t(&o, nb_v3(1, 1, -5), nb_v3(0, 0, 1), NULL) < 0, "degenerate: never hit");
	o = tri_object(nb_v3(0, 0, 0), nb_v3(0, 0, 0), nb_v3(1, 0, 1), &t);
	tap_ok(t.degenerate, "a repeated vertex: degenerate");
}

static struct nb_object smooth_object(struct nb_triangle *t, nb_vec3 n0, nb_vec3 n1, nb_vec3 n2)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	memset(t, 0, sizeof *t);
	t->p[0] = nb_v3(0, 0, 0);
	t->p[1] = nb_v3(1, 0, 0);
	t->p[2] = nb_v3(0, 1, 0);
	t->n[0] = nb_v3_norm(n0);
	t->n[1] = nb_v3_norm(n1);
	t->n[2] = nb_v3_norm(n2);
	t->smooth = 1;
	nb_triangle_setup(t);
	o.kind = NB_SHAPE_TRIANGLE;
	o.u.triangle.t = t;
	o.scene = &scene;
	return o;
}

static void test_smooth(void)
{
	struct nb_triangle t;
	nb_vec3 a = nb_v3(0, 0, -1), b = nb_v3(1, 0, -1), c = nb_v3(0, 1, -1);
	struct nb_object o = smooth_object(&t, a, b, c);
	tap_ok(!t.degenerate, "normals on one side: not degenerate");
	struct nb_isect h;
	/* At a vertex the normal is that vertex's; at the centroid the normalised mean. */
	static const double at[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1.0 / 3, 1.0 / 3}};
	nb_vec3 want[4] = {nb_v3_norm(a), nb_v3_norm(b), nb_v3_norm(c),
			   nb_v3_norm(nb_v3_add(nb_v3_add(nb_v3_norm(a), nb_v3_norm(b)), nb_v3_norm(c)))};
	const char *name[4] = {"smooth normal at vertex 1", "smooth normal at vertex 2",
			       "smooth normal at vertex 3", "smooth normal at the centroid"};
	for (int i = 0; i < 4; i++) {
		first_t(&o, nb_v3(at[i][0], at[i][1], -1), nb_v3(0, 0, 1), &h);
		nb_vec3 n = nb_object_normal(&h);
		tap_near(nb_v3_len(nb_v3_sub(n, want[i])), 0.0, 1e-12, name[i]);
	}
	/* Normals on both sides of the plane: POV-Ray makes the triangle degenerate. */
	o = smooth_object(&t, nb_v3(0, 0, -1), nb_v3(0, 0, 1), nb_v3(0, 0, -1));
	tap_ok(t.degenerate && first_t(&o, nb_v3(0.2, 0.2, -1), nb_v3(0, 0, 1), NULL) < 0,
	       "normals on both sides: degenerate, never hit");
	o = smooth_object(&t, nb_v3(1, 0, 0), nb_v3(0, 0, 1), nb_v3(0, 0, 1));
	tap_ok(t.degenerate, "a normal in the plane: degenerate");
}

static void test_move(void)
{
	struct nb_triangle t;
	struct nb_object o = tri_object(nb_v3(0, 0, 0), nb_v3(1, 0, 0), nb_v3(0, 1, 0), &t);
	struct nb_transform tr;
	nb_transform_translate(&tr, nb_v3(0, 0, 5));
	nb_object_move(&o, &tr, NULL, NULL);
	tap_ok(o.trans == NULL && o.u.triangle.t != &t, "a moved triangle keeps no transform");
	tap_near(first_t(&o, nb_v3(0.25, 0.25, 0), nb_v3(0, 0, 1), NULL), 5.0, 1e-12,
		 "moved vertices: hit at the new depth");
	tap_near(t.p[0].z, 0.0, 0.0, "the original data is unchanged");
}

/* ---- meshes ---- */

static struct nb_object mesh_object(const struct nb_mesh *m)
{
	struct nb_object o;
	memset(&o, 0, sizeof o);
	o.kind = NB_SHAPE_MESH;
	o.u.mesh.data = m;
	o.scene = &scene;
	return o;
}

/* A closed octahedron. */
static const struct nb_mesh *octahedron(nb_vec3 inside)
{
	static const float v[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
	static const int f[8][3] = {{0, 2, 4}, {4, 2, 1}, {1, 2, 5}, {5, 2, 0},
				    {0, 4, 3}, {4, 1, 3}, {1, 5, 3}, {5, 0, 3}};
	struct nb_mesh_face faces[8];
	for (int i = 0; i < 8; i++) {
		memset(&faces[i], 0, sizeof faces[i]);
		memcpy(faces[i].v, f[i], sizeof f[i]);
		faces[i].n[0] = faces[i].n[1] = faces[i].n[2] = -1;
		faces[i].tex = -1;
	}
	struct nb_mesh_input in = {v, 6, NULL, 0, NULL, 0, faces, 8, inside};
	return nb_mesh_new(&scene.arena, &in);
}

static void test_mesh_inside(void)
{
	struct nb_object o = mesh_object(octahedron(nb_v3(0.1, 0.2, 1)));
	tap_ok(nb_object_inside(&o, nb_v3(0.1, 0.1, 0.1)), "inside_vector: centre is inside");
	tap_ok(!nb_object_inside(&o, nb_v3(0.6, 0.6, 0.1)), "inside_vector: outside a face");
	tap_ok(!nb_object_inside(&o, nb_v3(3, 0, 0)), "inside_vector: far away is outside");
	o.inverse = 1;
	tap_ok(!nb_object_inside(&o, nb_v3(0.1, 0.1, 0.1)) && nb_object_inside(&o, nb_v3(3, 0, 0)),
	       "inverse swaps inside and outside");
	struct nb_object patch = mesh_object(octahedron(nb_v3(0, 0, 0)));
	tap_ok(!nb_object_inside(&patch, nb_v3(0.1, 0.1, 0.1)), "no inside_vector: not solid");
	struct nb_isect_stack st;
	nb_isect_stack_init(&st);
	struct nb_ray r = {nb_v3(0.1, 0.05, -3), nb_v3(0, 0, 1)};
	o.inverse = 0;
	tap_ok(nb_object_intersect(&o, &r, INFINITY, &st) == 2, "a solid mesh gives both crossings");
	nb_isect_stack_release(&st);
	/* Transformed: scaled by 2 along x, depths stay world depths. */
	struct nb_transform tr;
	nb_transform_scale(&tr, nb_v3(2, 1, 1));
	o.trans = &tr;
	struct nb_isect h;
	tap_near(first_t(&o, nb_v3(-5, 0.1, 0.1), nb_v3(1, 0, 0), &h), 3.4, 1e-6,
		 "scaled mesh: world depth to the face at x = -1.6");
	nb_vec3 n = nb_object_normal(&h);
	tap_near(fabs(nb_v3_dot(n, nb_v3_norm(nb_v3(-0.5, 1, 1)))), 1.0, 1e-6,
		 "scaled mesh: the normal through the inverse transpose (either side)");
	tap_ok(nb_object_inside(&o, nb_v3(1.5, 0.1, 0.1)), "scaled mesh: inside test in world space");
}

static double rnd(unsigned *s)
{
	*s = *s * 1664525u + 1013904223u;
	return (*s >> 8) / 16777216.0;
}

static void test_mesh_tree(void)
{
	enum { NV = 3000, NF = 4000, NR = 3000 };
	unsigned s = 12345;
	float (*v)[3] = malloc(NV * sizeof *v);
	struct nb_mesh_face *f = calloc(NF, sizeof *f);
	for (int i = 0; i < NV; i++)
		for (int k = 0; k < 3; k++)
			v[i][k] = (float)(4 * rnd(&s) - 2);
	for (int i = 0; i < NF; i++) {
		/* Small triangles around a random vertex. */
		int a = (int)(rnd(&s) * NV);
		f[i].v[0] = a;
		f[i].v[1] = (a + 1 + (int)(rnd(&s) * 5)) % NV;
		f[i].v[2] = (a + 7 + (int)(rnd(&s) * 5)) % NV;
		f[i].n[0] = f[i].n[1] = f[i].n[2] = -1;
		f[i].tex = -1;
	}
	struct nb_mesh_input in = {(const float (*)[3])v, NV, NULL, 0, NULL, 0, f, NF, nb_v3(0, 0, 1)};
	const struct nb_mesh *m = nb_mesh_new(&scene.arena, &in);
	struct nb_object o = mesh_object(m);
	int same = 1, hits = 0, counts = 1;
	struct nb_isect_stack st;
	nb_isect_stack_init(&st);
	for (int r = 0; r < NR; r++) {
		nb_vec3 org = nb_v3(6 * rnd(&s) - 3, 6 * rnd(&s) - 3, 6 * rnd(&s) - 3);
		nb_vec3 dir = nb_v3_norm(nb_v3(rnd(&s) - 0.5, rnd(&s) - 0.5, rnd(&s) - 0.5));
		double best = INFINITY, t;
		int n = 0;
		for (int i = 0; i < NF; i++)
			if (nb_mesh_tri_hit(m, i, org, dir, &t)) {
				best = fmin(best, t);
				n++;
			}
		struct nb_ray ray = {org, dir};
		st.n = 0;
		int got = nb_object_intersect(&o, &ray, INFINITY, &st);
		double gbest = INFINITY;
		for (int i = 0; i < st.n; i++)
			gbest = fmin(gbest, st.v[i].t);
		same &= gbest == best;
		counts &= got == n;
		hits += n > 0;
	}
	nb_isect_stack_release(&st);
	tap_ok(same, "tree: the same nearest hit as brute force on %d random rays (%d hit)", NR, hits);
	tap_ok(counts, "tree: every crossing found on a solid mesh");
	free(v);
	free(f);
}

int main(void)
{
	nb_arena_init(&scene.arena);
	test_flat();
	test_degenerate();
	test_smooth();
	test_move();
	test_mesh_inside();
	test_mesh_tree();
	nb_arena_release(&scene.arena);
	return tap_done();
}
