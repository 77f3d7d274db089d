/* povray.c: `nimbus compare --povray SCENE` (povray.h): both renderers as child processes
 * under the same options, each timed (wall clock and CPU) and measured (peak resident
 * memory, from wait4), then their images compared.
 */
#define _GNU_SOURCE /* wait4 */
#include "cli/povray.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "nimbus/nimbus.h"

#include "cli/options.h"
#include "cli/report.h"

enum { EXIT_OK = 0, EXIT_FAILED = 1, EXIT_USAGE = 2 };

/* ---- argument lists ---- */

static int add_arg(struct nb_cli_run *r, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
static int add_arg(struct nb_cli_run *r, const char *fmt, ...)
{
	char **grown = realloc(r->argv, (size_t)(r->argc + 2) * sizeof *grown);
	if (!grown)
		return -1;
	r->argv = grown;
	va_list ap;
	va_start(ap, fmt);
	int k = vasprintf(&r->argv[r->argc], fmt, ap);
	va_end(ap);
	if (k < 0)
		return -1;
	r->argv[++r->argc] = NULL;
	return 0;
}

static void free_args(struct nb_cli_run *r)
{
	for (int i = 0; i < r->argc; i++)
		free(r->argv[i]);
	free(r->argv);
	r->argv = NULL;
	r->argc = 0;
}

void nb_cli_command_string(char *const *argv, char *buf, size_t n)
{
	size_t k = 0;
	buf[0] = '\0';
	for (int i = 0; argv[i] && k + 1 < n; i++) {
		const char *a = argv[i];
		int plain = a[0] != '\0';
		for (const char *s = a; *s; s++)
			if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
				    "+-_./=:,@%",
				    *s))
				plain = 0;
		if (i && k + 1 < n)
			buf[k++] = ' ';
		if (plain) {
			k += (size_t)snprintf(buf + k, n - k, "%s", a);
		} else {
			buf[k < n ? k++ : k] = '\'';
			for (const char *s = a; *s && k + 5 < n; s++) {
				if (*s == '\'') {
					memcpy(buf + k, "'\\''", 4);
					k += 4;
				} else {
					buf[k++] = *s;
				}
			}
			if (k + 1 < n)
				buf[k++] = '\'';
		}
		if (k >= n)
			k = n - 1;
		buf[k] = '\0';
	}
}

/* ---- finding programs and folders ---- */

/* POV-Ray: $POVRAY when set, else `povray` on the PATH. */
static int find_povray(char *path, size_t n)
{
	const char *env = getenv("POVRAY");
	if (env && *env) {
		snprintf(path, n, "%s", env);
		return access(path, X_OK);
	}
	const char *dirs = getenv("PATH");
	if (!dirs)
		dirs = "/usr/local/bin:/usr/bin:/bin";
	while (*dirs) {
		const char *colon = strchr(dirs, ':');
		int len = colon ? (int)(colon - dirs) : (int)strlen(dirs);
		snprintf(path, n, "%.*s/povray", len, len ? dirs : ".");
		if (access(path, X_OK) == 0)
			return 0;
		dirs += len + (colon != NULL);
	}
	return -1;
}

static int is_dir(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* mkdir -p */
static int make_dirs(const char *path)
{
	char buf[PATH_MAX];
	if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
		return -1;
	for (char *s = buf + 1; *s; s++) {
		if (*s != '/')
			continue;
		*s = '\0';
		if (mkdir(buf, 0777) != 0 && errno != EEXIST)
			return -1;
		*s = '/';
	}
	return mkdir(buf, 0777) != 0 && errno != EEXIST ? -1 : 0;
}

/* ---- running a child ---- */

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The last `lines` lines of a file, each after "  ", into buf. */
static void tail_of(const char *path, int lines, char *buf, size_t n)
{
	buf[0] = '\0';
	FILE *f = fopen(path, "r");
	if (!f)
		return;
	char ring[8][160];
	int count = 0;
	char line[160];
	if (lines > 8)
		lines = 8;
	while (fgets(line, sizeof line, f)) {
		size_t len = strlen(line);
		if (len && line[len - 1] != '\n') { /* the rest of a long line */
			int ch;
			while ((ch = fgetc(f)) != EOF && ch != '\n')
				;
		}
		line[strcspn(line, "\r\n")] = '\0';
		if (!line[strspn(line, " \t")])
			continue;
		snprintf(ring[count % lines], sizeof ring[0], "%s", line);
		count++;
	}
	fclose(f);
	size_t k = 0;
	for (int i = count > lines ? count - lines : 0; i < count && k < n; i++)
		k += (size_t)snprintf(buf + k, n - k, "\n  %s", ring[i % lines]);
}

/* Runs r->argv in r->cwd with standard output and error in r->log; fills the times, the
 * peak memory, the exit status and ok. */
static void run(struct nb_cli_run *r)
{
	double t0 = now();
	pid_t pid = fork();
	if (pid == 0) {
		int fd = open(r->log, O_WRONLY | O_CREAT | O_TRUNC, 0666);
		int in = open("/dev/null", O_RDONLY);
		if (fd < 0 || in < 0 || (r->cwd && chdir(r->cwd) != 0))
			_exit(126);
		dup2(in, 0);
		dup2(fd, 1);
		dup2(fd, 2);
		execv(r->argv[0], r->argv);
		dprintf(2, "cannot run %s: %s\n", r->argv[0], strerror(errno));
		_exit(127);
	}
	if (pid < 0) {
		r->exit_status = 126;
		snprintf(r->message, sizeof r->message, "%s could not be started: %s", r->name,
			 strerror(errno));
		return;
	}
	int status = 0;
	struct rusage ru;
	memset(&ru, 0, sizeof ru);
	while (wait4(pid, &status, 0, &ru) < 0 && errno == EINTR)
		;
	r->seconds = now() - t0;
	r->cpu_seconds = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
			 (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
	r->peak_kib = ru.ru_maxrss;
	r->exit_status = WIFEXITED(status) ? WEXITSTATUS(status)
					   : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
	struct stat st;
	int wrote = stat(r->image, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0;
	r->ok = r->exit_status == 0 && wrote;
	if (r->ok)
		return;
	char tail[700];
	tail_of(r->log, 6, tail, sizeof tail);
	if (WIFSIGNALED(status))
		snprintf(r->message, sizeof r->message, "%s was killed by signal %d%s", r->name,
			 WTERMSIG(status), tail);
	else if (r->exit_status)
		snprintf(r->message, sizeof r->message, "%s failed (exit status %d)%s", r->name,
			 r->exit_status, tail);
	else
		snprintf(r->message, sizeof r->message, "%s exited 0 but wrote no image%s", r->name,
			 tail);
}

/* The first line of `program --version` that starts with `prefix`. */
static void version_of(struct nb_cli_povray *p, const char *program, const char *prefix, char *out,
		       size_t n)
{
	struct nb_cli_run v = {.name = "version", .cwd = p->dir};
	snprintf(out, n, "unknown");
	snprintf(v.log, sizeof v.log, "%s/.version.txt", p->dir);
	snprintf(v.image, sizeof v.image, "%s", v.log);
	if (add_arg(&v, "%s", program) || add_arg(&v, "--version"))
		goto done;
	run(&v);
	FILE *f = fopen(v.log, "r");
	char line[256];
	while (f && fgets(line, sizeof line, f)) {
		if (!strncmp(line, prefix, strlen(prefix))) {
			line[strcspn(line, "\r\n")] = '\0';
			snprintf(out, n, "%.*s", (int)(n - 1), line);
			break;
		}
	}
	if (f)
		fclose(f);
	remove(v.log);
done:
	free_args(&v);
}

static void describe_machine(struct nb_cli_povray *p)
{
	time_t t = time(NULL);
	struct tm tm;
	gmtime_r(&t, &tm);
	strftime(p->date, sizeof p->date, "%Y-%m-%dT%H:%M:%SZ", &tm);
	char model[160] = "unknown CPU";
	FILE *f = fopen("/proc/cpuinfo", "r");
	char line[256];
	while (f && fgets(line, sizeof line, f)) {
		const char *colon = strchr(line, ':');
		if (colon && !strncmp(line, "model name", 10)) {
			colon += 1 + (colon[1] == ' ');
			snprintf(model, sizeof model, "%.*s", (int)strcspn(colon, "\n"), colon);
			break;
		}
	}
	if (f)
		fclose(f);
	struct utsname u;
	if (uname(&u) != 0)
		memset(&u, 0, sizeof u);
	snprintf(p->machine, sizeof p->machine, "%s, %ld cores, %s %s %s", model,
		 sysconf(_SC_NPROCESSORS_ONLN), u.sysname, u.release, u.machine);
}

/* ---- the two command lines ---- */

static int real_dir(const char *dir, char *out)
{
	return realpath(dir, out) && is_dir(out) ? 0 : -1;
}

/* POV-Ray's switches for what the render options say. */
static int povray_args(struct nb_cli_povray *p, const struct nb_cli_options *o, const char *povray,
		       char *msg, size_t n)
{
	struct nb_cli_run *r = &p->pov;
	char dir[PATH_MAX];
	int e = add_arg(r, "%s", povray) | add_arg(r, "-D") | add_arg(r, "+I%s", p->scene) |
		add_arg(r, "+O%s", strrchr(r->image, '/') + 1) | add_arg(r, "+W%d", p->width) |
		add_arg(r, "+H%d", p->height);
	if (p->exr)
		e |= add_arg(r, "+FE");
	else
		e |= add_arg(r, "+FN%d", o->bits == 16 ? 16 : 8);
	e |= add_arg(r, o->alpha ? "+UA" : "-UA");
	if (o->antialias) {
		e |= add_arg(r, "+A%g", o->aa_threshold) | add_arg(r, "+AM%d", o->aa_method) |
		     add_arg(r, "+R%d", o->aa_depth) |
		     add_arg(r, "Antialias_Gamma=%g", o->aa_gamma);
		e |= o->jitter ? add_arg(r, "+J%g", o->jitter_amount) : add_arg(r, "-J");
	} else {
		e |= add_arg(r, "-A");
	}
	e |= add_arg(r, "+Q%d", o->quality);
	if (o->have_clock)
		e |= add_arg(r, "+K%.17g", o->clock);
	if (o->file_gamma < 0)
		e |= add_arg(r, "File_Gamma=sRGB");
	else if (o->file_gamma > 0)
		e |= add_arg(r, "File_Gamma=%g", o->file_gamma);
	for (int i = 0; i < o->n_declares; i++)
		e |= add_arg(r, "Declare=%s", o->declares[i]);
	e |= add_arg(r, "+WT%d", p->threads);
	/* Include folders: the scene's, every -L, $NIMBUS_INCLUDE's, then nimbus's own include
	 * files, the order nimbus searches them in. */
	snprintf(dir, sizeof dir, "%s", p->scene);
	*strrchr(dir, '/') = '\0';
	e |= add_arg(r, "+L%s", dir[0] ? dir : "/");
	for (int i = 0; i < o->n_include_dirs; i++) {
		if (real_dir(o->include_dirs[i], dir) != 0) {
			snprintf(msg, n, "include folder '%s' does not exist", o->include_dirs[i]);
			return -1;
		}
		e |= add_arg(r, "+L%s", dir);
	}
	/* $NIMBUS_INCLUDE's folders, which nimbus searches after the -L ones. */
	const char *env = getenv("NIMBUS_INCLUDE");
	while (env && *env) {
		size_t len = strcspn(env, ":");
		char one[PATH_MAX];
		if (len > 0 && len < sizeof one) {
			memcpy(one, env, len);
			one[len] = '\0';
			if (real_dir(one, dir) == 0)
				e |= add_arg(r, "+L%s", dir);
		}
		env += len + (env[len] == ':');
	}
#ifdef NB_SRCDIR
	if (real_dir(NB_SRCDIR "/textures", dir) == 0)
		e |= add_arg(r, "+L%s", dir);
#endif
#ifdef NB_PKGDATADIR
	if (real_dir(NB_PKGDATADIR "/textures", dir) == 0)
		e |= add_arg(r, "+L%s", dir);
#endif
	if (e)
		snprintf(msg, n, "out of memory");
	return e ? -1 : 0;
}

/* nimbus itself, with the user's render options as given and the output, threads and
 * quiet added (the last of a repeated option counts). */
static int nimbus_args(struct nb_cli_povray *p, char *msg, size_t n)
{
	struct nb_cli_run *r = &p->nb;
	char self[PATH_MAX];
	ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
	if (len <= 0) {
		snprintf(msg, n, "cannot find the nimbus program itself (/proc/self/exe)");
		return -1;
	}
	self[len] = '\0';
	int e = add_arg(r, "%s", self) | add_arg(r, "render") | add_arg(r, "%s", p->scene);
	for (int i = 0; i < p->c->n_render_args; i++)
		e |= add_arg(r, "%s", p->c->render_args[i]);
	e |= add_arg(r, "-o") | add_arg(r, "%s", r->image) | add_arg(r, "--threads") |
	     add_arg(r, "%d", p->threads) | add_arg(r, "--quiet");
	if (e)
		snprintf(msg, n, "out of memory");
	return e ? -1 : 0;
}

/* Reads the render options as nimbus would and prepares both commands; 0, or -1 with the
 * reason in msg (a usage error). */
static int prepare(struct nb_cli_povray *p, const char *povray, char *msg, size_t n)
{
	const struct nb_cli_compare *c = p->c;
	char **argv = calloc((size_t)c->n_render_args + 4, sizeof *argv);
	if (!argv) {
		snprintf(msg, n, "out of memory");
		return -1;
	}
	argv[0] = "nimbus";
	argv[1] = "render";
	argv[2] = (char *)c->scene;
	for (int i = 0; i < c->n_render_args; i++)
		argv[3 + i] = c->render_args[i];
	struct nb_cli_options o;
	int r = nb_cli_options_parse(&o, c->n_render_args + 3, argv, msg, n);
	if (r == 0 && o.command != NB_CLI_RENDER)
		r = nb_cli_reason(msg, n, "compare --povray takes render options, not %s",
				  o.command == NB_CLI_HELP ? "--help" : "--version");
	if (r == 0 && o.output)
		r = nb_cli_reason(msg, n,
				  "compare --povray names the images itself (in --report DIR); "
				  "drop '%s'",
				  o.output);
	if (r == 0 && nb_cli_options_animated(&o))
		r = nb_cli_reason(msg, n,
				  "compare --povray renders one frame; drop the animation options");
	if (r == 0 && !realpath(c->scene, p->scene))
		r = nb_cli_reason(msg, n, "cannot open scene '%s': %s", c->scene, strerror(errno));
	if (r == 0) {
		p->width = o.width;
		p->height = o.height;
		p->threads = o.threads > 0 ? o.threads : (int)sysconf(_SC_NPROCESSORS_ONLN);
		if (p->threads < 1)
			p->threads = 1;
		p->exr = o.format == NB_CLI_FORMAT_EXR;
		const char *ext = p->exr ? "exr" : "png";
		snprintf(p->pov.image, sizeof p->pov.image, "%s/povray.%s", p->dir, ext);
		snprintf(p->nb.image, sizeof p->nb.image, "%s/nimbus.%s", p->dir, ext);
		snprintf(p->pov.log, sizeof p->pov.log, "%s/povray.log", p->dir);
		snprintf(p->nb.log, sizeof p->nb.log, "%s/nimbus.log", p->dir);
		p->pov.name = "POV-Ray";
		p->nb.name = "nimbus";
		p->pov.cwd = p->dir; /* POV-Ray may always write into its current folder */
		r = povray_args(p, &o, povray, msg, n);
		if (r == 0)
			r = nimbus_args(p, msg, n);
	}
	nb_cli_options_release(&o);
	free(argv);
	return r;
}

/* ---- printing ---- */

static void print_run(FILE *f, const struct nb_cli_run *r)
{
	if (r->ok)
		fprintf(f, "%s: %.3f s (CPU %.3f s), peak memory %.1f MiB\n", r->name, r->seconds,
			r->cpu_seconds, (double)r->peak_kib / 1024.0);
	else
		fprintf(f, "%s: %s\n", r->name, r->message);
}

static void json_run(FILE *f, const char *key, const struct nb_cli_run *r)
{
	char cmd[4096];
	nb_cli_command_string(r->argv, cmd, sizeof cmd);
	fprintf(f, "\"%s\": {\"ok\": %s, \"exit_status\": %d, \"seconds\": ", key,
		r->ok ? "true" : "false", r->exit_status);
	nb_cli_json_number(f, r->seconds);
	fprintf(f, ", \"cpu_seconds\": ");
	nb_cli_json_number(f, r->cpu_seconds);
	fprintf(f, ", \"peak_kib\": %ld, \"version\": ", r->peak_kib);
	nb_cli_json_string(f, r->version);
	fprintf(f, ", \"command\": ");
	nb_cli_json_string(f, cmd);
	fprintf(f, ", \"image\": ");
	nb_cli_json_string(f, r->image);
	fprintf(f, ", \"message\": ");
	nb_cli_json_string(f, r->message);
	fprintf(f, "}");
}

double nb_cli_speedup(const struct nb_cli_povray *p)
{
	return p->pov.ok && p->nb.ok && p->nb.seconds > 0 ? p->pov.seconds / p->nb.seconds : NAN;
}

void nb_cli_povray_json(FILE *f, const struct nb_cli_povray *p)
{
	char *extra = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&extra, &len);
	if (!m)
		return;
	fprintf(m, "\"scene\": ");
	nb_cli_json_string(m, p->scene);
	fprintf(m, ", \"size\": [%d, %d], \"threads\": %d, ", p->width, p->height, p->threads);
	json_run(m, "povray", &p->pov);
	fprintf(m, ", ");
	json_run(m, "nimbus", &p->nb);
	fprintf(m, ", \"speedup\": ");
	nb_cli_json_number(m, nb_cli_speedup(p));
	fprintf(m, ", \"date\": ");
	nb_cli_json_string(m, p->date);
	fprintf(m, ", \"machine\": ");
	nb_cli_json_string(m, p->machine);
	fclose(m);
	if (p->compared)
		nb_cli_print_json(f, &p->out, p->c, extra);
	else
		fprintf(f, "{\"compared\": false, %s}\n", extra);
	free(extra);
}

/* ---- the command ---- */

static void remove_temp(struct nb_cli_povray *p)
{
	const char *names[] = {p->pov.image, p->nb.image, p->pov.log, p->nb.log};
	for (size_t i = 0; i < sizeof names / sizeof *names; i++)
		remove(names[i]);
	rmdir(p->dir);
}

int nb_cli_povray_compare(const struct nb_cli_compare *c)
{
	struct nb_cli_povray p;
	memset(&p, 0, sizeof p);
	p.c = c;
	char povray[PATH_MAX], msg[1024];
	int status = EXIT_OK, temp = !c->report;
	if (find_povray(povray, sizeof povray) != 0) {
		fprintf(stderr,
			"nimbus: POV-Ray is not installed: no 'povray' on the PATH%s (Debian: "
			"apt-get install povray povray-includes)\n",
			getenv("POVRAY") ? " or at $POVRAY" : "");
		return EXIT_FAILED;
	}
	if (temp) {
		const char *tmp = getenv("TMPDIR");
		snprintf(p.dir, sizeof p.dir, "%s/nimbus-compare-XXXXXX",
			 tmp && *tmp ? tmp : "/tmp");
		if (!mkdtemp(p.dir)) {
			fprintf(stderr, "nimbus: cannot create a folder for the renders (%s): %s\n",
				p.dir, strerror(errno));
			return EXIT_FAILED;
		}
	} else if (make_dirs(c->report) != 0 || !realpath(c->report, p.dir)) {
		fprintf(stderr, "nimbus: cannot create the report folder '%s': %s\n", c->report,
			strerror(errno));
		return EXIT_FAILED;
	}
	if (prepare(&p, povray, msg, sizeof msg) != 0) {
		fprintf(stderr, "nimbus: %s\nTry 'nimbus --help' for more information.\n", msg);
		status = EXIT_USAGE;
		goto done;
	}
	describe_machine(&p);
	version_of(&p, povray, "POV-Ray", p.pov.version, sizeof p.pov.version);
	snprintf(p.nb.version, sizeof p.nb.version, "nimbus %s", nb_version());
	remove(p.pov.image);
	remove(p.nb.image);
	if (!c->json)
		fprintf(stderr,
			"nimbus: rendering %s at %dx%d with POV-Ray, then nimbus (%d threads)\n",
			c->scene, p.width, p.height, p.threads);
	run(&p.pov);
	run(&p.nb);
	if (p.pov.ok && p.nb.ok) {
		status = nb_cli_compare_files(c, p.pov.image, p.nb.image, &p.out);
		p.compared = status == EXIT_OK;
	} else {
		status = EXIT_FAILED;
		if (!p.pov.ok)
			fprintf(stderr, "nimbus: %s\n", p.pov.message);
		if (!p.nb.ok)
			fprintf(stderr, "nimbus: %s\n", p.nb.message);
	}
	if (c->json) {
		nb_cli_povray_json(stdout, &p);
	} else {
		if (p.compared)
			nb_cli_print_outcome(stdout, &p.out, c);
		print_run(stdout, &p.pov);
		print_run(stdout, &p.nb);
		double s = nb_cli_speedup(&p);
		if (isfinite(s))
			printf("time ratio POV-Ray / nimbus %.3f (nimbus %.2fx %s)\n", s,
			       s >= 1 ? s : 1 / s, s >= 1 ? "faster" : "slower");
	}
	fflush(stdout);
	if (p.compared && c->diff && nb_cli_write_heat(&p.out, c->diff) != EXIT_OK)
		status = EXIT_FAILED;
	if (c->report && nb_cli_report_write(&p, msg, sizeof msg) != 0) {
		fprintf(stderr, "nimbus: the report: %s\n", msg);
		status = EXIT_FAILED;
	} else if (c->report && !c->json) {
		printf("report: %s/index.html\n", p.dir);
	}
	if (p.compared && nb_cli_thresholds(&p.out.r, c) != EXIT_OK)
		status = EXIT_FAILED;
done:
	nb_cli_outcome_release(&p.out);
	if (temp)
		remove_temp(&p);
	free_args(&p.pov);
	free_args(&p.nb);
	return status;
}
