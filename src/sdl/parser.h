/* parser.h (internal to src/sdl/): the contract between the SDL language layer (lexer,
 * directives, expressions, symbols: the files of language.h, lexer.h and symtab.h) and the
 * scene grammar (objects, textures, patterns, media, camera, lights, settings: every file
 * src/sdl/parse_*.c). Both sides have it through their own headers (language.h, grammar.h,
 * lexer.h and symtab.h include it); parse_function.c and tests/sdl_stub_grammar.c include
 * it directly. Nothing outside src/sdl/ and its tests may.
 *
 * The language layer hands the grammar a stream of tokens with every directive already
 * carried out (#declare, #if, #while, #include, ...). The grammar turns tokens into the
 * plain scene structures of scene/scene.h. Both report errors through nb_parser_error,
 * which records file, line, column and the source line in p->err and returns NB_ERR_PARSE.
 */
#ifndef NB_SDL_PARSER_H
#define NB_SDL_PARSER_H

#include "scene/scene.h"

struct nb_parser;

struct nb_srcpos {
	const char *file; /* interned; lives as long as the parser */
	int line, column; /* 1-based */
};

enum nb_tok_kind {
	NB_TOK_EOF,
	NB_TOK_NUMBER,  /* a numeric literal: `number` */
	NB_TOK_STRING,  /* a string literal, escapes decoded: `text` */
	NB_TOK_KEYWORD, /* a POV-Ray reserved word: `text` is the word */
	NB_TOK_IDENT,   /* an identifier: `text`; `value` is its current value or NULL if undeclared */
	NB_TOK_PUNCT    /* punctuation: `punct` is the character ({ } < > ( ) [ ] , ; = + - * / ? : ! . & |),
	                   or one of NB_PUNCT_* for two-character operators */
};

enum { NB_PUNCT_LE = 256, NB_PUNCT_GE, NB_PUNCT_NE };

/* What a declared identifier holds. Expression kinds (float, vector, colour, string) are
 * the language layer's; the scene kinds hold a pointer built by the grammar into the scene
 * arena. */
enum nb_value_kind {
	NB_VAL_FLOAT,
	NB_VAL_VECTOR, /* `dim` components, 2..5 (uv, 3-D, 4-D, 5-D vectors) */
	NB_VAL_COLOR,  /* v[0..4] = r, g, b, filter, transmit */
	NB_VAL_STRING, /* `str`, NUL-terminated, in the parser's arena */
	NB_VAL_OBJECT,   /* struct nb_object * */
	NB_VAL_TEXTURE,  /* struct nb_texture * */
	NB_VAL_PIGMENT,  /* struct nb_pigment * */
	NB_VAL_FINISH,   /* struct nb_finish * */
	NB_VAL_INTERIOR, /* struct nb_interior * */
	NB_VAL_CAMERA,   /* struct nb_camera_decl * (the grammar's own camera record) */
	NB_VAL_LIGHT,    /* struct nb_light * */
	NB_VAL_TRANSFORM, /* struct nb_transform * */
	NB_VAL_MACRO,     /* struct nb_macro * (the language layer's, language.h); never a
	                     value of an expression */
	NB_VAL_ARRAY,     /* struct nb_array * (the language layer's, language.h) */
	NB_VAL_NORMAL,    /* struct nb_normal * */
	NB_VAL_MAP,       /* struct nb_map * (color_map, pigment_map, ... : map->kind says) */
	NB_VAL_MATERIAL,  /* struct nb_grammar_material * (the grammar's: texture + interior) */
	NB_VAL_FUNCTION,  /* struct nb_sdl_function * (parse_function.c): user function {} */
	NB_VAL_SPLINE,    /* struct nb_spline * (the language layer's, spline.c) */
	NB_VAL_FILE,      /* struct nb_sdl_file * (the language layer's: an #fopen handle) */
	NB_VAL_SKY_SPHERE, /* struct nb_grammar_sky * (the grammar's: pigments + transform) */
	NB_VAL_FOG,       /* struct nb_fog * (parse_fog.c) */
	NB_VAL_MEDIA,     /* struct nb_medium * (parse_media.c; its parse form, struct
	                     nb_grammar_medium, begins with it) */
	NB_VAL_DENSITY,   /* struct nb_grammar_density * (parse_density.c: a density {} block) */
	NB_VAL_RAINBOW,   /* struct nb_rainbow * (parse_rainbow.c) */
	/* media, density, fog and the rest arrive with the media issue */
};

struct nb_value {
	enum nb_value_kind kind;
	int dim;
	double v[5];
	const char *str;
	void *ptr;
};

struct nb_token {
	enum nb_tok_kind kind;
	int punct;
	double number;
	const char *text;           /* interned, lives as long as the parser */
	const struct nb_value *value; /* NB_TOK_IDENT only */
	int is_element;             /* value is the array element `text[...]` named, not text's */
	struct nb_srcpos pos;
};

struct nb_parser {
	struct nb_scene *scene;  /* the scene being built */
	struct nb_arena *arena;  /* == &scene->arena: allocate scene data here */
	struct nb_error *err;    /* the caller's error record, never NULL */
	void *lang;              /* the language layer's private state (language.h) */
	void *grammar;           /* the grammar's per-parse state: NULL at creation, then the
	                            grammar's to set (in p->arena, so nothing frees it) */
};

/* ---- provided by the language layer ---- */

/* The next token, after directives. Returns NB_OK (EOF is a token), or an error status. */
int nb_parser_next(struct nb_parser *p, struct nb_token *t);
/* Puts back one token so the next nb_parser_next returns it again (depth 1). */
void nb_parser_unget(struct nb_parser *p, const struct nb_token *t);
/* Peeks without consuming (next + unget). */
int nb_parser_peek(struct nb_parser *p, struct nb_token *t);

/* Convenience matchers. accept_* consume the token and return 1 when it matches, otherwise
 * leave it and return 0 (or a negative status on a lexing error). expect_* fail with
 * POV-Ray's wording ("Expected '{', found 'foo'"). */
int nb_parser_accept_punct(struct nb_parser *p, int punct);
int nb_parser_expect_punct(struct nb_parser *p, int punct);
int nb_parser_accept_kw(struct nb_parser *p, const char *kw);
int nb_parser_expect_kw(struct nb_parser *p, const char *kw);
int nb_tok_is_kw(const struct nb_token *t, const char *kw);
int nb_tok_is_punct(const struct nb_token *t, int punct);

/* Expressions with POV-Ray's precedence and promotion rules. A float where a vector is
 * expected is promoted to <f,f,f>; a vector where a colour is expected gives its rgb (and
 * filter/transmit for 4/5-D), and colour keywords (rgb, rgbf, rgbt, rgbft, red, green,
 * blue, filter, transmit, color/colour) are handled here. */
int nb_expr_float(struct nb_parser *p, double *out);
/* A float expression truncated to int as POV-Ray does it on x86: out of range and NaN give
 * INT_MIN (so `max_trace_level 1e10` behaves as POV-Ray's, with no undefined cast). */
int nb_expr_int(struct nb_parser *p, int *out);
int nb_expr_vector(struct nb_parser *p, nb_vec3 *out);
int nb_expr_vector_n(struct nb_parser *p, int dim, double *out); /* uv (2) or 4-D vectors */
int nb_expr_color(struct nb_parser *p, struct nb_color *out);
int nb_expr_string(struct nb_parser *p, const char **out);
/* Whether `t` can start a float/vector/colour expression (number, '<', '(', unary +/-/!,
 * float or vector identifier, a built-in function such as sin or vlength, pi, x, ...). */
int nb_tok_starts_expr(struct nb_parser *p, const struct nb_token *t);

/* Reports an error at `at` (or at the current token when NULL) and returns NB_ERR_PARSE.
 * `status` may also be NB_ERR_UNSUPPORTED (for "X is not supported yet"). */
int nb_parser_error(struct nb_parser *p, const struct nb_token *at, int status, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));
/* Passes a warning to the caller's message callback, with file and line. */
void nb_parser_warning(struct nb_parser *p, const struct nb_token *at, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

/* The scene's language version as set by #version so far (3.7 by default). */
double nb_parser_version(struct nb_parser *p);

/* ---- provided by the grammar ---- */

/* Parses one top-level statement that begins with `t` (already consumed): an object,
 * camera, light_source, global_settings, background, sky_sphere, fog, media, ... adding it
 * to p->scene. Keywords it does not know must fail with NB_ERR_UNSUPPORTED ("X is not
 * supported yet") when they are POV-Ray features, NB_ERR_PARSE otherwise. */
int nb_grammar_statement(struct nb_parser *p, const struct nb_token *t);

/* Parses the right-hand side of #declare/#local that begins with `t` (already consumed)
 * when it is not a float/vector/colour/string expression: an object, texture, pigment,
 * finish, interior, camera, light_source, transform, or an identifier of such a kind.
 * Fills *out. Returns NB_ERR_PARSE if `t` cannot start such a value. */
int nb_grammar_declare_value(struct nb_parser *p, const struct nb_token *t, struct nb_value *out);

/* Called once after the last token: final checks and defaults (e.g. no camera given). */
int nb_grammar_finish(struct nb_parser *p);

/* ---- provided by parse_function.c (user functions) ---- */

struct nb_sdl_function;

/* Parses the `{ ... }` of `function` (kw, already consumed): a float function over x, y, z
 * (or the named parameters of `function(a, b) { }`), a `pattern { }` or a `pigment { }`
 * (vector-valued). The result lives in the scene arena and can be evaluated while rendering
 * (thread-safe) and while parsing. */
int nb_function_parse(struct nb_parser *p, const struct nb_token *kw, struct nb_sdl_function **out);

/* Evaluates a call of the declared function `fn` in an SDL expression: reads `( args )` from
 * the token stream (the function's identifier already consumed) and stores the result in
 * out[0] (float functions, *dim = 1) or out[0..4] (pigment functions give a colour, *dim =
 * 5; the caller's `.x`/`.red` suffix selects a component). */
int nb_function_call(struct nb_parser *p, const struct nb_sdl_function *fn, double out[5], int *dim);

/* The compiled function (pattern/function.h) of a parsed one; it lives as long as fn. */
const struct nb_function *nb_function_of(const struct nb_sdl_function *fn);

/* A float function as a pattern value source (pigment { function { } }, density
 * { function { } }): fills pattern->u.callback. */
void nb_function_as_pattern(const struct nb_sdl_function *fn, struct nb_pattern *pattern);

/* ---- added by the language layer ---- */

/* Reports "Expected 'what', <t> found instead" in POV-Ray's wording at t, naming t as
 * POV-Ray does ("undeclared identifier 'foo'", "float function 'sin'", "}", "End of
 * File"), and returns NB_ERR_PARSE. */
int nb_parser_expected(struct nb_parser *p, const struct nb_token *t, const char *what);

/* Peeks without carrying out a directive: a '#' comes back as a punctuation token and the
 * directive runs when a later nb_parser_next reaches it. For a look-ahead past the end of
 * a value (`texture { } texture { }` in a #declare) that must not run the next #declare
 * before the current one is done. */
int nb_parser_peek_raw(struct nb_parser *p, struct nb_token *t);

/* Finds the input file `name` (an image, a data file) where #include looks: an absolute
 * name as it is; otherwise the scene's folder, the folder of the file being read, the
 * include folders of the parse options (the command line's -L), $NIMBUS_INCLUDE's folders
 * (colon-separated), nimbus's own texture folder and POV-Ray's include folder, in that
 * order. Writes the path (NUL-terminated) to out[0..n) and returns 1, or returns 0 when no
 * regular file of that name exists there (or the path does not fit in n). */
int nb_parser_find_file(struct nb_parser *p, const char *name, char *out, size_t n);

#endif
