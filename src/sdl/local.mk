# The SDL core: lexer, reserved words, symbols, directives, expressions, scene loading.
libnimbus_core_la_SOURCES += src/sdl/lexer.c src/sdl/keywords.c src/sdl/symtab.c \
	src/sdl/expr.c src/sdl/strings.c src/sdl/directive.c src/sdl/array.c src/sdl/sdl.c \
	src/sdl/rand.c src/sdl/spline.c src/sdl/fileio.c src/sdl/geometry.c
noinst_HEADERS += src/sdl/parser.h src/sdl/lexer.h src/sdl/symtab.h src/sdl/core.h \
	src/sdl/spline.h
EXTRA_DIST += src/sdl/README
