/* test_directives.c: #if/#ifdef/#ifndef/#elseif/#else, #while, #include search order,
 * #declare/#local scopes, #undef, #version, #debug/#warning/#error, unsupported
 * directives, and the error records (file, line, column, source line) for broken input.
 *
 * Scenes go through nb_scene_load_string with the stub grammar (tests/sdl_stub_grammar.c),
 * which logs every top-level token. Messages quoted here are POV-Ray 3.7.0's for the same
 * input, and the results of the scope, ordering and skipping cases were checked with
 * POV-Ray's #debug output, except where a comment says otherwise.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "scene/scene.h"
#include "sdl/language.h"
#include "tap.h"

/* Declared by tests/sdl_stub_grammar.c. */
const char *stub_log(void);
void stub_log_clear(void);

static struct nb_parse_options opts;
static struct nb_error E;
static char debug_text[8192], warning_text[8192];
static double last_version;

static void on_message(void *user, enum nb_message_kind kind, const char *text)
{
	(void)user;
	char *buf = kind == NB_MSG_DEBUG ? debug_text : warning_text;
	if (strlen(buf) + strlen(text) + 2 < sizeof debug_text) {
		strcat(buf, text);
		if (kind != NB_MSG_DEBUG)
			strcat(buf, "\n");
	}
}

static void reset_options(void)
{
	nb_parse_options_init(&opts);
	opts.message = on_message;
}

/* Loads `text` as the scene `name`; returns the status. */
static int run_named(const char *text, const char *name)
{
	struct nb_scene *scene = NULL;
	stub_log_clear();
	debug_text[0] = warning_text[0] = '\0';
	int s = nb_scene_load_string(text, name, &opts, &scene, &E);
	last_version = scene ? scene->language_version : -1;
	if ((s == NB_OK) != (scene != NULL))
		printf("# contract broken: status %d, scene %p\n", s, (void *)scene);
	nb_scene_free(scene);
	return s;
}

static int run(const char *text) { return run_named(text, "d.pov"); }

/* The scene's token log must be `want`. */
static void log_is(const char *text, const char *want, const char *what)
{
	int s = run(text);
	if (!tap_ok(s == NB_OK && !strcmp(stub_log(), want), "%s", what))
		printf("# status %d (%s), log \"%s\", want \"%s\"\n", s, E.message, stub_log(), want);
}

/* The scene must fail with `status` and `message` at line:column. */
static void fails(const char *text, int status, const char *message, int line, int column)
{
	int s = run(text);
	int ok = s == status && !strcmp(E.message, message) && E.line == line &&
		 (column == 0 || E.column == column) && E.status == status;
	if (!tap_ok(ok, "error: %s", message))
		printf("# got status %d at %d:%d: %s\n", s, E.line, E.column, E.message);
}

static void test_conditionals(void)
{
	log_is("#if (0) a #elseif (0) b #elseif (1) c #else d #end e", "c e", "#if/#elseif chain");
	log_is("#if (1) a #elseif (1/0) b #else d #end", "a", "branch taken: the rest is skipped");
	tap_ok(!strstr(warning_text, "Divide by zero"), "an #elseif after the taken branch is not evaluated");
	log_is("#if (0) a #else b #end #if (2 > 1) c #end", "b c", "#else, and a condition in parentheses");
	log_is("#if (0)\n #while (1) \"str\" #if (1) #else #end #declare Q = 1; #end\n"
	       "#elseif (1) ok #else no #end #ifdef (Q) q #end",
	       "ok", "nested #while and #if inside a skipped branch");
	log_is("#if (0) #foo $ @ #end ok", "ok", "unknown directives and odd characters are skipped");
	log_is("#if (0) #if (1) #else #end x #elseif (1) y #end", "y", "an inner #else does not end the outer branch");
	log_is("#ifdef (A) a #else b #end #declare A = 1; #ifdef (A) c #end #ifndef (A) d #else e #end",
	       "b c e", "#ifdef and #ifndef");
	log_is("#ifdef (clock_delta) a #end #ifdef (version) b #end #ifdef (nimbus_version) c #end",
	       "a c", "predeclared identifiers are defined; reserved words are not");
	log_is("#if (1) #if (0) a #else b #end #else c #end", "b", "nested #if in a taken branch");
	fails("#if (0) #declare A = \"abc #end", NB_ERR_PARSE, "No end quote for string.", 1, 22);
	fails("#end", NB_ERR_PARSE, "Mis-matched '#end'.", 1, 2);
	fails("x\n #else", NB_ERR_PARSE, "Mis-matched '#else'.", 2, 3);
	fails("#elseif (1)", NB_ERR_PARSE, "Mis-matched '#elseif'.", 1, 2);
	fails("#while (0) #end #while (1) #else #end", NB_ERR_PARSE, "Mis-matched '#else'.", 1, 29);
	fails("#if (1)\n#declare A=1;\n", NB_ERR_PARSE, "End of file reached but #end expected.", 3, 1);
	fails("#if (0)\nabc\n", NB_ERR_PARSE, "End of file reached but #end expected.", 3, 1);
	fails("#if 1 #end", NB_ERR_PARSE, "Expected '(', float function 'float constant' found instead", 1, 5);
	fails("#if (<1,2>) #end", NB_ERR_PARSE, "Float expected but vector or color expression found.", 1, 10);

	char deep[2000];
	deep[0] = '\0';
	for (int i = 0; i < 300; i++)
		strcat(deep, "#if(1)");
	fails(deep, NB_ERR_PARSE, "Too many nested conditionals or macros.", 1, 0);
}

static void test_while(void)
{
	log_is("#declare I=0; #while (I<3) I #declare I=I+1; #end", "I=0 I=1 I=2", "#while runs its body");
	log_is("#declare I=0; #while (I<2) #declare J=0; #while (J<2) J #declare J=J+1; #end "
	       "#declare I=I+1; #end", "J=0 J=1 J=0 J=1", "nested #while");
	log_is("#while (0) never #end after", "after", "a false #while skips its body");
	log_is("#declare I=0; #while (I<3) #if (I=1) one #end #declare I=I+1; #end",
	       "one", "#if inside #while");
	clock_t t0 = clock();
	log_is("#declare I=0;\n#while (I < 100000)\n  #declare I = I + 1;\n#end\nI", "I=100000",
	       "100000 iterations");
	double secs = (double)(clock() - t0) / CLOCKS_PER_SEC;
	tap_ok(secs < 1.0, "... in %.3f s", secs);

	/* A loop whose body changes nothing can never end: stopped after one iteration. */
	fails("#while (1)\n#end\n", NB_ERR_PARSE, "#while loop never ends: its body changes nothing "
	      "its condition reads.", 1, 2);
	fails("#declare S = 0; #while (S < 4) sphere { } #declare S = S + 0; #end", NB_ERR_PARSE,
	      "#while loop never ends: its body changes nothing its condition reads.",
	      1, 18);
	fails("#declare I = 0; #while (I < 4) #declare N = I + 1; #end", NB_ERR_PARSE,
	      "#while loop never ends: its body changes nothing its condition reads.",
	      1, 18);
	log_is("#declare M = -1; #declare J = 5; #while (M < 0) #declare J = J - 1; "
	       "#if (J < 2) #declare M = J; #end #end M", "M=1",
	       "an iteration that changes only what a later one tests is no endless loop "
	       "(arrays.inc's quicksort)");
	log_is("#declare I = 0; #while (I < 3) #declare I = I + 1; #undef I #declare I = 3; #end I",
	       "I=3", "a condition's identifier declared anew counts as a change");
	log_is("#declare A = 0; #declare B = 5; #while (A + B < 8) #declare B = B + 1; #end B", "B=8",
	       "any identifier the condition reads counts");

	/* The iteration limit, lowered through the language layer's state. */
	struct nb_parser p;
	static const char text[] = "#declare I = 0;\n#while (I >= 0)\n#declare I = I + 1;\n#end\n";
	int s = nb_parser_init(&p, NULL, text, strlen(text), "r.pov", &opts, &E);
	nb_lang_of(&p)->max_iterations = 1000;
	struct nb_token t;
	while (!s && !(s = nb_parser_next(&p, &t)) && t.kind != NB_TOK_EOF)
		;
	tap_ok(s == NB_ERR_PARSE && !strcmp(E.message, "#while loop ran 1000 times; stopped as a runaway loop.")
	       && E.line == 2 && E.column == 2, "a runaway #while is stopped with a clear message");
	nb_parser_release(&p);
	tap_ok(NB_MAX_LOOP_ITERATIONS >= 1000000, "the real limit is 10^6 iterations per loop");
}

static void test_declare(void)
{
	log_is("#declare A = 1; #declare A = A + 1; A #declare A = \"s\"; A", "A=2 A=\"s\"",
	       "redeclaring, also as another kind");
	log_is("#declare A = 1; #local A = 2; A #undef A #ifdef (A) still #end", "A=2",
	       "#local at top level is global; #undef");
	log_is("#local L = 1; L", "L=1", "#local at top level");
	log_is("# declare A = 1; A", "A=1", "blanks between '#' and the word");
	log_is("#declare A = 1;; A", "A=1", "one extra ';' after a float declaration is allowed");
	log_is("#declare A = 1;;; A", "; A=1", "... a third one is the grammar's");
	log_is("#declare S = \"abc\";; S", "; S=\"abc\"", "after a string only one ';' is taken");
	log_is("#declare S = concat(\"a\", str(2,0,0)) S", "S=\"a2\"", "a string needs no ';'");
	log_is("#declare O = sphere { 1 { } }; O #declare P = O; P", "O=object P=object",
	       "object values come from the grammar");
	log_is("#version 3.1;\n#declare A = 1\n#declare B = A + 1\nB", "B=2",
	       "3.1: a declaration ends before the next directive runs");
	tap_ok(strstr(warning_text, "line 2: All #version and #declares of float, vector, and color "
				    "require semi-colon ';' at end.") != NULL, "... with POV-Ray's warning");
	log_is("#version 3.1; #declare C = 2 #declare C = C * 10; C", "C=20", "ordering of directives");
	log_is("#undef Foo x", "x", "#undef of an unknown identifier");
	tap_ok(strstr(warning_text, "Attempt to undef unknown identifier") != NULL, "... warns");
	log_is("#sphere { }", "sphere{}", "'#' before a non-directive is dropped");
	log_is("##declare A = 1; A", "A=1", "'##declare' works");

	fails("#declare A=1\n#declare B=2;", NB_ERR_PARSE,
	      "All #declares of float, vector, and color require semi-colon ';' at end if the "
	      "language version is set to 3.5 or higher. Either add the semi-colon or set the "
	      "language version to 3.1 or lower.", 1, 12);
	fails("#declare A = 1 < 2;", NB_ERR_PARSE,
	      "All #declares of float, vector, and color require semi-colon ';' at end if the "
	      "language version is set to 3.5 or higher. Either add the semi-colon or set the "
	      "language version to 3.1 or lower.", 1, 14);
	fails("x\n#declare A = foo;", NB_ERR_PARSE, "Cannot assign uninitialized identifier.", 2, 14);
	tap_ok(!strcmp(E.source_line, "#declare A = foo;") && !strcmp(E.file, "d.pov"),
	       "the error record has the file and the source line");
	fails("#declare 3 = 1;", NB_ERR_PARSE,
	      "Expected 'undeclared identifier', float function 'float constant' found instead", 1, 10);
	fails("#declare A = ;", NB_ERR_PARSE, "Expected 'RValue to declare', ; found instead", 1, 14);
	fails("#declare A 1;", NB_ERR_PARSE,
	      "Expected '=', float function 'float constant' found instead", 1, 12);
	fails("#declare sin = 1;", NB_ERR_PARSE,
	      "Expected 'undeclared identifier', float function 'sin' found instead", 1, 10);
	fails("#declare A = <1,2\n", NB_ERR_PARSE, "Expected '>', End of File found instead", 2, 1);
	fails("#declare T = t;", NB_ERR_PARSE, "Expected 'RValue to declare', t found instead", 1, 14);

	char deep[40000];
	deep[0] = '\0';
	for (int i = 0; i < 2000; i++)
		strcat(deep, "#declare A = ");
	fails(deep, NB_ERR_PARSE, "Directives nested too deeply.", 1, 0);
}

static void test_version(void)
{
	log_is("#version 3.1; #declare V = version; V", "V=3.1", "#version sets version");
	tap_ok(last_version == 3.1, "... and the scene's language_version");
	log_is("x", "x", "no #version");
	tap_ok(last_version == 3.7 && strstr(warning_text, "did not contain a #version directive"),
	       "... means 3.7, with POV-Ray's warning");
	log_is("#declare A = version; #version 3.1; #version A; #declare V = version; V", "V=3.7",
	       "#version A restores a saved version (as colors.inc does)");
	log_is("#version 3.704; #declare V = version; V", "V=3.7", "versions round to hundredths");
	log_is("#version version; #declare V = version; V", "V=3.7", "#version version;");
	log_is("#version 3.6\nx", "x", "#version without ';'");
	tap_ok(strstr(warning_text, "All #version and #declares of float, vector, and color require "
				    "semi-colon ';' at end.") != NULL, "... warns");
	fails("#version 3.71;", NB_ERR_PARSE, "Your scene file requires POV-Ray version 3.71 or later!", 1, 2);
}

static void test_messages(void)
{
	log_is("#debug \"dbg\\n\" #warning \"careful\" #debug concat(\"a\", str(1,0,0), \"\\n\")", "",
	       "#debug and #warning");
	tap_ok(!strcmp(debug_text, "dbg\na1\n"), "#debug text reaches the callback as written");
	tap_ok(!strncmp(warning_text, "File 'd.pov' line 1: careful\n", 29), "#warning with file and line");
	fails("x\n  #error \"stop here\"", NB_ERR_USER, "Parse halted by #error directive: stop here", 2, 4);
	fails("#debug 5", NB_ERR_PARSE,
	      "Expected 'string expression', float function 'float constant' found instead", 1, 8);
	char big[400], want[200];
	memset(big, 'x', 300);
	big[300] = '\0';
	char text[420];
	snprintf(text, sizeof text, "#debug \"%s\"", big);
	run(text);
	snprintf(want, sizeof want, "%.156s...", big);
	tap_ok(!strcmp(debug_text, want), "long #debug text is cut as POV-Ray cuts it");

	log_is("x #default { pigment { rgb 1 } } y", "x default{} y", "#default goes to the grammar");
}

static void test_options(void)
{
	static const char *const decl[] = {"W=5", "S=\"hi\"", "image_width=640"};
	opts.declares = decl;
	opts.n_declares = 3;
	opts.clock = 0.25;
	opts.image_height = 480;
	log_is("W S #declare C = clock; C #declare R = image_width / image_height; R "
	       "#declare N = input_file_name; N", "W=5 S=\"hi\" C=0.25 R=1.33333 N=\"d.pov\"",
	       "--declare, clock, image size and input_file_name");
	/* Vectors, and which declarations the scene named (nimbus study's check). */
	static const char *const vec[] = {"V=<1, 2.5,3>", "U=1", "T=2", "Q=<1,2>"};
	unsigned char used[4] = {9, 9, 9, 9};
	opts.declares = vec;
	opts.n_declares = 4;
	opts.declares_used = used;
	log_is("V #ifdef (T) #end Q", "V=<1,2.5,3> Q=<1,2>", "a vector --declare");
	tap_ok(used[0] == 1 && used[1] == 0 && used[2] == 1 && used[3] == 1,
	       "declares_used: read, tested with #ifdef, never named");
	used[0] = used[1] = 9;
	log_is("#declare V = 2; #ifndef (U) #declare U = 3; #end T", "T=2",
	       "declarations replaced or kept");
	tap_ok(used[0] == 2 && used[1] == 1 && used[2] == 1,
	       "declares_used: 2 for a value the scene replaced, 1 for one #ifndef kept");
	opts.declares_used = NULL;
	static const char *const bad_vec[] = {"V=<1,2"};
	opts.declares = bad_vec;
	opts.n_declares = 1;
	tap_ok(run("x") == NB_ERR_INVALID && strstr(E.message, "vector"),
	       "an unclosed vector --declare is NB_ERR_INVALID");
	static const char *const bad[] = {"3x=1"};
	opts.declares = bad;
	opts.n_declares = 1;
	int s = run("x");
	tap_ok(s == NB_ERR_INVALID && strstr(E.message, "3x=1"), "a bad --declare is NB_ERR_INVALID");
	reset_options();
	log_is("sphere { 1 } scale 2 translate <1,2,3> pigment rgb <1,0,0> text \"x\" 1",
	       "sphere{} scale(2) translate(1,2,3) pigment(1,0,0,0,0) text(x) 1",
	       "the grammar's expression calls see the token stream as it should");
	struct nb_scene *scene = (struct nb_scene *)1;
	s = nb_scene_load("/nonexistent/dir/x.pov", &opts, &scene, &E);
	tap_ok(s == NB_ERR_IO && scene == NULL && strstr(E.message, "/nonexistent/dir/x.pov"),
	       "a missing scene file is NB_ERR_IO");
	s = nb_scene_load_string("#error \"x\"", "n.pov", NULL, &scene, NULL);
	tap_ok(s == NB_ERR_USER && scene == NULL, "options and error record may be NULL");
}

/* ---- include files, in a temporary tree ---- */

static char root[64];

static void put(const char *rel, const char *text)
{
	char path[256];
	snprintf(path, sizeof path, "%s/%s", root, rel);
	FILE *f = fopen(path, "w");
	if (f) {
		fputs(text, f);
		fclose(f);
	}
}

static void test_includes(void)
{
	snprintf(root, sizeof root, "/tmp/nb_sdl_XXXXXX");
	if (!mkdtemp(root)) {
		tap_ok(0, "temporary folder");
		return;
	}
	static const char *const dirs[] = {"scene", "scene/sub", "opt", "opt2", "env"};
	for (size_t i = 0; i < 5; i++) {
		char d[128];
		snprintf(d, sizeof d, "%s/%s", root, dirs[i]);
		mkdir(d, 0700);
	}
	put("scene/a.inc", "#declare Which = 1;");
	put("opt/a.inc", "#declare Which = 2;");
	put("opt/b.inc", "#declare Which = 2;");
	put("opt2/b.inc", "#declare Which = 22;");
	put("opt2/o2.inc", "#declare Which = 22;");
	put("env/b.inc", "#declare Which = 3;");
	put("env/c.inc", "#declare Which = 3;");
	put("scene/sub/d.inc", "#include \"e.inc\"");
	put("scene/sub/e.inc", "#declare Which = 4;");
	put("scene/inc1.inc", "#local L = 5;\n#declare G = L + 1;\n#declare X = 100;\n#local X = 7;\n"
			      "#debug concat(\"inc X=\", str(X,0,0), \"\\n\")\n");
	put("scene/rec.inc", "#include \"rec.inc\"\n");
	put("scene/count.inc", "#declare N = N + 1;\n");
	put("scene/endwhile.inc", "#end\n");
	put("scene/tail.inc", "#declare Z = 1;\n#if (1)\n");
	put("scene/bad.inc", "\n  #declare = 1;\n");

	char name[128], d1[128], d2[128], env[256];
	snprintf(name, sizeof name, "%s/scene/main.pov", root);
	snprintf(d1, sizeof d1, "%s/opt", root);
	snprintf(d2, sizeof d2, "%s/opt2", root);
	snprintf(env, sizeof env, "%s/none:%s/env", root, root);
	const char *inc_dirs[] = {d1, d2};
	opts.include_dirs = inc_dirs;
	opts.n_include_dirs = 2;
	setenv("NIMBUS_INCLUDE", env, 1);

	static const struct { const char *text, *want, *what; } cases[] = {
		{"#include \"a.inc\" Which", "Which=1", "the scene's folder comes first"},
		{"#include \"b.inc\" Which", "Which=2", "then the -L folders, in order"},
		{"#include \"o2.inc\" Which", "Which=22", "... the second -L folder"},
		{"#include \"c.inc\" Which", "Which=3", "then $NIMBUS_INCLUDE (colon-separated)"},
		{"#include \"c\" Which", "Which=3", "\".inc\" is tried too"},
		{"#include \"sub/d.inc\" Which", "Which=4", "the including file's folder is searched"},
		{"#include concat(\"a\", \".inc\") Which", "Which=1", "a string expression names the file"},
		{"#declare X = 1;\n#include \"inc1.inc\"\nG X\n#ifdef (L) L #end", "G=6 X=100",
		 "#local in an include file stays there; #declare changes the global"},
		{"#declare N = 0; #while (N < 500) #include \"count.inc\" #end N", "N=500",
		 "an include file read 500 times"},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		int s = run_named(cases[i].text, name);
		if (!tap_ok(s == NB_OK && !strcmp(stub_log(), cases[i].want), "%s", cases[i].what))
			printf("# status %d (%s) log \"%s\"\n", s, E.message, stub_log());
	}
	run_named("#declare X = 1;\n#include \"inc1.inc\"\n", name);
	tap_ok(!strcmp(debug_text, "inc X=7\n"), "the #local X shadows the global inside the file");

	int s = run_named("x\n#include \"nonexist.inc\"", name);
	tap_ok(s == NB_ERR_IO && !strcmp(E.message, "Cannot open include file nonexist.inc.") &&
	       E.line == 2 && E.column == 10, "missing include: POV-Ray's message, NB_ERR_IO");
	s = run_named("#include \"rec.inc\"", name);
	tap_ok(s == NB_ERR_PARSE && !strcmp(E.message, "Too many nested include files.") &&
	       strstr(E.file, "rec.inc"), "an include file that includes itself");
	s = run_named("#declare I = 0; #while (I < 2) #declare I = I + 1;\n#include \"endwhile.inc\"", name);
	tap_ok(s == NB_ERR_PARSE && !strcmp(E.message, "#while loop did not end in file where it started."),
	       "#while must end in its own file");
	s = run_named("#include \"bad.inc\"", name);
	tap_ok(s == NB_ERR_PARSE && strstr(E.file, "bad.inc") && E.line == 2 && E.column == 12 &&
	       !strcmp(E.source_line, "  #declare = 1;"), "errors in include files name that file");
	s = run_named("#include \"tail.inc\" Z #end", name);
	tap_ok(s == NB_OK && !strcmp(stub_log(), "Z=1"), "a conditional may span an include's end");

	struct stat st;
	if (stat("/usr/share/povray-3.7/include/consts.inc", &st) == 0) {
		s = run_named("#version 3.7; #include \"consts.inc\" e xy Diamond_Ior "
			      "#declare V = version; V", name);
		tap_ok(s == NB_OK && !strcmp(stub_log(), "e=2.71828 xy=<1,1,0> Diamond_Ior=2.47 V=3.7"),
		       "POV-Ray's consts.inc is found and parses; its #version is undone");
		if (s)
			printf("# %s:%d:%d: %s\n", E.file, E.line, E.column, E.message);
		/* colors.inc defines macros; their bodies use #switch, which is not run here. */
		s = run_named("#include \"colors.inc\" Red", name);
		tap_ok(s == NB_OK && !strncmp(stub_log(), "Red=", 4), "colors.inc parses");
	} else {
		tap_ok(1, "# SKIP POV-Ray's include folder is not installed");
		tap_ok(1, "# SKIP POV-Ray's include folder is not installed");
	}
	unsetenv("NIMBUS_INCLUDE");
	reset_options();

	static const char *const files[] = {"scene/a.inc", "opt/a.inc", "opt/b.inc", "opt2/b.inc",
		"opt2/o2.inc", "env/b.inc", "env/c.inc", "scene/sub/d.inc", "scene/sub/e.inc",
		"scene/inc1.inc", "scene/rec.inc", "scene/count.inc", "scene/endwhile.inc",
		"scene/tail.inc", "scene/bad.inc"};
	char path[256];
	for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
		snprintf(path, sizeof path, "%s/%s", root, files[i]);
		unlink(path);
	}
	for (int i = 4; i >= 0; i--) {
		snprintf(path, sizeof path, "%s/%s", root, dirs[i]);
		rmdir(path);
	}
	rmdir(root);
}

int main(void)
{
	reset_options();
	test_conditionals();
	test_while();
	test_declare();
	test_version();
	test_messages();
	test_options();
	test_includes();
	return tap_done();
}
