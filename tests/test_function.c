/* test_function.c: user functions (src/pattern/function.c, fn_internal.c and
 * src/sdl/parse_function.c).
 *
 * Part 1 builds expression trees by hand and checks the compiled program against libm and
 * the C operators, and the batch evaluation against the single one bit for bit. Part 2
 * goes through the scene language (#declare F = function { } and #debug of F(...)):
 * POV-Ray's precedence, parameters, nested calls, sum/prod, select, internal functions,
 * and the errors POV-Ray gives. The expected values of part 2 were printed by povray
 * 3.7.0.10 with #debug (str(v, 0, 10)). */
#include <stdlib.h>
#include <string.h>

#include "core/arena.h"
#include "scene/scene.h"
#include "tap.h"
#include "pattern/function.h"

static struct nb_arena arena;

/* ---- tree builders ---- */

static struct nb_fn_node *mk(enum nb_fn_kind kind, int n, ...)
{
	struct nb_fn_node *nd = nb_arena_alloc(&arena, sizeof *nd);
	nd->kind = kind;
	nd->n_args = n;
	nd->args = nb_arena_alloc(&arena, (size_t)(n ? n : 1) * sizeof *nd->args);
	va_list ap;
	va_start(ap, n);
	for (int i = 0; i < n; i++)
		nd->args[i] = va_arg(ap, struct nb_fn_node *);
	va_end(ap);
	return nd;
}

static struct nb_fn_node *K(double v)
{
	struct nb_fn_node *nd = mk(NB_FN_CONST, 0);
	nd->value = v;
	return nd;
}

static struct nb_fn_node *P(int i)
{
	struct nb_fn_node *nd = mk(NB_FN_PARAM, 0);
	nd->index = i;
	return nd;
}

static struct nb_fn_node *B1(int b, struct nb_fn_node *a)
{
	struct nb_fn_node *nd = mk(NB_FN_BUILTIN, 1, a);
	nd->index = b;
	return nd;
}

static struct nb_fn_node *B2(int b, struct nb_fn_node *a, struct nb_fn_node *c)
{
	struct nb_fn_node *nd = mk(NB_FN_BUILTIN, 2, a, c);
	nd->index = b;
	return nd;
}

static struct nb_function *compile(struct nb_fn_node *body, int n_params)
{
	struct nb_function *f = nb_arena_alloc(&arena, sizeof *f);
	struct nb_error err;
	f->n_params = n_params;
	f->dim = 1;
	f->body = body;
	if (nb_function_compile(f, &arena, &err) != NB_OK) {
		printf("# compile failed: %s\n", err.message);
		return NULL;
	}
	return f;
}

static double eval3(const struct nb_function *f, double x, double y, double z)
{
	double a[3] = {x, y, z};
	return nb_function_eval(f, a);
}

/* Bit-for-bit equality that also holds for NaN results. */
static int same_bits(double a, double b)
{
	return memcmp(&a, &b, sizeof a) == 0;
}

static void test_builtins(void)
{
	static const struct { int b; double (*ref)(double); const char *name; double lo, hi; } one[] = {
		{NB_FNB_ABS, fabs, "abs", -3, 3}, {NB_FNB_ACOS, acos, "acos", -1, 1},
		{NB_FNB_ACOSH, acosh, "acosh", 1, 5}, {NB_FNB_ASIN, asin, "asin", -1, 1},
		{NB_FNB_ASINH, asinh, "asinh", -4, 4}, {NB_FNB_ATAN, atan, "atan", -9, 9},
		{NB_FNB_ATANH, atanh, "atanh", -0.99, 0.99}, {NB_FNB_CEIL, ceil, "ceil", -3, 3},
		{NB_FNB_COS, cos, "cos", -7, 7}, {NB_FNB_COSH, cosh, "cosh", -3, 3},
		{NB_FNB_EXP, exp, "exp", -5, 5}, {NB_FNB_FLOOR, floor, "floor", -3, 3},
		{NB_FNB_LN, log, "ln", 0.01, 9}, {NB_FNB_LOG, log10, "log", 0.01, 9},
		{NB_FNB_SIN, sin, "sin", -7, 7}, {NB_FNB_SINH, sinh, "sinh", -3, 3},
		{NB_FNB_SQRT, sqrt, "sqrt", 0, 9}, {NB_FNB_TAN, tan, "tan", -1.5, 1.5},
		{NB_FNB_TANH, tanh, "tanh", -3, 3}
	};
	for (size_t i = 0; i < sizeof one / sizeof one[0]; i++) {
		struct nb_function *f = compile(B1(one[i].b, P(0)), 3);
		int ok = f != NULL;
		for (int k = 0; ok && k <= 20; k++) {
			double v = one[i].lo + (one[i].hi - one[i].lo) * k / 20.0;
			ok = same_bits(eval3(f, v, 0, 0), one[i].ref(v));
		}
		tap_ok(ok, "%s(x) equals libm at 21 points", one[i].name);
	}
	struct nb_function *f = compile(B2(NB_FNB_ATAN2, P(0), P(1)), 3);
	tap_ok(f && same_bits(eval3(f, -0.3, -2, 0), atan2(-0.3, -2)), "atan2(x, y)");
	f = compile(B2(NB_FNB_MOD, P(0), P(1)), 3);
	tap_ok(f && eval3(f, -7.5, 3, 0) == -1.5, "mod(-7.5, 3) = -1.5 (fmod, as POV-Ray)");
	f = compile(B2(NB_FNB_POW, P(0), P(1)), 3);
	tap_ok(f && same_bits(eval3(f, 2, 0.5, 0), pow(2, 0.5)), "pow(2, 0.5)");
	f = compile(B1(NB_FNB_INT, P(0)), 3);
	tap_ok(f && eval3(f, -2.5, 0, 0) == -2 && eval3(f, 3e10, 0, 0) == -2147483648.0,
	       "int truncates; int(3e10) = -2147483648 as in POV-Ray");
	f = compile(B1(NB_FNB_DEGREES, P(0)), 3);
	tap_near(f ? eval3(f, M_PI, 0, 0) : 0, 180, 1e-12, "degrees(pi) = 180");
	f = compile(B1(NB_FNB_RADIANS, P(0)), 3);
	tap_near(f ? eval3(f, 90, 0, 0) : 0, M_PI / 2, 1e-15, "radians(90) = pi/2");
	struct nb_fn_node *mx = mk(NB_FN_BUILTIN, 4, P(0), K(3), K(7), P(1));
	mx->index = NB_FNB_MAX;
	f = compile(mx, 3);
	tap_ok(f && eval3(f, -7.5, 2, 0) == 7 && eval3(f, 9, 2, 0) == 9, "max of four");
	struct nb_fn_node *mn = mk(NB_FN_BUILTIN, 3, P(0), P(1), P(2));
	mn->index = NB_FNB_MIN;
	f = compile(mn, 3);
	tap_ok(f && eval3(f, 4, -1, 2) == -1, "min of three");
}

static void test_operators(void)
{
	struct nb_function *f = compile(mk(NB_FN_SUB, 2, mk(NB_FN_SUB, 2, P(0), P(1)), K(1)), 3);
	tap_ok(f && eval3(f, 5, 2, 0) == 2, "x - y - 1 is left-associative");
	f = compile(mk(NB_FN_DIV, 2, mk(NB_FN_DIV, 2, K(8), P(0)), P(1)), 3);
	tap_ok(f && eval3(f, 2, 2, 0) == 2, "8 / x / y");
	static const struct { enum nb_fn_kind k; double want[3]; const char *name; } cmp[] = {
		{NB_FN_LT, {1, 0, 0}, "<"}, {NB_FN_LE, {1, 1, 0}, "<="}, {NB_FN_GT, {0, 0, 1}, ">"},
		{NB_FN_GE, {0, 1, 1}, ">="}, {NB_FN_EQ, {0, 1, 0}, "="}, {NB_FN_NE, {1, 0, 1}, "!="}
	};
	for (size_t i = 0; i < sizeof cmp / sizeof cmp[0]; i++) {
		f = compile(mk(cmp[i].k, 2, P(0), P(1)), 3);
		int ok = f && eval3(f, 1, 2, 0) == cmp[i].want[0] && eval3(f, 2, 2, 0) == cmp[i].want[1] &&
			 eval3(f, 3, 2, 0) == cmp[i].want[2];
		tap_ok(ok, "comparison %s gives 0/1", cmp[i].name);
	}
	f = compile(mk(NB_FN_AND, 2, P(0), P(1)), 3);
	tap_ok(f && eval3(f, 2, -3, 0) == 1 && eval3(f, 0, 1, 0) == 0, "& gives 0/1");
	f = compile(mk(NB_FN_OR, 2, P(0), P(1)), 3);
	tap_ok(f && eval3(f, 0, -3, 0) == 1 && eval3(f, 0, 0, 0) == 0, "| gives 0/1");
	f = compile(mk(NB_FN_NEG, 1, P(2)), 3);
	tap_ok(f && eval3(f, 0, 0, 4) == -4, "unary minus");
	f = compile(mk(NB_FN_SELECT, 4, P(0), K(1), K(2), K(3)), 3);
	tap_ok(f && eval3(f, -1, 0, 0) == 1 && eval3(f, 0, 0, 0) == 2 && eval3(f, 1, 0, 0) == 3,
	       "select(a, b, c, d)");
	f = compile(mk(NB_FN_SELECT, 3, P(0), K(1), K(2)), 3);
	tap_ok(f && eval3(f, -1, 0, 0) == 1 && eval3(f, 0, 0, 0) == 2 && eval3(f, 1, 0, 0) == 2,
	       "select(a, b, c)");
	/* folding: a constant tree needs one instruction */
	f = compile(mk(NB_FN_ADD, 2, K(2), mk(NB_FN_MUL, 2, K(3), K(4))), 3);
	tap_ok(f && f->n_code == 1 && eval3(f, 0, 0, 0) == 14, "constants fold (2 + 3*4: %d instruction)",
	       f ? f->n_code : -1);
}

static struct nb_fn_node *loopvar(int i)
{
	struct nb_fn_node *nd = mk(NB_FN_LOOPVAR, 0);
	nd->index = i;
	return nd;
}

static void test_loops_calls(void)
{
	/* sum(i, 1, x, i*y) and a nested sum(i, 1, 3, sum(j, 1, i, j)) = 10 */
	struct nb_function *f = compile(mk(NB_FN_SUM, 3, K(1), P(0), mk(NB_FN_MUL, 2, loopvar(0), P(1))), 3);
	tap_ok(f && eval3(f, 4, 2, 0) == 20 && eval3(f, 3.5, 1, 0) == 6 && eval3(f, 0, 1, 0) == 0,
	       "sum(i, 1, x, i*y) loops while i <= x");
	f = compile(mk(NB_FN_SUM, 3, K(1), K(3), mk(NB_FN_SUM, 3, K(1), loopvar(0), loopvar(1))), 3);
	tap_ok(f && eval3(f, 0, 0, 0) == 10, "nested sums");
	f = compile(mk(NB_FN_PROD, 3, K(1), K(4), loopvar(0)), 3);
	tap_ok(f && eval3(f, 0, 0, 0) == 24, "prod(i, 1, 4, i) = 24");

	/* G(a, b) = a*b + 1; F(x, y, z) = G(x + 1, G(y, z)) */
	struct nb_function *g = compile(mk(NB_FN_ADD, 2, mk(NB_FN_MUL, 2, P(0), P(1)), K(1)), 2);
	struct nb_fn_node *inner = mk(NB_FN_CALL, 2, P(1), P(2));
	inner->callee = g;
	struct nb_fn_node *outer = mk(NB_FN_CALL, 2, mk(NB_FN_ADD, 2, P(0), K(1)), inner);
	outer->callee = g;
	f = compile(outer, 3);
	tap_ok(f && eval3(f, 1, 2, 3) == 2 * 7 + 1, "nested calls are inlined: G(x+1, G(y,z))");

	/* a function that reaches itself: F calls F */
	struct nb_function *self = nb_arena_alloc(&arena, sizeof *self);
	struct nb_fn_node *call = mk(NB_FN_CALL, 3, P(0), P(1), P(2));
	call->callee = self;
	self->n_params = 3;
	self->dim = 1;
	self->body = mk(NB_FN_ADD, 2, call, K(1));
	struct nb_error err;
	int s = nb_function_compile(self, &arena, &err);
	tap_ok(s == NB_ERR_PARSE && strstr(err.message, "Recursive"), "recursion is refused: %s",
	       s ? err.message : "(compiled)");
	/* indirectly: A calls B calls A */
	struct nb_function *a = nb_arena_alloc(&arena, sizeof *a), *b = nb_arena_alloc(&arena, sizeof *b);
	struct nb_fn_node *ca = mk(NB_FN_CALL, 1, P(0)), *cb = mk(NB_FN_CALL, 1, P(0));
	ca->callee = b;
	cb->callee = a;
	*a = (struct nb_function){.n_params = 1, .dim = 1, .body = ca};
	*b = (struct nb_function){.n_params = 1, .dim = 1, .body = cb};
	s = nb_function_compile(a, &arena, &err);
	tap_ok(s == NB_ERR_PARSE && strstr(err.message, "Recursive"), "indirect recursion is refused");
}

static void test_internal(void)
{
	const struct nb_fn_internal *in = nb_fn_internal_find(61);
	double a[4] = {1, 2, 2, 1};
	tap_ok(in && !strcmp(in->name, "f_sphere") && in->n_args == 4 && in->eval(a, 2) == 2,
	       "internal(61) is f_sphere: |p| - r");
	in = nb_fn_internal_find(57);
	tap_ok(in && !strcmp(in->name, "f_r") && in->eval(a, 2) == 3, "internal(57) is f_r");
	in = nb_fn_internal_find(69);
	tap_ok(in && !strcmp(in->name, "f_th") && in->eval(a, 2) == atan2(1, 2), "internal(69) is f_th = atan2(x, z)");
	in = nb_fn_internal_find(47);
	tap_ok(in && !strcmp(in->name, "f_ph") && in->eval(a, 2) == atan2(sqrt(5.0), 2),
	       "internal(47) is f_ph");
	in = nb_fn_internal_find(76);
	double q[3] = {0.3, 0.4, 0.5};
	tap_ok(in && !strcmp(in->name, "f_noise3d") && in->eval(q, 2) == nb_noise_eval(2, nb_v3(0.3, 0.4, 0.5)),
	       "internal(76) is f_noise3d with the global generator");
	in = nb_fn_internal_find(78);
	double q4[4] = {0.3, 0.4, 0.5, 7};
	tap_ok(in && in->eval(q4, 1) == nb_noise_eval(3, nb_v3(0.3, 0.4, 0.5)),
	       "f_noise_generator uses its generator argument & 3");
	tap_ok(nb_fn_internal_find(79) == NULL && nb_fn_internal_find(-1) == NULL, "unknown N: NULL");
	int named = 1;
	for (int i = 0; i <= 78; i++)
		named &= nb_fn_internal_find(i) != NULL && nb_fn_internal_find(i)->n_args >= 3;
	tap_ok(named, "internal(0) .. internal(78) all exist");
}

/* Batch evaluation over 1000 points equals single evaluation bit for bit, for an
 * expression that mixes every kind of instruction. */
static void test_batch(void)
{
	struct nb_fn_node *noise = mk(NB_FN_INTERNAL, 3, P(0), P(1), P(2));
	noise->index = 76;
	struct nb_fn_node *body = mk(NB_FN_ADD, 2,
		mk(NB_FN_SELECT, 4, mk(NB_FN_SUB, 2, P(0), P(1)), B1(NB_FNB_SIN, P(2)),
		   B2(NB_FNB_POW, B1(NB_FNB_ABS, P(0)), K(0.5)), mk(NB_FN_DIV, 2, P(1), P(2))),
		mk(NB_FN_MUL, 2, noise,
		   mk(NB_FN_SUM, 3, K(1), B1(NB_FNB_FLOOR, B1(NB_FNB_ABS, P(0))), mk(NB_FN_MUL, 2, loopvar(0), P(1)))));
	struct nb_function *f = compile(body, 3);
	enum { N = 1000 };
	static double xs[N], ys[N], zs[N], out[N];
	for (int i = 0; i < N; i++) {
		xs[i] = sin(i * 0.37) * 4;
		ys[i] = cos(i * 0.11) * 3;
		zs[i] = (i % 7) - 3;
	}
	const double *args[3] = {xs, ys, zs};
	int ok = f != NULL;
	if (ok)
		nb_function_eval_n(f, N, args, out);
	for (int i = 0; ok && i < N; i++)
		ok = same_bits(out[i], eval3(f, xs[i], ys[i], zs[i]));
	tap_ok(ok, "batch of %d == single, bit for bit", N);
	static double out2[N];
	ok = f != NULL;
	if (ok)
		nb_function_pattern_values(f, N, xs, ys, zs, out2);
	for (int i = 0; ok && i < N; i++)
		ok = same_bits(out2[i], nb_function_pattern_value(f, nb_v3(xs[i], ys[i], zs[i])));
	tap_ok(ok, "pattern callback: batch == single, bit for bit");
	/* The same function as a pattern with its batch callback (what nb_function_as_pattern
	 * sets), scaled so values above 1 wrap: the pattern engine's batch path is its single
	 * path bit for bit. */
	struct nb_pattern pat;
	nb_pattern_init(&pat, NB_PAT_CALLBACK, 2);
	pat.u.callback.fn = nb_function_pattern_value;
	pat.u.callback.fn_n = nb_function_pattern_values;
	pat.u.callback.data = f;
	pat.u.callback.rules = NB_CALLBACK_FUNCTION;
	ok = f != NULL;
	if (ok)
		nb_pattern_eval_n(&pat, N, xs, ys, zs, out2);
	for (int i = 0; ok && i < N; i++)
		ok = same_bits(out2[i], nb_pattern_eval(&pat, nb_v3(xs[i], ys[i], zs[i])));
	tap_ok(ok, "function pattern with its batch callback: eval_n == eval, bit for bit");
}

/* ---- through the scene language ---- */

static char messages[16384];
static double scene_clock; /* `clock` of the next run() */

static void collect(void *user, enum nb_message_kind kind, const char *text)
{
	(void)user;
	(void)kind;
	size_t n = strlen(messages);
	snprintf(messages + n, sizeof messages - n, "%s", text);
}

/* Parses `text` and returns its #debug output (NULL and the error in err on failure). */
static const char *run(const char *text, struct nb_error *err)
{
	struct nb_parse_options o;
	struct nb_scene *s = NULL;
	nb_parse_options_init(&o);
	o.message = collect;
	o.clock = scene_clock;
	messages[0] = '\0';
	nb_error_clear(err);
	int rc = nb_scene_load_string(text, "test.pov", &o, &s, err);
	nb_scene_free(s);
	return rc == NB_OK ? messages : NULL;
}

static void sdl_value(const char *decl, const char *call, double want, const char *what)
{
	char text[2048];
	struct nb_error err;
	snprintf(text, sizeof text, "#include \"functions.inc\"\n%s\n#debug concat(str(%s, 0, 12), \"\\n\")\n",
		 decl, call);
	const char *out = run(text, &err);
	if (!out) {
		tap_ok(0, "%s", what);
		printf("# %s:%d:%d: %s\n", err.file, err.line, err.column, err.message);
		return;
	}
	const char *nl = strrchr(out, '\n');
	const char *line = out;
	/* the last non-empty line is ours */
	if (nl && nl > out) {
		const char *q = nl - 1;
		while (q > out && q[-1] != '\n')
			q--;
		line = q;
	}
	tap_near(atof(line), want, 1e-9, what);
}

static void sdl_error(const char *text, const char *msg, const char *what)
{
	struct nb_error err;
	const char *out = run(text, &err);
	int ok = !out && strstr(err.message, msg) != NULL;
	if (!tap_ok(ok, "%s", what))
		printf("# got: %s\n", out ? "(parsed)" : err.message);
}

static void test_sdl(void)
{
	struct nb_error err;
	const char *inc = run("#include \"functions.inc\"\n#include \"math.inc\"\n#include \"transforms.inc\"\n"
			      "#declare T = vtransform(<1, 2, 3>, transform { scale 2 translate x });\n"
			      "#debug concat(vstr(3, T, \",\", 0, 3), \"\\n\")\n", &err);
	if (!tap_ok(inc && strstr(inc, "3.000,4.000,6.000"), "functions.inc, math.inc and transforms.inc parse; vtransform"))
		printf("# %s\n", inc ? inc : err.message);
	sdl_value("#declare F = function { 1 + 2 * 3 < 8 & 1 | 0 }", "F(0,0,0)", 1, "precedence: | < & < cmp < + < *");
	sdl_value("#declare F = function(a, b) { a - b - 1 }", "F(5, 2)", 2, "parameters, left to right");
	sdl_value("#declare F = function { x < y < z }", "F(1, 2, 0.5)", 0, "comparisons chain left to right");
	sdl_value("#declare F = function { 2 - -x }", "F(1, 0, 0)", 3, "unary minus after an operator");
	sdl_value("#declare F = function { u*100 + v }", "F(2, 3, 7)", 203, "u and v are x and y");
	sdl_value("#declare F = function { x + 1 } #declare G = function { F(x, y, z) * 2 + F(F(x,y,z),0,0) }",
		  "G(1, 0, 0)", 7, "nested calls of declared functions");
	sdl_value("#declare vv = 3; #declare F = function { x * vv } #declare vv = 4;", "F(2, 0, 0)", 6,
		  "a float identifier is its value when the function is declared");
	sdl_value("#declare F = function { sum(i, 1, 3, sum(j, 1, i, j)) }", "F(0, 0, 0)", 10, "nested sum");
	sdl_value("#declare F = function { select(x, 1, 2) }", "F(0, 0, 0)", 2, "select with 3 arguments");
	sdl_value("#declare F = function { degrees(x) + radians(y) + log(z) + ln(z) + ceil(-x) + floor(x) + acosh(z) }",
		  "F(0.7, 0.3, 2.5)", 42.9933116244322093, "built-ins (povray: 42.9933116244)");
	sdl_value("#declare F = function(x) { x * 2 }", "F(3)", 6, "a parameter named x");
	sdl_value("", "f_sphere(1, 2, 2, 1)", 2, "f_sphere from functions.inc");
	sdl_value("", "f_noise3d(0.3, 0.4, 0.5)", 0.4758712669333868, "f_noise3d (povray: 0.4758712669333868)");
	sdl_value("", "f_snoise3d(0.3, 0.4, 0.5)", 2 * 0.4758712669333868 - 1, "f_snoise3d = 2 f_noise3d - 1");
	sdl_value("#include \"math.inc\"", "sgn(-3) + even(4) * 10 + clip(5, 0, 2) * 100", -1 + 10 + 200,
		  "math.inc's function helpers");
	sdl_value("#declare S = function { spline { linear_spline 0, <1, 2, 3> 1, <3, 5, 7> 2, <0, 0, 1> } }\n"
		  "#declare G = function { S(x).y * 2 + S(y).z }", "G(0.5, 1.5, 0)", 11, "spline functions (povray: 11)");
	sdl_value("#declare P = function { pigment { rgb <0.25, 0.5, 0.75> } }\n"
		  "#declare Q = function { P(x, y, z).blue * 2 + P(x, y, z).gray }", "Q(1, 2, 3)", 1.95425,
		  "pigment functions, .blue and .gray (povray: 1.95425)");
	sdl_value("#declare R = function { pattern { gradient x } }", "R(1.25, 2, 3) + R(-0.25, 0, 0) * 10", 7.75,
		  "pattern functions (povray: 0.25, 0.75)");
	sdl_error("#declare P = function { pigment { rgb 1 } } #declare G = function { P(x, y, z) * 2 }",
		  "Expected '.'", "a vector function needs a member");
	scene_clock = 0.5;
	sdl_value("#declare F = function { x * clock + pi }", "F(2, 0, 0)", 1 + M_PI,
		  "clock and pi are constants in a function (povray +K0.5: 4.1415926536)");
	scene_clock = 0;
	sdl_error("#declare F = function { 2^3 }", "operator", "^ is refused as in POV-Ray 3.7");
	sdl_error("#declare R = 3; #declare F = function (R) { R * 2 }", "parameter identifier",
		  "a declared identifier as a parameter is refused as in POV-Ray 3.7");
	sdl_error("#declare F = function { !x }", "sign or operand", "! is refused as in POV-Ray 3.7");
	sdl_error("#declare F = function { x + y + z } #declare G = function { F(x, y) }",
		  "Invalid number of parameters: 2 supplied, 3 required!", "argument count checked");
	sdl_error("#declare F = function { F(x, y, z) }", "Recursive function calls are not allowed",
		  "a function calling itself is refused");
	sdl_error("#declare F = function { internal(200) }", "Unknown internal function", "unknown internal(N)");
	sdl_error("#declare F = function { foo * 2 }", "foo", "undeclared identifier named");
	/* hostile depth: refused with a message, not a stack overflow */
	static char deep[32768];
	strcpy(deep, "#declare F = function { x");
	for (int i = 0; i < 5000; i++)
		strcat(deep, "+x");
	strcat(deep, " }");
	sdl_error(deep, "too complex", "an expression 5000 deep is refused");
	strcpy(deep, "#declare F = function { ");
	for (int i = 0; i < 5000; i++)
		strcat(deep, "-");
	strcat(deep, "x }");
	sdl_error(deep, "nested too deeply", "5000 unary minus signs are refused");
}

int main(void)
{
	nb_arena_init(&arena);
	test_builtins();
	test_operators();
	test_loops_calls();
	test_internal();
	test_batch();
	test_sdl();
	nb_arena_release(&arena);
	return tap_done();
}
