# Tests of the SDL scene grammar (src/sdl/parse_*.c): tests/test_parse is added once the SDL
# core (nb_parser_*, nb_expr_*) is in the library, so that `make check` keeps linking.
