# Tests (scenes): the media showcase scenes and their presets (owner: scenes).
#
# The scenes in scenes/ are compared with POV-Ray by tests/test_povray.sh (tests/pov.mk),
# which lists the folder.
EXTRA_DIST += scenes/cumulus.pov scenes/candle.pov scenes/campfire.pov scenes/smoke.pov \
	scenes/ground_fog.pov scenes/spotlight_beams.pov

# The media presets are installed where nimbus looks for include files after the scene's
# own folders ($(pkgdatadir)/textures, src/sdl/fileio.c).
nimbustexturesdir = $(pkgdatadir)/textures
dist_nimbustextures_DATA = textures/nimbus_media.inc
