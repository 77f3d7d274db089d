/* function.c: the user-function compiler and its block interpreter (see function.h).
 *
 * Registers are allotted as a stack: parameters first, then each sub-expression takes the
 * next free register and gives back those of its operands, so the register file is as deep
 * as the expression, not as long. The interpreter runs each instruction over every lane of
 * a block before moving on; sum/prod loops jump as a whole block while any lane still has
 * i <= hi, and a lane only accumulates while its own condition holds. */
#include "pattern/function.h"

#include <limits.h>
#include <math.h>
#include <string.h>

#include "core/error.h"

enum op {
	OP_CONST, OP_MOV, OP_NEG, OP_ADD, OP_SUB, OP_MUL, OP_DIV,
	OP_LT, OP_LE, OP_GT, OP_GE, OP_EQ, OP_NE, OP_AND, OP_OR,
	OP_ABS, OP_ACOS, OP_ACOSH, OP_ASIN, OP_ASINH, OP_ATAN, OP_ATANH, OP_CEIL, OP_COS,
	OP_COSH, OP_DEGREES, OP_EXP, OP_FLOOR, OP_INT, OP_LN, OP_LOG, OP_RADIANS, OP_SIN,
	OP_SINH, OP_SQRT, OP_TAN, OP_TANH,
	OP_ATAN2, OP_MOD, OP_POW, OP_MIN, OP_MAX,
	OP_SELECT3, OP_SELECT4,
	OP_INTERNAL, /* dst <- internal u.ptr over registers a .. a+b-1 */
	OP_PATTERN,  /* dst <- pattern u.ptr at (a, b, c) */
	OP_VECTOR,   /* dst <- component d of vector function u.ptr at (a, b, c) */
	OP_LOOP_TEST, /* no lane has a <= b: jump to u.target */
	OP_LOOP_SUM,  /* lanes with a <= b: dst += c; then a += 1 everywhere; jump to u.target */
	OP_LOOP_PROD,
	/* an operand that is a constant rides in the instruction (u.k) */
	OP_ADDK, OP_MULK, OP_SUBK /* a - k */, OP_KSUB /* k - a */, OP_DIVK /* a / k */,
	OP_KDIV /* k / a */
};

/* The first builtin opcode, in enum nb_fn_builtin order. */
#define OP_BUILTIN0 OP_ABS

/* ---- compiler ---- */

struct compiler {
	struct nb_function *fn;
	struct nb_arena *arena;
	struct nb_error *err;
	struct nb_fn_insn *code;
	int n, cap;
	int next_reg, max_reg;
	const struct nb_function *inlining[NB_FN_MAX_INLINE]; /* the call chain being inlined */
	int depth;
	int recursion; /* compile_node frames open: bounds the C stack on hostile input */
};

/* Where one tree's PARAM and LOOPVAR nodes live while it is compiled. */
struct scope {
	const int *params;
	int loopvars[64];
	int n_loops;
};

static int emit(struct compiler *c, struct nb_fn_insn in)
{
	if (c->n == c->cap) {
		int cap = c->cap ? 2 * c->cap : 64;
		if (cap > NB_FN_MAX_CODE)
			return nb_error_set(c->err, NB_ERR_PARSE, "function is too complex");
		struct nb_fn_insn *code = nb_arena_alloc(c->arena, (size_t)cap * sizeof *code);
		if (!code)
			return nb_error_set(c->err, NB_ERR_NOMEM, "out of memory");
		if (c->n)
			memcpy(code, c->code, (size_t)c->n * sizeof *code);
		c->code = code;
		c->cap = cap;
	}
	c->code[c->n++] = in;
	return NB_OK;
}

static int new_reg(struct compiler *c, int *r)
{
	*r = 0;
	if (c->next_reg >= NB_FN_MAX_REGS)
		return nb_error_set(c->err, NB_ERR_PARSE, "function is too complex");
	*r = c->next_reg++;
	if (c->next_reg > c->max_reg)
		c->max_reg = c->next_reg;
	return NB_OK;
}

static struct nb_fn_insn insn(int op, int dst, int a, int b)
{
	struct nb_fn_insn in;
	memset(&in, 0, sizeof in);
	in.op = (unsigned short)op;
	in.dst = (unsigned short)dst;
	in.a = (unsigned short)a;
	in.b = (unsigned short)b;
	return in;
}

static int int_of(double v)
{
	/* x86's cvttsd2si, which POV-Ray's (int) cast compiles to: out of range and NaN give
	 * INT_MIN (measured: int(3e10) is -2147483648 in POV-Ray 3.7). */
	if (!(v > -2147483649.0 && v < 2147483648.0))
		return INT_MIN;
	return (int)v;
}

static double builtin1(int op, double a)
{
	switch (op) {
	case OP_NEG: return -a;
	case OP_ABS: return fabs(a);
	case OP_ACOS: return acos(a);
	case OP_ACOSH: return acosh(a);
	case OP_ASIN: return asin(a);
	case OP_ASINH: return asinh(a);
	case OP_ATAN: return atan(a);
	case OP_ATANH: return atanh(a);
	case OP_CEIL: return ceil(a);
	case OP_COS: return cos(a);
	case OP_COSH: return cosh(a);
	case OP_DEGREES: return a * 180.0 / M_PI;
	case OP_EXP: return exp(a);
	case OP_FLOOR: return floor(a);
	case OP_INT: return int_of(a);
	case OP_LN: return log(a);
	case OP_LOG: return log10(a);
	case OP_RADIANS: return a * M_PI / 180.0;
	case OP_SIN: return sin(a);
	case OP_SINH: return sinh(a);
	case OP_SQRT: return sqrt(a);
	case OP_TAN: return tan(a);
	case OP_TANH: return tanh(a);
	default: return 0.0;
	}
}

static double builtin2(int op, double a, double b)
{
	switch (op) {
	case OP_ADD: return a + b;
	case OP_SUB: return a - b;
	case OP_MUL: return a * b;
	case OP_DIV: return a / b;
	case OP_LT: return a < b;
	case OP_LE: return a <= b;
	case OP_GT: return a > b;
	case OP_GE: return a >= b;
	case OP_EQ: return a == b;
	case OP_NE: return a != b;
	case OP_AND: return (double)(a != 0.0) * (double)(b != 0.0);
	case OP_OR: return (double)(a != 0.0) + (double)(b != 0.0) != 0.0;
	case OP_ATAN2: return atan2(a, b);
	case OP_MOD: return fmod(a, b);
	case OP_POW: return pow(a, b);
	case OP_MIN: return a < b ? a : b;
	case OP_MAX: return a > b ? a : b;
	default: return 0.0;
	}
}

static double select_of(double a, double b, double c, double d, int four)
{
	if (four)
		return a < 0.0 ? b : a == 0.0 ? c : d;
	return a < 0.0 ? b : c;
}

static int compile_node(struct compiler *c, const struct nb_fn_node *nd, struct scope *sc, int *out);

static int binary_op(enum nb_fn_kind k)
{
	static const int ops[] = {
		[NB_FN_ADD] = OP_ADD, [NB_FN_SUB] = OP_SUB, [NB_FN_MUL] = OP_MUL, [NB_FN_DIV] = OP_DIV,
		[NB_FN_LT] = OP_LT, [NB_FN_LE] = OP_LE, [NB_FN_GT] = OP_GT, [NB_FN_GE] = OP_GE,
		[NB_FN_EQ] = OP_EQ, [NB_FN_NE] = OP_NE, [NB_FN_AND] = OP_AND, [NB_FN_OR] = OP_OR
	};
	return ops[k];
}

/* A node whose value is known at compile time (POV-Ray folds the same ones, with the same
 * libm calls, so folding changes no result). */
static int const_value_at(const struct nb_fn_node *nd, double *v, int depth)
{
	double k[2];
	int op;
	if (depth > NB_FN_MAX_DEPTH)
		return 0;
	switch (nd->kind) {
	case NB_FN_CONST:
		*v = nd->value;
		return 1;
	case NB_FN_NEG:
		op = OP_NEG;
		break;
	case NB_FN_BUILTIN:
		if (nd->index >= NB_FNB_MIN)
			return 0;
		op = OP_BUILTIN0 + nd->index;
		break;
	case NB_FN_ADD: case NB_FN_SUB: case NB_FN_MUL: case NB_FN_DIV: case NB_FN_LT:
	case NB_FN_LE: case NB_FN_GT: case NB_FN_GE: case NB_FN_EQ: case NB_FN_NE:
	case NB_FN_AND: case NB_FN_OR:
		op = binary_op(nd->kind);
		break;
	default:
		return 0;
	}
	for (int i = 0; i < nd->n_args && i < 2; i++)
		if (!const_value_at(nd->args[i], &k[i], depth + 1))
			return 0;
	*v = nd->n_args == 1 ? builtin1(op, k[0]) : builtin2(op, k[0], k[1]);
	return 1;
}

static int const_value(const struct nb_fn_node *nd, double *v)
{
	return const_value_at(nd, v, 0);
}


/* Compiles args[0..n) into consecutive fresh registers starting at *first. */
static int compile_args(struct compiler *c, const struct nb_fn_node *nd, struct scope *sc,
			int *first)
{
	int s, r;
	*first = c->next_reg;
	for (int i = 0; i < nd->n_args; i++) {
		int base = c->next_reg;
		if ((s = compile_node(c, nd->args[i], sc, &r)))
			return s;
		/* keep the result in register base, whatever the argument's own stack did */
		c->next_reg = base;
		int dst;
		if ((s = new_reg(c, &dst)))
			return s;
		if (r != dst && (s = emit(c, insn(OP_MOV, dst, r, 0))))
			return s;
	}
	return NB_OK;
}

static int compile_const(struct compiler *c, double v, int *out)
{
	int s, r;
	if ((s = new_reg(c, &r)))
		return s;
	struct nb_fn_insn in = insn(OP_CONST, r, 0, 0);
	in.u.k = v;
	*out = r;
	return emit(c, in);
}

/* Compiles each argument into a register of its own (a parameter's is used in place) and
 * keeps them live; regs[i] says where argument i is. */
static int compile_operands(struct compiler *c, const struct nb_fn_node *nd, struct scope *sc,
			    int *regs)
{
	int s;
	for (int i = 0; i < nd->n_args; i++)
		if ((s = compile_node(c, nd->args[i], sc, &regs[i])))
			return s;
	return NB_OK;
}

/* Takes back the operands' registers and gives the result the first free one. Instructions
 * read a lane's operands before writing its result, so the result may share a register
 * with an operand. */
static int result_reg(struct compiler *c, int base, int *dst)
{
	c->next_reg = base;
	return new_reg(c, dst);
}

/* One- and two-operand operations, min/max chains and select. */
static int compile_simple(struct compiler *c, const struct nb_fn_node *nd, struct scope *sc,
			  int op, int *out)
{
	int s, dst = 0, base = c->next_reg, regs[8] = {0};
	double k;
	if (const_value(nd, &k))
		return compile_const(c, k, out);
	if (nd->n_args == 2 && (op == OP_ADD || op == OP_MUL || op == OP_SUB || op == OP_DIV)) {
		int left = const_value(nd->args[0], &k), right = !left && const_value(nd->args[1], &k);
		if (left || right) {
			static const int kop[][2] = {{OP_ADDK, OP_ADDK}, {OP_KSUB, OP_SUBK},
						     {OP_MULK, OP_MULK}, {OP_KDIV, OP_DIVK}};
			int row = op == OP_ADD ? 0 : op == OP_SUB ? 1 : op == OP_MUL ? 2 : 3, r = 0;
			if ((s = compile_node(c, nd->args[left ? 1 : 0], sc, &r)) ||
			    (s = result_reg(c, base, &dst)))
				return s;
			struct nb_fn_insn in = insn(kop[row][right], dst, r, 0);
			in.u.k = k;
			*out = dst;
			return emit(c, in);
		}
	}
	if (op == OP_SELECT3 || nd->n_args <= 2) {
		if ((s = compile_operands(c, nd, sc, regs)) || (s = result_reg(c, base, &dst)))
			return s;
		struct nb_fn_insn in = insn(op, dst, regs[0], nd->n_args > 1 ? regs[1] : 0);
		if (op == OP_SELECT3) {
			in.op = nd->n_args == 4 ? OP_SELECT4 : OP_SELECT3;
			in.c = (unsigned short)regs[2];
			in.d = (unsigned short)regs[nd->n_args == 4 ? 3 : 2];
		}
		*out = dst;
		return emit(c, in);
	}
	/* min/max of several: a chain, left to right, accumulating in a register of its own */
	int acc = 0, r = 0;
	if ((s = compile_node(c, nd->args[0], sc, &r)) || (s = result_reg(c, base, &acc)) ||
	    (s = emit(c, insn(OP_MOV, acc, r, 0))))
		return s;
	for (int i = 1; i < nd->n_args; i++) {
		if ((s = compile_node(c, nd->args[i], sc, &r)) || (s = emit(c, insn(op, acc, acc, r))))
			return s;
		c->next_reg = acc + 1;
	}
	*out = acc;
	return NB_OK;
}

static int compile_loop(struct compiler *c, const struct nb_fn_node *nd, struct scope *sc, int *out)
{
	int s, r = 0, lo = 0, hi = 0, acc = 0, var = 0;
	if (sc->n_loops >= (int)(sizeof sc->loopvars / sizeof sc->loopvars[0]))
		return nb_error_set(c->err, NB_ERR_PARSE, "function is too complex");
	if ((s = new_reg(c, &acc)) || (s = new_reg(c, &var)) || (s = new_reg(c, &hi)))
		return s;
	struct nb_fn_insn k = insn(OP_CONST, acc, 0, 0);
	k.u.k = nd->kind == NB_FN_SUM ? 0.0 : 1.0;
	if ((s = emit(c, k)))
		return s;
	if ((s = compile_node(c, nd->args[0], sc, &lo)) || (s = emit(c, insn(OP_MOV, var, lo, 0))))
		return s;
	c->next_reg = hi + 1;
	if ((s = compile_node(c, nd->args[1], sc, &r)) || (s = emit(c, insn(OP_MOV, hi, r, 0))))
		return s;
	c->next_reg = hi + 1;
	int top = c->n;
	struct nb_fn_insn test = insn(OP_LOOP_TEST, 0, var, hi);
	if ((s = emit(c, test)))
		return s;
	sc->loopvars[sc->n_loops++] = var;
	s = compile_node(c, nd->args[2], sc, &r);
	sc->n_loops--;
	if (s)
		return s;
	struct nb_fn_insn step = insn(nd->kind == NB_FN_SUM ? OP_LOOP_SUM : OP_LOOP_PROD, acc, var, hi);
	step.c = (unsigned short)r;
	step.u.target = top;
	if ((s = emit(c, step)))
		return s;
	c->code[top].u.target = c->n;
	c->next_reg = acc + 1;
	*out = acc;
	return NB_OK;
}

/* Inlines a call: the arguments go to fresh registers that the callee's tree reads as its
 * parameters. */
static int compile_call(struct compiler *c, const struct nb_fn_node *nd, struct scope *sc, int *out)
{
	const struct nb_function *callee = nd->callee;
	int s, dst = 0, base = c->next_reg;
	for (int i = 0; i < c->depth; i++)
		if (c->inlining[i] == callee)
			return nb_error_set(c->err, NB_ERR_PARSE, "Recursive function calls are not allowed!");
	if (c->depth >= NB_FN_MAX_INLINE)
		return nb_error_set(c->err, NB_ERR_PARSE, "function calls are nested too deeply");
	if (callee->dim > 1) {
		int regs[3] = {0};
		if ((s = compile_operands(c, nd, sc, regs)) || (s = result_reg(c, base, &dst)))
			return s;
		/* a spline function's one parameter stands in for y and z, which it ignores */
		for (int i = nd->n_args; i < 3; i++)
			regs[i] = regs[0];
		struct nb_fn_insn in = insn(OP_VECTOR, dst, regs[0], regs[1]);
		in.c = (unsigned short)regs[2];
		in.d = (unsigned short)nd->component;
		in.u.ptr = callee;
		*out = dst;
		return emit(c, in);
	}
	/* the callee only reads its parameters: they can be any registers */
	int params[256] = {0};
	if (nd->n_args > 256)
		return nb_error_set(c->err, NB_ERR_PARSE, "function is too complex");
	if ((s = compile_operands(c, nd, sc, params)))
		return s;
	struct scope inner = {.params = params};
	c->inlining[c->depth++] = callee;
	int r = 0;
	s = compile_node(c, callee->body, &inner, &r);
	c->depth--;
	if (s)
		return s;
	if ((s = result_reg(c, base, &dst)))
		return s;
	if (r != dst && (s = emit(c, insn(OP_MOV, dst, r, 0))))
		return s;
	*out = dst;
	return NB_OK;
}

static int compile_kind(struct compiler *c, const struct nb_fn_node *nd, struct scope *sc, int *out);

static int compile_node(struct compiler *c, const struct nb_fn_node *nd, struct scope *sc, int *out)
{
	*out = 0;
	if (c->recursion >= NB_FN_MAX_DEPTH)
		return nb_error_set(c->err, NB_ERR_PARSE, "function is too complex");
	c->recursion++;
	int s = compile_kind(c, nd, sc, out);
	c->recursion--;
	return s;
}

static int compile_kind(struct compiler *c, const struct nb_fn_node *nd, struct scope *sc, int *out)
{
	int s, first = 0, base = c->next_reg, dst = 0;
	switch (nd->kind) {
	case NB_FN_CONST: {
		if ((s = new_reg(c, &dst)))
			return s;
		struct nb_fn_insn in = insn(OP_CONST, dst, 0, 0);
		in.u.k = nd->value;
		*out = dst;
		return emit(c, in);
	}
	case NB_FN_PARAM:
		*out = sc->params[nd->index];
		return NB_OK;
	case NB_FN_LOOPVAR:
		*out = sc->loopvars[nd->index];
		return NB_OK;
	case NB_FN_NEG:
		return compile_simple(c, nd, sc, OP_NEG, out);
	case NB_FN_BUILTIN:
		return compile_simple(c, nd, sc, OP_BUILTIN0 + nd->index, out);
	case NB_FN_SELECT:
		return compile_simple(c, nd, sc, OP_SELECT3, out);
	case NB_FN_SUM:
	case NB_FN_PROD:
		return compile_loop(c, nd, sc, out);
	case NB_FN_CALL:
		return compile_call(c, nd, sc, out);
	case NB_FN_INTERNAL: {
		if ((s = compile_args(c, nd, sc, &first)) || (s = result_reg(c, base, &dst)))
			return s;
		struct nb_fn_insn in = insn(OP_INTERNAL, dst, first, nd->n_args);
		in.u.ptr = nb_fn_internal_find(nd->index);
		*out = dst;
		return emit(c, in);
	}
	case NB_FN_PATTERN: {
		/* the pattern engine's batch call may not write over its inputs: a fresh
		 * register above them, moved down afterwards */
		int regs[3] = {0}, tmp = 0;
		if ((s = compile_operands(c, nd, sc, regs)) || (s = new_reg(c, &tmp)))
			return s;
		struct nb_fn_insn in = insn(OP_PATTERN, tmp, regs[0], regs[1]);
		in.c = (unsigned short)regs[2];
		in.u.ptr = nd->pattern;
		if ((s = emit(c, in)) || (s = result_reg(c, base, &dst)))
			return s;
		*out = dst;
		return emit(c, insn(OP_MOV, dst, tmp, 0));
	}
	default:
		return compile_simple(c, nd, sc, binary_op(nd->kind), out);
	}
}

int nb_function_compile(struct nb_function *fn, struct nb_arena *arena, struct nb_error *err)
{
	if (fn->dim > 1 || !fn->body)
		return NB_OK;
	if (fn->n_params > 256)
		return nb_error_set(err, NB_ERR_PARSE, "function has too many parameters");
	struct compiler c = {.fn = fn, .arena = arena, .err = err};
	int params[256];
	for (int i = 0; i < fn->n_params; i++)
		params[i] = i;
	c.next_reg = c.max_reg = fn->n_params;
	c.inlining[c.depth++] = fn;
	struct scope sc = {.params = params};
	int r = 0, s = compile_node(&c, fn->body, &sc, &r);
	if (s)
		return s;
	fn->code = c.code;
	fn->n_code = c.n;
	fn->n_regs = c.max_reg;
	fn->result = r;
	return NB_OK;
}

/* ---- interpreter ---- */

/* Register file of one block: NB_FN_MAX_REGS registers of at least 8 lanes fit. */
enum { FILE_DOUBLES = 8192, MAX_LANES = 64 };

static int global_gen(const struct nb_function *fn)
{
	return fn->noise_generator ? *fn->noise_generator : 2;
}

static void run_internal(const struct nb_function *fn, const struct nb_fn_insn *in, double *R,
			 int lanes, int stride)
{
	const struct nb_fn_internal *f = in->u.ptr;
	double a[32];
	int gen = global_gen(fn);
	for (int i = 0; i < lanes; i++) {
		for (int k = 0; k < in->b && k < 32; k++)
			a[k] = R[(in->a + k) * stride + i];
		R[in->dst * stride + i] = f->eval(a, gen);
	}
}

static void run_vector(const struct nb_fn_insn *in, double *R, int lanes, int stride)
{
	const struct nb_function *callee = in->u.ptr;
	for (int i = 0; i < lanes; i++) {
		double v[5] = {0, 0, 0, 0, 0};
		nb_vec3 p = nb_v3(R[in->a * stride + i], R[in->b * stride + i], R[in->c * stride + i]);
		callee->vector(callee->vector_data, p, v);
		R[in->dst * stride + i] = v[in->d];
	}
}

static void run_pattern(const struct nb_fn_insn *in, double *R, int lanes, int stride)
{
	nb_pattern_eval_n(in->u.ptr, (size_t)lanes, R + in->a * stride, R + in->b * stride,
			  R + in->c * stride, R + in->dst * stride);
}

/* Some lane still loops. */
static int any_le(const double *a, const double *b, int lanes)
{
	for (int i = 0; i < lanes; i++)
		if (a[i] <= b[i])
			return 1;
	return 0;
}

/* Runs fn's program over `lanes` lanes of register file R (register r, lane i at
 * R[r*stride+i]); the parameters are already in place. Always inlined into run() and
 * run1(), so the one-point program (isosurfaces call it millions of times per image)
 * compiles without its lane loops. */
static inline __attribute__((always_inline)) void run_lanes(const struct nb_function *fn,
							     double *R, int lanes, int stride)
{
	const struct nb_fn_insn *code = fn->code;
	for (int pc = 0; pc < fn->n_code; pc++) {
		const struct nb_fn_insn *in = &code[pc];
		double *d = R + in->dst * stride;
		const double *a = R + in->a * stride, *b = R + in->b * stride;
		const double *c = R + in->c * stride, *e = R + in->d * stride;
		int i;
		switch (in->op) {
		case OP_CONST: for (i = 0; i < lanes; i++) d[i] = in->u.k; break;
		case OP_MOV: for (i = 0; i < lanes; i++) d[i] = a[i]; break;
		case OP_ADD: for (i = 0; i < lanes; i++) d[i] = a[i] + b[i]; break;
		case OP_SUB: for (i = 0; i < lanes; i++) d[i] = a[i] - b[i]; break;
		case OP_MUL: for (i = 0; i < lanes; i++) d[i] = a[i] * b[i]; break;
		case OP_DIV: for (i = 0; i < lanes; i++) d[i] = a[i] / b[i]; break;
		case OP_NEG: for (i = 0; i < lanes; i++) d[i] = -a[i]; break;
		case OP_ADDK: for (i = 0; i < lanes; i++) d[i] = a[i] + in->u.k; break;
		case OP_MULK: for (i = 0; i < lanes; i++) d[i] = a[i] * in->u.k; break;
		case OP_SUBK: for (i = 0; i < lanes; i++) d[i] = a[i] - in->u.k; break;
		case OP_KSUB: for (i = 0; i < lanes; i++) d[i] = in->u.k - a[i]; break;
		case OP_DIVK: for (i = 0; i < lanes; i++) d[i] = a[i] / in->u.k; break;
		case OP_KDIV: for (i = 0; i < lanes; i++) d[i] = in->u.k / a[i]; break;
		/* the common built-ins get loops of their own, so the libm call is direct */
		case OP_SQRT: for (i = 0; i < lanes; i++) d[i] = sqrt(a[i]); break;
		case OP_SIN: for (i = 0; i < lanes; i++) d[i] = sin(a[i]); break;
		case OP_COS: for (i = 0; i < lanes; i++) d[i] = cos(a[i]); break;
		case OP_ABS: for (i = 0; i < lanes; i++) d[i] = fabs(a[i]); break;
		case OP_EXP: for (i = 0; i < lanes; i++) d[i] = exp(a[i]); break;
		case OP_FLOOR: for (i = 0; i < lanes; i++) d[i] = floor(a[i]); break;
		case OP_POW: for (i = 0; i < lanes; i++) d[i] = pow(a[i], b[i]); break;
		case OP_MIN: for (i = 0; i < lanes; i++) d[i] = a[i] < b[i] ? a[i] : b[i]; break;
		case OP_MAX: for (i = 0; i < lanes; i++) d[i] = a[i] > b[i] ? a[i] : b[i]; break;
		case OP_SELECT3: for (i = 0; i < lanes; i++) d[i] = select_of(a[i], b[i], c[i], c[i], 0); break;
		case OP_SELECT4: for (i = 0; i < lanes; i++) d[i] = select_of(a[i], b[i], c[i], e[i], 1); break;
		case OP_INTERNAL: run_internal(fn, in, R, lanes, stride); break;
		case OP_PATTERN: run_pattern(in, R, lanes, stride); break;
		case OP_VECTOR: run_vector(in, R, lanes, stride); break;
		case OP_LOOP_TEST:
			if (!any_le(a, b, lanes))
				pc = in->u.target - 1;
			break;
		case OP_LOOP_SUM:
		case OP_LOOP_PROD: {
			double *v = R + in->a * stride;
			for (i = 0; i < lanes; i++) {
				if (v[i] <= b[i])
					d[i] = in->op == OP_LOOP_SUM ? d[i] + c[i] : d[i] * c[i];
				v[i] += 1.0;
			}
			pc = in->u.target - 1;
			break;
		}
		default:
			if (in->op >= OP_ABS && in->op <= OP_TANH)
				for (i = 0; i < lanes; i++) d[i] = builtin1(in->op, a[i]);
			else
				for (i = 0; i < lanes; i++) d[i] = builtin2(in->op, a[i], b[i]);
			break;
		}
	}
}

static void run(const struct nb_function *fn, double *R, int lanes, int stride)
{
	run_lanes(fn, R, lanes, stride);
}

/* The one-point program, with threaded dispatch (GCC's labels as values): each handler
 * jumps straight to the next one's, so the branch predictor learns the program's sequence
 * instead of one shared switch. Every operation is the one run_lanes does on one lane. */
static void run1(const struct nb_function *fn, double *R)
{
#if defined(__GNUC__)
	static const void *const go[] = {
		[OP_CONST] = &&l_const, [OP_MOV] = &&l_mov, [OP_NEG] = &&l_neg,
		[OP_ADD] = &&l_add, [OP_SUB] = &&l_sub, [OP_MUL] = &&l_mul, [OP_DIV] = &&l_div,
		[OP_LT] = &&l_bin, [OP_LE] = &&l_bin, [OP_GT] = &&l_bin, [OP_GE] = &&l_bin,
		[OP_EQ] = &&l_bin, [OP_NE] = &&l_bin, [OP_AND] = &&l_bin, [OP_OR] = &&l_bin,
		[OP_ABS] = &&l_abs, [OP_ACOS] = &&l_un, [OP_ACOSH] = &&l_un, [OP_ASIN] = &&l_un,
		[OP_ASINH] = &&l_un, [OP_ATAN] = &&l_un, [OP_ATANH] = &&l_un, [OP_CEIL] = &&l_un,
		[OP_COS] = &&l_cos, [OP_COSH] = &&l_un, [OP_DEGREES] = &&l_un, [OP_EXP] = &&l_exp,
		[OP_FLOOR] = &&l_floor, [OP_INT] = &&l_un, [OP_LN] = &&l_un, [OP_LOG] = &&l_un,
		[OP_RADIANS] = &&l_un, [OP_SIN] = &&l_sin, [OP_SINH] = &&l_un, [OP_SQRT] = &&l_sqrt,
		[OP_TAN] = &&l_un, [OP_TANH] = &&l_un,
		[OP_ATAN2] = &&l_bin, [OP_MOD] = &&l_bin, [OP_POW] = &&l_pow, [OP_MIN] = &&l_min,
		[OP_MAX] = &&l_max, [OP_SELECT3] = &&l_sel3, [OP_SELECT4] = &&l_sel4,
		[OP_INTERNAL] = &&l_internal, [OP_PATTERN] = &&l_pattern, [OP_VECTOR] = &&l_vector,
		[OP_LOOP_TEST] = &&l_loop_test, [OP_LOOP_SUM] = &&l_loop, [OP_LOOP_PROD] = &&l_loop,
		[OP_ADDK] = &&l_addk, [OP_MULK] = &&l_mulk, [OP_SUBK] = &&l_subk, [OP_KSUB] = &&l_ksub,
		[OP_DIVK] = &&l_divk, [OP_KDIV] = &&l_kdiv,
	};
	const struct nb_fn_insn *code = fn->code, *in = code, *end = code + fn->n_code;
#define A R[in->a]
#define B R[in->b]
#define D R[in->dst]
#define NEXT                           \
	do {                           \
		if (++in == end)       \
			return;        \
		goto *go[in->op];      \
	} while (0)
	if (in == end)
		return;
	goto *go[in->op];
l_const: D = in->u.k; NEXT;
l_mov: D = A; NEXT;
l_neg: D = -A; NEXT;
l_add: D = A + B; NEXT;
l_sub: D = A - B; NEXT;
l_mul: D = A * B; NEXT;
l_div: D = A / B; NEXT;
l_addk: D = A + in->u.k; NEXT;
l_mulk: D = A * in->u.k; NEXT;
l_subk: D = A - in->u.k; NEXT;
l_ksub: D = in->u.k - A; NEXT;
l_divk: D = A / in->u.k; NEXT;
l_kdiv: D = in->u.k / A; NEXT;
l_sqrt: D = sqrt(A); NEXT;
l_sin: D = sin(A); NEXT;
l_cos: D = cos(A); NEXT;
l_abs: D = fabs(A); NEXT;
l_exp: D = exp(A); NEXT;
l_floor: D = floor(A); NEXT;
l_pow: D = pow(A, B); NEXT;
l_min: { double a = A, b = B; D = a < b ? a : b; } NEXT;
l_max: { double a = A, b = B; D = a > b ? a : b; } NEXT;
l_sel3: D = select_of(A, B, R[in->c], R[in->c], 0); NEXT;
l_sel4: D = select_of(A, B, R[in->c], R[in->d], 1); NEXT;
l_un: D = builtin1(in->op, A); NEXT;
l_bin: D = builtin2(in->op, A, B); NEXT;
l_internal: run_internal(fn, in, R, 1, 1); NEXT;
l_pattern: run_pattern(in, R, 1, 1); NEXT;
l_vector: run_vector(in, R, 1, 1); NEXT;
l_loop_test:
	if (!(A <= B)) {
		in = code + in->u.target;
		if (in == end)
			return;
		goto *go[in->op];
	}
	NEXT;
l_loop:
	if (A <= B)
		D = in->op == OP_LOOP_SUM ? D + R[in->c] : D * R[in->c];
	A += 1.0;
	in = code + in->u.target;
	goto *go[in->op];
#undef A
#undef B
#undef D
#undef NEXT
#else
	run_lanes(fn, R, 1, 1);
#endif
}

static int lanes_for(const struct nb_function *fn)
{
	int l = fn->n_regs > 0 ? FILE_DOUBLES / fn->n_regs : MAX_LANES;
	return l > MAX_LANES ? MAX_LANES : l < 1 ? 1 : l;
}

double nb_function_eval(const struct nb_function *fn, const double *args)
{
	double R[NB_FN_MAX_REGS];
	if (fn->dim > 1) {
		double v[5];
		nb_function_eval_vector(fn, args, v);
		return v[0];
	}
	memcpy(R, args, (size_t)fn->n_params * sizeof *R);
	run1(fn, R);
	return R[fn->result];
}

double nb_function_eval_xyz(const struct nb_function *fn, double x, double y, double z)
{
	double R[NB_FN_MAX_REGS];
	if (fn->dim > 1 || fn->n_params != 3) {
		double a[NB_FN_MAX_REGS];
		int n = fn->n_params < NB_FN_MAX_REGS ? fn->n_params : NB_FN_MAX_REGS;
		a[0] = x;
		a[1] = y;
		a[2] = z;
		for (int i = 3; i < n; i++)
			a[i] = 0.0;
		return nb_function_eval(fn, a);
	}
	R[0] = x;
	R[1] = y;
	R[2] = z;
	run1(fn, R);
	return R[fn->result];
}

void nb_function_eval_n(const struct nb_function *fn, size_t n, const double *const *args,
			double *out)
{
	double R[FILE_DOUBLES];
	if (fn->dim > 1) {
		for (size_t i = 0; i < n; i++) {
			double a[3] = {args[0][i], 0, 0};
			for (int k = 1; k < fn->n_params && k < 3; k++)
				a[k] = args[k][i];
			out[i] = nb_function_eval(fn, a);
		}
		return;
	}
	int stride = lanes_for(fn);
	for (size_t start = 0; start < n; start += (size_t)stride) {
		int lanes = n - start < (size_t)stride ? (int)(n - start) : stride;
		for (int k = 0; k < fn->n_params; k++)
			memcpy(R + k * stride, args[k] + start, (size_t)lanes * sizeof *R);
		run(fn, R, lanes, stride);
		memcpy(out + start, R + fn->result * stride, (size_t)lanes * sizeof *R);
	}
}

void nb_function_eval_vector(const struct nb_function *fn, const double *args, double out[5])
{
	for (int i = 0; i < 5; i++)
		out[i] = 0.0;
	if (fn->dim > 1) {
		/* spline functions take one parameter, pigment and transform functions three */
		nb_vec3 p = fn->n_params >= 3 ? nb_v3(args[0], args[1], args[2]) : nb_v3(args[0], 0, 0);
		fn->vector(fn->vector_data, p, out);
	} else
		out[0] = nb_function_eval(fn, args);
}

double nb_function_pattern_value(const void *data, nb_vec3 p)
{
	const struct nb_function *fn = data;
	if (fn->n_params <= 3) {
		double a[3] = {p.x, p.y, p.z};
		return nb_function_eval(fn, a);
	}
	/* per-sample path: only the parameters beyond x, y, z are cleared */
	double a[256];
	a[0] = p.x, a[1] = p.y, a[2] = p.z;
	memset(a + 3, 0, (size_t)(fn->n_params - 3) * sizeof *a);
	return nb_function_eval(fn, a);
}

void nb_function_pattern_values(const void *data, size_t n, const double *xs, const double *ys,
				const double *zs, double *out)
{
	const struct nb_function *fn = data;
	if (fn->dim == 1 && fn->n_params == 3) {
		const double *args[3] = {xs, ys, zs};
		nb_function_eval_n(fn, n, args, out);
		return;
	}
	for (size_t i = 0; i < n; i++)
		out[i] = nb_function_pattern_value(data, nb_v3(xs[i], ys[i], zs[i]));
}
