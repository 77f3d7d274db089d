# `make bench`: POV-Ray versus nimbus timings (not part of `make check`). Owner: pov.
bench: nimbus$(EXEEXT)
	top_srcdir='$(abs_top_srcdir)' top_builddir='$(abs_top_builddir)' POVRAY='$(POVRAY)' \
	NIMBUS='$(abs_top_builddir)/nimbus$(EXEEXT)' $(SHELL) $(top_srcdir)/bench/bench.sh

.PHONY: bench
EXTRA_DIST += bench/bench.sh bench/README
