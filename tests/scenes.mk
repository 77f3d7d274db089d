# Tests (scenes): the media showcase scenes, their presets and data (owner: scenes).
#
# The scenes in scenes/ are compared with POV-Ray by tests/test_povray.sh (tests/pov.mk),
# which lists the folder. scenes/mkdf3 writes scenes/ammonite.df3 (the volume data of
# scenes/df3_volume.pov); tests/test_scenes.sh checks that the committed file is its output.
noinst_PROGRAMS += scenes/mkdf3
scenes_mkdf3_SOURCES = scenes/mkdf3.c
scenes_mkdf3_LDADD = -lm

TESTS += tests/test_scenes.sh
EXTRA_DIST += tests/test_scenes.sh \
	scenes/cumulus.pov scenes/candle.pov scenes/campfire.pov scenes/smoke.pov \
	scenes/ground_fog.pov scenes/spotlight_beams.pov scenes/df3_volume.pov \
	scenes/emitter_cloud.pov scenes/ammonite.df3 scenes/mkdf3.c

# The media presets are installed where nimbus looks for include files after the scene's
# own folders ($(pkgdatadir)/textures, src/sdl/fileio.c).
nimbustexturesdir = $(pkgdatadir)/textures
dist_nimbustextures_DATA = textures/nimbus_media.inc
