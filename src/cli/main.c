/* main.c: the nimbus command. A thin layer over the library: parse options, check them,
 * `nimbus render` (render.c). Every message the user sees is printed in src/cli/.
 *
 * `nimbus compare` goes to compare.c at once, `nimbus study` to study.c, `nimbus convert`
 * to convert.c.
 *
 * Exit status: 0 success; 1 the scene, the render or the write failed (or compare found
 * the images too different); 2 the command line was wrong or impossible, found before any
 * parsing or rendering work.
 */
#include <stdio.h>
#include <string.h>

#include "nimbus/nimbus.h"

#include "cli/compare.h"
#include "cli/convert.h"
#include "cli/heatmap.h"
#include "cli/options.h"
#include "cli/render.h"
#include "cli/study.h"

/* `nimbus compare ...` (compare.h); --help anywhere prints the usage. */
static int compare(int argc, char **argv)
{
	for (int i = 0; i < argc; i++) {
		if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
			nb_cli_usage(stdout);
			return 0;
		}
	}
	struct nb_cli_compare c;
	char msg[1024];
	int r = nb_cli_compare_parse(&c, argc, argv, msg, sizeof msg) != 0
			? nb_cli_usage_error("%s", msg)
			: nb_cli_compare_run(&c);
	nb_cli_compare_release(&c);
	nb_heat_release_fonts();
	return r;
}

/* `nimbus study ...` (study.h). */
static int study(int argc, char **argv)
{
	for (int i = 0; i < argc; i++) {
		if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
			nb_cli_usage(stdout);
			return 0;
		}
	}
	struct nb_cli_study s;
	char msg[1024];
	int r = nb_cli_study_parse(&s, argc, argv, msg, sizeof msg) != 0
			? nb_cli_usage_error("%s", msg)
			: nb_cli_study_run(&s);
	nb_cli_study_release(&s);
	nb_heat_release_fonts();
	return r;
}

/* `nimbus convert ...` (convert.h). */
static int convert(int argc, char **argv)
{
	for (int i = 0; i < argc; i++) {
		if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
			nb_cli_usage(stdout);
			return 0;
		}
	}
	struct nb_cli_convert c;
	char msg[1024];
	if (nb_cli_convert_parse(&c, argc, argv, msg, sizeof msg) != 0)
		return nb_cli_usage_error("%s", msg);
	return nb_cli_convert_run(&c);
}

int main(int argc, char **argv)
{
	struct nb_cli_options o;
	char msg[1024];
	int r;
	if (argc > 1 && !strcmp(argv[1], "compare"))
		return compare(argc - 2, argv + 2);
	if (argc > 1 && !strcmp(argv[1], "convert"))
		return convert(argc - 2, argv + 2);
	if (argc > 1 && !strcmp(argv[1], "study"))
		return study(argc - 2, argv + 2);
	if (nb_cli_options_parse(&o, argc, argv, msg, sizeof msg) != 0) {
		r = nb_cli_usage_error("%s", msg);
		nb_cli_options_release(&o);
		return r;
	}
	switch (o.command) {
	case NB_CLI_HELP:
		nb_cli_usage(stdout);
		r = 0;
		break;
	case NB_CLI_VERSION:
		printf("nimbus %s\n", nb_version());
		r = 0;
		break;
	default:
		r = nb_cli_render(&o);
		break;
	}
	nb_cli_options_release(&o);
	return r;
}
