/* language.h (private to src/sdl/): the SDL's language layer, everything the SDL is as a
 * language (tokens, directives, expressions, symbols, macros, arrays, splines, random
 * streams, user files), as its files share it: the state of one parse behind
 * nb_parser.lang, and the functions they call in each other. The grammar (parse_*.c) sees
 * the language layer through parser.h only.
 *
 * Included by the language layer's files (array.c, directive.c, directive_flow.c,
 * directive_macro.c, expr.c, expr_builtin.c, fileio.c, geometry.c, rand.c, sdl.c, spline.c,
 * strings.c), by its tests that drive it directly (tests/test_directives.c, test_expr.c,
 * test_macro.c), and by one grammar file, parse_function.c (splines and the clock inside
 * function bodies). lexer.c, keywords.c and symtab.c sit below it (lexer.h, symtab.h).
 *
 * Token flow: the lexer reads raw tokens from the innermost open file; nb_lang_next() takes
 * them from a small put-back stack first, resolves identifiers, and (unless asked not to)
 * carries out a directive whenever it meets '#'. Expressions look ahead for operators
 * without carrying out directives, so `#declare A = 1 #declare B = A;` assigns A before
 * the second #declare runs, as in POV-Ray. nb_lang_next() also invokes macros (their names,
 * unless no_expand) and turns `Array[i]` into a token for that element.
 */
#ifndef NB_SDL_LANGUAGE_H
#define NB_SDL_LANGUAGE_H

#include <stdint.h>

#include "sdl/lexer.h"
#include "sdl/parser.h"
#include "sdl/symtab.h"

enum {
	NB_MAX_INCLUDE_DEPTH = 32, /* files open at once, the scene included (POV-Ray: 32) */
	NB_MAX_FRAMES = 128,       /* files and macro invocations being read at once */
	/* Scopes open at once besides the global one: POV-Ray 3.7 stops a recursion 56 macro
	 * calls deep with "Too many nested symbol tables" (measured). */
	NB_MAX_SCOPES = 56,
	NB_MAX_CONDS = 200,        /* open #if/#while (POV-Ray's conditional stack size) */
	NB_MAX_NESTING = 256,      /* expression and directive recursion */
	NB_MAX_PENDING = 4         /* put-back tokens */
};

/* A #while loop may run this many times each time it is entered: far more than a scene
 * needs, few enough that `#while (1) #end` fails in about a second instead of hanging. */
#ifndef NB_MAX_LOOP_ITERATIONS /* fuzz builds lower it with -D */
#define NB_MAX_LOOP_ITERATIONS 1000000L
#endif

/* What a #while condition read, so that #end can tell a loop that cannot end: if none
 * of these identifiers (nor the version) changed during an iteration, the condition
 * still holds. */
enum { NB_WATCH_MAX = 8 };
struct nb_watch {
	int n;
	int unknown; /* too many names, or `now`: no verdict */
	double version;
	long effects; /* c->effects when the condition was read */
	const char *name[NB_WATCH_MAX];
	const struct nb_value *ref[NB_WATCH_MAX]; /* the value the name resolved to, or NULL */
	struct nb_value val[NB_WATCH_MAX];
};

enum nb_cond_kind {
	NB_COND_IF,   /* running the taken branch of #if/#ifdef/#ifndef/#elseif */
	NB_COND_ELSE, /* running the #else branch */
	NB_COND_WHILE, /* running a #while body */
	NB_COND_MACRO, /* running a macro body; its #end returns to the caller */
	NB_COND_FOR,   /* running a #for body */
	NB_COND_SWITCH /* running a clause of a #switch (end: the switch's value) */
};

/* A #macro: where its body starts (just after the parameter list) and its parameters.
 * Lives in the parse arena. */
struct nb_macro {
	const char *name;       /* interned */
	struct nb_lexer body;
	int n_params;
	const char **params;    /* interned names */
};

struct nb_cond {
	enum nb_cond_kind kind;
	int file;               /* index in files[] of the file it started in */
	struct nb_lexer loop;   /* NB_COND_WHILE: where its condition starts; NB_COND_FOR:
	                           where its body starts */
	const char *var;        /* NB_COND_FOR: the loop variable, its end and step */
	double end, step;
	long iterations;
	struct nb_watch watch;  /* NB_COND_WHILE: what its condition read */
	struct nb_srcpos pos;   /* of the directive, for messages */
	/* NB_COND_MACRO: tokens read ahead past the call, handed out again after the body */
	struct nb_token saved[NB_MAX_PENDING];
	int n_saved;
};

struct nb_lang {
	struct nb_arena arena;  /* the parse's own memory: tokens, strings, symbols */
	struct nb_strtab strs;
	struct nb_symtab syms;
	struct nb_parse_options opts;
	struct nb_symbol **declared; /* the symbols of opts.declares, in order (NULL: failed) */
	struct nb_value *declared_values; /* their values as declared */
	const char *scene_dir;  /* folder of the scene file */

	struct nb_source **sources; /* every text read, kept to the end of the parse */
	int n_sources, cap_sources;

	struct nb_lexer files[NB_MAX_FRAMES]; /* files[n_files-1] is being read; a macro call
	                                          adds a frame reading its body */
	int n_files;
	int n_includes;         /* frames that are files (the scene included) */
	int no_expand;          /* >0: a macro's name is returned as a token, not invoked */

	struct nb_cond conds[NB_MAX_CONDS];
	int n_conds;

	struct nb_token pending[NB_MAX_PENDING]; /* put-back stack, top last */
	int n_pending;
	struct nb_token last;   /* the last token handed out, for "current token" errors */
	/* Values of identifiers whose macro returned while a macro argument looked past them
	 * (`V(F(3))`, F's body ending in `result #end`): the argument's first token points
	 * here (is_element set, so it is not looked up again) and is read at once. A few
	 * slots, used in turn, since arguments nest. */
	struct nb_value held[4];
	int n_held;

	double version;         /* language version, e.g. 3.7 (a whole number of hundredths) */
	int version_given;      /* a #version was seen */
	int no_directives;      /* >0: '#' is returned as a token (inside #if (...) etc.) */
	int cond_files;         /* n_files when an #if/#while condition began, 0 otherwise: a
	                           macro called in the condition runs its directives (POV-Ray
	                           does: tracevines.pov's `#if (... !Interfere(...))`) */
	long max_iterations;    /* per #while entry; NB_MAX_LOOP_ITERATIONS (tests lower it) */
	struct nb_watch *watching; /* set while a #while condition is read */
	int nesting;

	uint32_t *rand_state;   /* seed() streams (rand.c), malloc'd */
	int n_rand, cap_rand;
	struct nb_sdl_file **user_files; /* every #fopen of the parse (fileio.c), malloc'd */
	int n_user_files, cap_user_files;
	int n_deprecated;       /* symbols declared `deprecated`: uses are checked when > 0 */
	long effects;           /* state changes so far (assignments, #undef, rand(), #read): a
	                           #while iteration that made none cannot end the loop; one that
	                           made some may, later, even if its condition's identifiers did
	                           not change */
};

static inline struct nb_lang *nb_lang_of(struct nb_parser *p) { return p->lang; }

/* An array: elements in row-major order, each set or not. */
enum { NB_ARRAY_MAX_DIMS = 5 };
struct nb_array {
	int ndim;
	int size[NB_ARRAY_MAX_DIMS];
	long count;
	struct nb_value *elem;
	unsigned char *set;
	int typed;              /* an element has been set: all must be of `kind` */
	enum nb_value_kind kind;
};

/* ---- arrays (array.c) ---- */

/* `[N]...[M] { ... }` after the word `array`. */
int nb_array_parse(struct nb_parser *p, struct nb_value *out);
/* A copy of array value v (#declare B = A copies). */
int nb_array_copy(struct nb_parser *p, const struct nb_value *v, struct nb_value *out);
/* Reads `[i]...[k]`, one per dimension, checked against the sizes: *index in elem[]. */
int nb_array_index(struct nb_parser *p, const struct nb_array *a, long *index);
/* t is an array identifier followed by '[': reads the subscripts and makes t the element. */
int nb_array_element(struct nb_parser *p, struct nb_token *t);
/* Stores v in element i, refusing a kind other than the array's as POV-Ray does. */
int nb_array_store(struct nb_parser *p, struct nb_array *a, long i, const struct nb_value *v,
		   const struct nb_token *at);
/* dimensions(A) (size 0) or dimension_size(A, n) (size 1), the keyword already read. */
int nb_array_dims_fn(struct nb_parser *p, int size, double *out);

/* ---- parser lifetime (sdl.c); also used by the tests to drive the language layer directly ---- */

/* Sets up `p` to read `text` (copied) named `name` into `scene`. `opts` may be NULL. The
 * scene is not owned. Returns NB_OK or an error status with err filled. */
int nb_parser_init(struct nb_parser *p, struct nb_scene *scene, const char *text, size_t len,
		   const char *name, const struct nb_parse_options *opts, struct nb_error *err);
void nb_parser_release(struct nb_parser *p);

/* ---- tokens (sdl.c) ---- */

/* Next token; `directives` 0 returns '#' as a token, still pending, so the directive is
 * carried out by the next call that allows directives. */
int nb_lang_next(struct nb_parser *p, struct nb_token *t, int directives);
/* Looks at the next token without carrying out a directive. */
int nb_lang_peek_raw(struct nb_parser *p, struct nb_token *t);
/* Reads the next token straight from the innermost file, in `mode`, bypassing the
 * put-back stack (which must be empty); identifiers are not resolved. */
int nb_lang_lex(struct nb_parser *p, struct nb_token *t, enum nb_lex_mode mode);
/* Pops finished include files while skipping; 1 if a file was closed, 0 at the scene's
 * end. */
int nb_lang_pop_file(struct nb_parser *p);
/* Sets t->value from the symbol table when t is an identifier. */
void nb_lang_resolve(struct nb_parser *p, struct nb_token *t);
/* Opens `name` as an include file (searched as scene.h describes). */
int nb_lang_include(struct nb_parser *p, const char *name, const struct nb_token *at);
/* Whether `name` would be found by the include search (file_exists()). */
int nb_lang_file_exists(struct nb_parser *p, const char *name);

/* "Expected 'what', <t> found instead" (POV-Ray's wording) at t; returns NB_ERR_PARSE. */
int nb_lang_expected(struct nb_parser *p, const struct nb_token *t, const char *what);
/* POV-Ray's name for a token in messages ("float function 'sin'", "} ", ...). */
void nb_lang_describe(const struct nb_token *t, char *buf, size_t n);
/* Sends text to the message callback. */
void nb_lang_message(struct nb_parser *p, enum nb_message_kind kind, const char *text);

/* Sets the language version (rounded to hundredths) and the scene's copy of it. */
void nb_lang_set_version(struct nb_parser *p, double v);

/* ---- directives (directive.c, directive_flow.c, directive_macro.c) ---- */

/* Carries out the directive whose '#' was just read. */
int nb_directive(struct nb_parser *p, const struct nb_token *hash);
/* Notes a token a #while condition reads (called for every token while c->watching). */
void nb_directive_watch(struct nb_lang *c, const struct nb_token *t);
/* Invokes the macro `name` (its identifier just read): reads the arguments and starts
 * reading its body. */
int nb_directive_call(struct nb_parser *p, const struct nb_token *name);
/* Called for a '#' just read from the innermost frame: if it and the word after it close
 * what is running (the #end of the macro being run, which returns to the caller; the #end
 * of an #if branch or #switch; the #else or #elseif that ends a taken branch), carries it
 * out and sets *ended; otherwise leaves the frame as it was. These never declare anything,
 * so a look-ahead for an operator may run them: `str(M(1), 0, 0)` with M's value inside an
 * #if finds the ',' after the call, as in POV-Ray. #while and #for ends are not among them:
 * they would test the loop before the statement before them is complete. */
int nb_directive_closing(struct nb_parser *p, int *ended);
/* Parses `( IDENT )` and sets *defined (for #ifdef and defined()). */
int nb_directive_ifdef_param(struct nb_parser *p, int *defined);

/* Shared by the directive files (directive.c, directive_flow.c, directive_macro.c); `at` is
 * the word after the '#'. The next token, read without carrying out directives, must be
 * `punct` (else "Expected 'what'"). */
int nb_directive_expect_raw(struct nb_parser *p, int punct, const char *what);
/* Whether two values are the same (an assignment of the same value is no change to #while). */
int nb_directive_same_value(const struct nb_value *a, const struct nb_value *b);
/* Opens a conditional of `kind` in the innermost frame ("Too many nested conditionals"). */
int nb_directive_push_cond(struct nb_parser *p, enum nb_cond_kind kind, const struct nb_token *at);
/* Skips the rest of the innermost conditional and closes it. */
int nb_directive_skip_to_end(struct nb_parser *p);
/* #macro: saves the body's position and parameters under the (global) name. */
int nb_directive_macro(struct nb_parser *p, const struct nb_token *at);
/* The #end of a running macro: back to the caller's frame, scope and read-ahead tokens. */
void nb_directive_macro_return(struct nb_lang *c);
/* #if, #ifdef and #ifndef (kw); #else and #elseif met while a branch runs. */
int nb_directive_if(struct nb_parser *p, enum nb_kw kw, const struct nb_token *at);
int nb_directive_else(struct nb_parser *p, enum nb_kw kw, const struct nb_token *at);
/* #while, #for, #switch; #case and #range (kw) met while a clause runs; #break; #end. */
int nb_directive_while(struct nb_parser *p, const struct nb_token *at);
int nb_directive_for(struct nb_parser *p, const struct nb_token *at);
int nb_directive_switch(struct nb_parser *p, const struct nb_token *at);
int nb_directive_case(struct nb_parser *p, enum nb_kw kw, const struct nb_token *at);
int nb_directive_break(struct nb_parser *p, const struct nb_token *at);
int nb_directive_end(struct nb_parser *p, const struct nb_token *at);

/* ---- expressions (expr.c) ---- */

/* Argument helpers that strings.c shares. Tokens are looked at without carrying out a
 * directive, as for every operator. */
/* Consumes `punct` if it comes next: *found says whether it did. */
int nb_expr_accept(struct nb_parser *p, int punct, int *found);
/* An optional ',' between arguments. */
int nb_expr_comma(struct nb_parser *p);
/* (int) as POV-Ray computes it on x86: out of range and NaN give INT_MIN. */
double nb_expr_to_int(double v);
/* Whether f counts as true: |f| > 1e-10, POV-Ray's tolerance (NaN is false). */
int nb_expr_true(double f);
/* `( expression )`, which must be a float. */
int nb_expr_float_param(struct nb_parser *p, double *out);
/* A value at the + - level in a float context, not promoted: v[0..*n-1], *n in 1..5. */
int nb_expr_terms(struct nb_parser *p, double v[5], int *n);

/* `( expression )` as #if, #elseif and #while take it. */
int nb_expr_cond(struct nb_parser *p, double *out);
/* The right-hand side of #declare/#local starting at `first` (already read). Sets *semi
 * when POV-Ray requires a ';' after it (float, vector and colour values). */
int nb_expr_rvalue(struct nb_parser *p, const struct nb_token *first, struct nb_value *out,
		   int *semi);

/* ---- built-in functions (expr_builtin.c) ---- */

/* A built-in of POV-Ray's "float function" class (sin, min, pi, clock, ...), `t` already
 * read: its arguments, *out its value. */
int nb_expr_float_function(struct nb_parser *p, const struct nb_token *t, double *out);
/* The same for the "vector function" class (x, vcross, vrotate, vturbulence, trace, ...). */
int nb_expr_vector_function(struct nb_parser *p, const struct nb_token *t, nb_vec3 *out);

/* ---- strings (strings.c) ---- */

/* Whether `t` starts a string expression (a literal, a string identifier, str, concat, ...). */
int nb_expr_starts_string(const struct nb_token *t);
/* A string expression; the result lives in the parse arena (not the scene's). */
int nb_expr_string_tmp(struct nb_parser *p, const char **out);
/* The float built-ins that read strings (strlen, asc, val, strcmp, file_exists), `t`
 * already read: *out is their value. */
int nb_expr_string_float(struct nb_parser *p, const struct nb_token *t, double *out);

/* ---- random streams (rand.c) ---- */

/* seed(v): opens a stream; *out is its number. */
int nb_rand_seed(struct nb_parser *p, const struct nb_token *at, double seed, double *out);
/* rand(stream): the stream's next value in [0, 1]. */
int nb_rand_next(struct nb_parser *p, const struct nb_token *at, double stream, double *out);

/* ---- splines (spline.c; the value type is in spline.h) ---- */

/* `{ ... }` after the word `spline` (kw): a new spline in out (NB_VAL_SPLINE). */
int nb_spline_parse(struct nb_parser *p, const struct nb_token *kw, struct nb_value *out);
/* A call `( t [, kind] )` of the spline identifier t (just read): its value's terms in
 * v[0..*n-1]. */
int nb_spline_call(struct nb_parser *p, const struct nb_token *t, double v[5], int *n);

/* ---- user files (fileio.c) ---- */

/* #fopen, #fclose, #read and #write, the directive's word `kw` just read. */
int nb_fileio_directive(struct nb_parser *p, const struct nb_token *kw);
/* The end of the parse: files still open for writing are committed (renamed into place)
 * when `ok`, discarded otherwise; every handle is closed. Safe to call twice. */
int nb_fileio_finish(struct nb_parser *p, int ok);

/* ---- built-ins that look at declared objects (geometry.c) ---- */

/* inside(O, P), the keyword read: 1 or 0. */
int nb_geometry_inside(struct nb_parser *p, double *out);
/* trace(O, A, D [, N]), the keyword read: the hit point (N, a vector identifier, gets the
 * normal). */
int nb_geometry_trace(struct nb_parser *p, nb_vec3 *out);
/* min_extent(O) (max 0) or max_extent(O) (max 1), the keyword read. */
int nb_geometry_extent(struct nb_parser *p, int max, nb_vec3 *out);

/* ---- more of expressions (expr.c) ---- */

/* A full expression (comparisons and ?: included) in a float context, not promoted. */
int nb_expr_express_terms(struct nb_parser *p, double v[5], int *n);

#endif
