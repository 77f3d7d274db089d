/* scene_text.h: helpers for the tests that parse scene text (test_parse, test_parse_texture,
 * test_parse_media, test_fog, test_palette): load a scene from a string while collecting its messages, and
 * check that it parses, or fails where and how it should. Header-only, static inline: each
 * test program includes it once and uses what it needs. */
#ifndef NB_TESTS_SCENE_TEXT_H
#define NB_TESTS_SCENE_TEXT_H

#include <stdio.h>
#include <string.h>

#include "nimbus/scene.h"
#include "tap.h"

/* The warnings and debug output of the last load, one per line. */
static char messages[8192];

static inline void collect(void *user, enum nb_message_kind kind, const char *text)
{
	(void)user;
	(void)kind;
	size_t n = strlen(messages);
	snprintf(messages + n, sizeof messages - n, "%s\n", text);
}

/* Parses `text` as test.pov; NULL (err filled) when it fails. */
static inline struct nb_scene *load(const char *text, struct nb_error *err)
{
	struct nb_parse_options o;
	struct nb_scene *s = NULL;
	nb_parse_options_init(&o);
	o.message = collect;
	messages[0] = '\0';
	nb_error_clear(err);
	if (nb_scene_load_string(text, "test.pov", &o, &s, err) != NB_OK)
		return NULL;
	return s;
}

/* Loads a scene that must parse; reports the error otherwise. */
static inline struct nb_scene *ok_scene(const char *text, const char *what)
{
	struct nb_error err;
	struct nb_scene *s = load(text, &err);
	if (!tap_ok(s != NULL, "%s parses", what))
		printf("# %s:%d:%d: %s\n", err.file, err.line, err.column, err.message);
	return s;
}

/* A scene that must fail with `status` at line:column (column 0: any), with `msg` in the
 * message. */
static inline void fails(const char *text, int status, int line, int column, const char *msg)
{
	struct nb_error err;
	struct nb_scene *s = load(text, &err);
	int ok = !s && err.status == status && err.line == line &&
		 (column == 0 || err.column == column) && strstr(err.message, msg) != NULL;
	if (!tap_ok(ok, "error \"%s\" at %d:%d", msg, line, column))
		printf("# got status %d at %d:%d: %s\n", err.status, err.line, err.column, err.message);
	nb_scene_free(s);
}

#endif
