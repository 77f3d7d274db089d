/* test_fileio.c: #fopen, #read, #write, #fclose (src/sdl/fileio.c) through nb_scene_load,
 * in a temporary folder tree: POV-Ray's formats and end-of-file behaviour (the expected
 * texts and values were printed by POV-Ray 3.7.0.10 for the same scenes), nimbus's folder
 * rules (reads from the scene's folder and the include path, writes inside the scene's
 * folder, the output folder and --allow-write folders only, after realpath), and writes
 * that appear only complete.
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nimbus/scene.h"
#include "tap.h"

static char root[64], scene_dir[128], other_dir[128], inc_dir[128];
static struct nb_parse_options opts;
static struct nb_error E;
static char debug_text[8192];

static void on_message(void *user, enum nb_message_kind kind, const char *text)
{
	(void)user;
	if (kind == NB_MSG_DEBUG && strlen(debug_text) + strlen(text) + 1 < sizeof debug_text)
		strcat(debug_text, text);
}

static void reset_options(void)
{
	nb_parse_options_init(&opts);
	opts.message = on_message;
}

/* Parses `text` as the scene scene_dir/s.pov; returns the status. */
static int run(const char *text)
{
	char name[256];
	struct nb_scene *scene = NULL;
	snprintf(name, sizeof name, "%s/s.pov", scene_dir);
	debug_text[0] = '\0';
	int s = nb_scene_load_string(text, name, &opts, &scene, &E);
	nb_scene_free(scene);
	return s;
}

static void put(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	if (f) {
		fputs(text, f);
		fclose(f);
	}
}

/* The whole file at `path` ("" when it cannot be read). */
static const char *slurp(const char *path)
{
	static char buf[4096];
	buf[0] = '\0';
	FILE *f = fopen(path, "rb");
	if (f) {
		size_t n = fread(buf, 1, sizeof buf - 1, f);
		buf[n] = '\0';
		fclose(f);
	}
	return buf;
}

static int exists(const char *path)
{
	struct stat st;
	return lstat(path, &st) == 0;
}

/* Files in `dir` whose name starts with ".": leftover temporary files. */
static int hidden_files(const char *dir)
{
	DIR *d = opendir(dir);
	int n = 0;
	for (struct dirent *e; d && (e = readdir(d));)
		n += e->d_name[0] == '.' && strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
	if (d)
		closedir(d);
	return n;
}

static void debug_is(const char *text, const char *want, const char *what)
{
	int s = run(text);
	if (!tap_ok(s == NB_OK && !strcmp(debug_text, want), "%s", what))
		printf("# status %d (%s)\n# got  \"%s\"\n# want \"%s\"\n", s, E.message, debug_text, want);
}

static void refused(const char *text, const char *part, int line, int column, const char *what)
{
	int s = run(text);
	int ok = s == NB_ERR_IO && strstr(E.message, part) && E.line == line && E.column == column;
	if (!tap_ok(ok, "%s", what))
		printf("# status %d at %d:%d: %s\n", s, E.line, E.column, E.message);
}

static void test_write_format(void)
{
	char path[256];
	snprintf(path, sizeof path, "%s/out.txt", scene_dir);
	int s = run("#fopen W \"out.txt\" write\n"
		    "#write (W, 1.5, \" \", 1/3, \" \", <1,2,3>, <1/3,2>, 1e20, \" \", -0.0000123, \"\\n\")\n"
		    "#fclose W\n"
		    "#fopen W \"out.txt\" append\n#write (W, \"more\", 4, <1,2,3,4,5>)\n#fclose W\n");
	const char *got = slurp(path);
	if (!tap_ok(s == NB_OK && !strcmp(got, "1.5 0.333333 <1,2,3> <0.333333,2> 1e+20 -1.23e-05\n"
					  "more4<1,2,3,4,5> "),
		    "#write formats as POV-Ray (%%g, \"<a,b,c> \"), append adds"))
		printf("# status %d (%s), file \"%s\"\n", s, E.message, got);
	s = run("#fopen W \"bin.dat\" write\n#write (W, uint8 <65, 300>, sint16be -2, uint16le <258, 1>)\n"
		"#fclose W\n");
	snprintf(path, sizeof path, "%s/bin.dat", scene_dir);
	got = slurp(path);
	tap_ok(s == NB_OK && !memcmp(got, "A\xff\xff\xfe\x02\x01\x01", 8),
	       "uint8, sint16be, uint16le write clamped binary integers");
	tap_ok(hidden_files(scene_dir) == 0, "no temporary file is left after #fclose");
}

static void test_round_trip(void)
{
	debug_is("#fopen W \"rt.txt\" write\n"
		 "#write (W, 2.5, \",\", <1,-2,3.25>, \",\", \"\\\"two words\\\"\", \",\", <1,2>, \",\", "
		 "<1,2,3,4,5>, \",\", -7)\n#fclose W\n"
		 "#fopen R \"rt.txt\" read\n#read (R, A, B, C, D, E)\n#read (R, F)\n"
		 "#debug concat(str(A,0,2), \" \", vstr(3,B,\",\",0,2), \" \", C, \" \", vstr(2,D,\",\",0,0), "
		 "\" \", str(E.transmit,0,0), \" \", str(F,0,0), \" \", str(defined(R),0,0), \"\\n\")\n",
		 "2.50 1.00,-2.00,3.25 two words 1,2 5 -7 0\n",
		 "write then read: float, vector, string, uv, 5-term colour; the file closes at its end");
	char path[256];
	snprintf(path, sizeof path, "%s/d1.txt", scene_dir);
	put(path, "1, 2");
	snprintf(path, sizeof path, "%s/d3.txt", scene_dir);
	put(path, "1, 2,");
	snprintf(path, sizeof path, "%s/d5.txt", scene_dir);
	put(path, "5");
	static const char loop[] = "#macro T(Name)\n#fopen F Name read\n#declare N = 0;\n"
				   "#while (defined(F))\n#read (F, V)\n#declare N = N + 1;\n"
				   "#debug concat(str(N,0,0), \":\", str(V,0,0), str(defined(F),0,0), \" \")\n"
				   "#end\n#end\nT(\"d1.txt\") T(\"d3.txt\")\n"
				   "#fopen G \"d5.txt\" read\n#read (G, X, Y, Z)\n"
				   "#debug concat(str(X,0,0), str(defined(Y),0,0), str(defined(G),0,0))\n";
	/* As POV-Ray: "1, 2" ends after the 2nd read, "1, 2," after a 3rd that reads nothing. */
	debug_is(loop, "1:11 2:20 1:11 2:21 3:20 500", "#while (defined(F)) reads to the end");
	run("#declare V = <1,2>;\n#fopen F \"d1.txt\" read\n#read (F, V)");
	tap_ok(!strcmp(E.message, "Expected 'undeclared identifier', uv vector identifier found instead"),
	       "#read into a uv vector identifier fails as in POV-Ray");
	run("#fopen F \"d1.txt\" read\n#write (F, 1)");
	tap_ok(strstr(E.message, "open for reading only") != NULL, "#write to a file opened for reading");
	run("#fopen F \"d1.txt\" read\n#fclose F\n#fclose F\n#declare X = F;");
	tap_ok(!strcmp(E.message, "Cannot assign uninitialized identifier."),
	       "#fclose forgets the identifier; a second #fclose is ignored");
}

static void test_rules(void)
{
	char path[256], text[1024];
	/* reading */
	snprintf(path, sizeof path, "%s/secret.txt", other_dir);
	put(path, "42");
	snprintf(text, sizeof text, "#declare X = 1;\n  #fopen F \"%s\" read", path);
	refused(text, "outside the folders scenes may read", 2, 12, "reading outside is refused at the name");
	refused("#fopen F \"../other/secret.txt\" read", "outside the folders scenes may read", 1, 10,
		"../ cannot leave the scene's folder");
	snprintf(path, sizeof path, "%s/link.txt", scene_dir);
	snprintf(text, sizeof text, "%s/secret.txt", other_dir);
	tap_ok(symlink(text, path) == 0, "(symlink)");
	refused("#fopen F \"link.txt\" read", "outside the folders scenes may read", 1, 10,
		"a symlink out of the scene's folder is refused");
	refused("#fopen F \"missing.txt\" read", "Cannot open user file missing.txt (read).", 1, 10,
		"a missing file");
	snprintf(path, sizeof path, "%s/lib.txt", inc_dir);
	put(path, "\"from the include path\"");
	const char *incs[] = {inc_dir};
	opts.include_dirs = incs;
	opts.n_include_dirs = 1;
	debug_is("#fopen F \"lib.txt\" read #read (F, S) #debug S", "from the include path",
		 "files are found on the include path");
	reset_options();
	/* writing */
	snprintf(text, sizeof text, "#fopen W \"%s/w.txt\" write", other_dir);
	refused(text, "outside the folders scenes may write", 1, 10, "writing outside is refused");
	snprintf(path, sizeof path, "%s/w.txt", other_dir);
	tap_ok(!exists(path), "nothing was created there");
	refused("#fopen W \"../other/w.txt\" write", "outside the folders scenes may write", 1, 10,
		"../ cannot leave for writing either");
	refused("#fopen W \"link.txt\" write", "outside the folders scenes may write", 1, 10,
		"nor a symlink to a file outside");
	snprintf(text, sizeof text, "#fopen W \"%s/w.txt\" write #write (W, \"ok\") #fclose W", other_dir);
	const char *allow[] = {other_dir};
	opts.allow_write = allow;
	opts.n_allow_write = 1;
	tap_ok(run(text) == NB_OK && !strcmp(slurp(path), "ok"), "an --allow-write folder may be written");
	reset_options();
	opts.output_dir = other_dir;
	tap_ok(run(text) == NB_OK, "so may the output folder");
	reset_options();
	/* a failed parse leaves nothing half-written */
	snprintf(path, sizeof path, "%s/half.txt", scene_dir);
	int s = run("#fopen W \"half.txt\" write\n#write (W, \"part\")\n#error \"stop\"");
	tap_ok(s == NB_ERR_USER && !exists(path) && hidden_files(scene_dir) == 0,
	       "a parse that fails with a file open leaves no file and no temporary");
	s = run("#fopen W \"half.txt\" write\n#write (W, \"whole\")\n");
	tap_ok(s == NB_OK && !strcmp(slurp(path), "whole"), "a file left open is written at the end");
}

int main(void)
{
	snprintf(root, sizeof root, "/tmp/nb_fileio_XXXXXX");
	if (!mkdtemp(root)) {
		tap_ok(0, "temporary folder");
		return tap_done();
	}
	snprintf(scene_dir, sizeof scene_dir, "%s/scene", root);
	snprintf(other_dir, sizeof other_dir, "%s/other", root);
	snprintf(inc_dir, sizeof inc_dir, "%s/inc", root);
	mkdir(scene_dir, 0700);
	mkdir(other_dir, 0700);
	mkdir(inc_dir, 0700);
	reset_options();
	test_write_format();
	test_round_trip();
	test_rules();
	char cmd[128];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", root);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", root);
	return tap_done();
}
