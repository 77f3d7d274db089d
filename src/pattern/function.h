/* function.h: POV-Ray 3.7's user functions (`function { }`), compiled to a small batch VM.
 *
 * The SDL side (sdl/parse_function.c) builds an expression tree of struct nb_fn_node in an
 * arena; nb_function_compile turns it once into a flat register program. Calls of other
 * user functions are inlined at compile time (their trees are kept), so the program has no
 * call stack, and a function that reaches itself is refused there. Evaluation walks the
 * program once per instruction over a block of points (structure of arrays): one dispatch
 * serves the whole block, and a single point is the same program over a block of one, so
 * batched and single results agree bit for bit.
 *
 * A compiled function is read-only: evaluation is thread-safe, allocation-free and keeps
 * its registers on the caller's stack.
 *
 * Operators and their meaning are POV-Ray's (source/parser/parser_functions.cpp,
 * source/backend/vm/fnpovfpu.cpp): comparisons and & | give 0 or 1, select(a,b,c[,d]),
 * sum/prod(i, lo, hi, expr) loop while i <= hi, mod is fmod, int truncates. */
#ifndef NB_PATTERN_FUNCTION_H
#define NB_PATTERN_FUNCTION_H

#include <stddef.h>

#include "core/arena.h"
#include "math/vec.h"
#include "nimbus/nimbus.h"
#include "pattern/pattern.h"

enum nb_fn_kind {
	NB_FN_CONST,    /* value */
	NB_FN_PARAM,    /* index: parameter of the function the tree belongs to */
	NB_FN_LOOPVAR,  /* index: loop variable of the index-th enclosing sum/prod (0 = outermost) */
	NB_FN_NEG,      /* args[0] */
	NB_FN_ADD, NB_FN_SUB, NB_FN_MUL, NB_FN_DIV,               /* args[0] op args[1] */
	NB_FN_LT, NB_FN_LE, NB_FN_GT, NB_FN_GE, NB_FN_EQ, NB_FN_NE, /* 0 or 1 */
	NB_FN_AND, NB_FN_OR,                                      /* 0 or 1 */
	NB_FN_BUILTIN,  /* index: enum nb_fn_builtin over n_args arguments */
	NB_FN_SELECT,   /* 3 or 4 args */
	NB_FN_SUM, NB_FN_PROD, /* args: lo, hi, body; the body reads the variable as LOOPVAR */
	NB_FN_CALL,     /* callee: a user function, args; component for vector callees */
	NB_FN_INTERNAL, /* index: internal(N), args: x, y, z and its parameters */
	NB_FN_PATTERN   /* pattern: args x, y, z; the value after warps, frequency and wave */
};

enum nb_fn_builtin {
	NB_FNB_ABS, NB_FNB_ACOS, NB_FNB_ACOSH, NB_FNB_ASIN, NB_FNB_ASINH, NB_FNB_ATAN,
	NB_FNB_ATANH, NB_FNB_CEIL, NB_FNB_COS, NB_FNB_COSH, NB_FNB_DEGREES, NB_FNB_EXP,
	NB_FNB_FLOOR, NB_FNB_INT, NB_FNB_LN, NB_FNB_LOG, NB_FNB_RADIANS, NB_FNB_SIN,
	NB_FNB_SINH, NB_FNB_SQRT, NB_FNB_TAN, NB_FNB_TANH,        /* one argument */
	NB_FNB_ATAN2, NB_FNB_MOD, NB_FNB_POW,                      /* two */
	NB_FNB_MIN, NB_FNB_MAX                                     /* two or more */
};

struct nb_function;

struct nb_fn_node {
	enum nb_fn_kind kind;
	int index;
	double value;
	int n_args;
	struct nb_fn_node **args;
	const struct nb_function *callee; /* NB_FN_CALL */
	int component;                    /* NB_FN_CALL of a vector function: 0..4 */
	const struct nb_pattern *pattern; /* NB_FN_PATTERN */
};

/* The vector source of `function { pigment { } }` (5 components: r g b filter transmit)
 * and `function { transform { } }` (3: x y z): fills out[0..dim-1] for point p. Must be
 * thread-safe. */
typedef void (*nb_fn_vector)(const void *data, nb_vec3 p, double out[5]);

/* One instruction; registers are indices into the block's register file. */
struct nb_fn_insn {
	unsigned short op, dst, a, b, c, d;
	union { double k; const void *ptr; int target; } u;
};

struct nb_function {
	int n_params;                  /* float functions: 1..; vector functions: 3 */
	int dim;                       /* 1 float; 3 transform; 5 pigment */
	const char *const *param_names; /* for messages; may be NULL */
	const struct nb_fn_node *body; /* float functions */
	nb_fn_vector vector;           /* vector functions */
	const void *vector_data;
	const int *noise_generator;    /* global_settings' generator, read at each evaluation
	                                  (f_noise3d); NULL = 2 */
	/* set by nb_function_compile */
	struct nb_fn_insn *code;
	int n_code, n_regs, result;
};

/* Limits of the compiler: beyond them a function is refused ("too complex"). MAX_DEPTH
 * bounds the expression depth, inlined calls included (the compiler recurses over it;
 * 1000 levels keep within an 8 MiB stack even with AddressSanitizer's larger frames). */
enum { NB_FN_MAX_REGS = 1024, NB_FN_MAX_INLINE = 64, NB_FN_MAX_CODE = 1 << 20,
       NB_FN_MAX_DEPTH = 1000 };

/* Compiles fn->body (float functions) into fn->code, allocated in `arena`; vector functions
 * need no code. Constant sub-expressions are folded. Fails with NB_ERR_PARSE (message in
 * err) when the function reaches itself through calls ("Recursive function calls are not
 * allowed"), is too complex, or with NB_ERR_NOMEM. */
int nb_function_compile(struct nb_function *fn, struct nb_arena *arena, struct nb_error *err);

/* The value of a compiled float function for args[0..n_params-1]. */
double nb_function_eval(const struct nb_function *fn, const double *args);

/* nb_function_eval at (x, y, z), further parameters 0, bit for bit; the fast path of one
 * point of a function of x, y, z (isosurfaces). */
double nb_function_eval_xyz(const struct nb_function *fn, double x, double y, double z);

/* nb_function_eval over n points: args[k][i] is parameter k of point i; out[i] is bit for
 * bit what nb_function_eval gives. `out` may not alias the inputs. */
void nb_function_eval_n(const struct nb_function *fn, size_t n, const double *const *args,
			double *out);

/* A vector function's components at (x, y, z) = args[0..2]; out[0..dim-1] are set, the rest
 * 0. A float function gives its value in out[0]. */
void nb_function_eval_vector(const struct nb_function *fn, const double *args, double out[5]);

/* nb_pattern_fn for NB_PAT_CALLBACK: `data` is a compiled float function, p gives its first
 * three parameters (x, y, z); further parameters are 0. */
double nb_function_pattern_value(const void *data, nb_vec3 p);

/* The same over n points (structure of arrays), bit for bit; for a batch callback in the
 * pattern engine. `out` may not alias the inputs. */
void nb_function_pattern_values(const void *data, size_t n, const double *xs, const double *ys,
				const double *zs, double *out);

/* ---- internal(N) (fn_internal.c) ---- */

/* POV-Ray 3.7's internal function N (functions.inc numbering): its name and how many
 * arguments it takes (x, y, z included); NULL name when N is unknown. */
struct nb_fn_internal {
	const char *name;
	int n_args;
	double (*eval)(const double *a, int global_generator);
};
const struct nb_fn_internal *nb_fn_internal_find(int n);

#endif
