# Tests of the SDL core (owner: sdlcore). They link a stub grammar, not src/sdl/parse_*.c.
SDL_CORE_TESTS = tests/test_lexer tests/test_expr tests/test_directives tests/test_macro
check_PROGRAMS += $(SDL_CORE_TESTS)
TESTS += $(SDL_CORE_TESTS)
tests_test_lexer_SOURCES = tests/test_lexer.c tests/sdl_stub_grammar.c
tests_test_lexer_LDADD = $(TEST_LIBS)
tests_test_expr_SOURCES = tests/test_expr.c tests/sdl_stub_grammar.c
tests_test_expr_LDADD = $(TEST_LIBS)
tests_test_directives_SOURCES = tests/test_directives.c tests/sdl_stub_grammar.c
tests_test_directives_LDADD = $(TEST_LIBS)
tests_test_macro_SOURCES = tests/test_macro.c tests/sdl_stub_grammar.c
tests_test_macro_LDADD = $(TEST_LIBS)
# User files through the real grammar (nb_scene_load_string).
check_PROGRAMS += tests/test_fileio
TESTS += tests/test_fileio
tests_test_fileio_LDADD = $(TEST_LIBS)
