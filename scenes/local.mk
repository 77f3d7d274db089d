# scenes: the showcase scenes (compared with POV-Ray by tests/test_povray.sh, which lists the
# folder) and their data. scenes/mkdf3 writes scenes/ammonite.df3 (the volume of
# df3_volume.pov); tests/test_scenes.sh checks that the committed file is its output.
noinst_PROGRAMS += scenes/mkdf3
scenes_mkdf3_SOURCES = scenes/mkdf3.c
scenes_mkdf3_LDADD = -lm

TESTS += tests/test_scenes.sh
EXTRA_DIST += tests/test_scenes.sh scenes/README scenes/ammonite.df3 \
	scenes/campfire.pov scenes/candle.pov scenes/cumulus.pov scenes/default.pov \
	scenes/desk_lamp.pov scenes/df3_volume.pov scenes/emitter_cloud.pov \
	scenes/ground_fog.pov scenes/marbles.pov scenes/pawns.pov scenes/smoke.pov \
	scenes/spotlight_beams.pov scenes/stratocumulus.pov scenes/stratus.pov \
	scenes/cirrus.pov scenes/cumulonimbus.pov scenes/torch.pov scenes/fireball.pov \
	scenes/plume.pov scenes/wisps.pov scenes/steam.pov scenes/fog_bank.pov scenes/haze.pov

# The preset libraries (textures/clouds.inc, fire.inc, smoke.inc): each of the 14 presets
# renders through its uniform interface with its study parameters changed, and agrees with
# POV-Ray.
TESTS += tests/test_presets.sh
EXTRA_DIST += tests/test_presets.sh

# The volume scenes (OpenVDB smoke and fire, a NIfTI head) and their data, made by the
# scripts in scenes/data/tools (scenes/data/README: provenance and licence).
EXTRA_DIST += scenes/vdb_plume.pov scenes/vdb_fire.pov scenes/medical_head.pov \
	scenes/data/README scenes/data/plume.vdb scenes/data/fire.vdb \
	scenes/data/phantom_head.nii.gz scenes/data/tools/simulate_smoke.py \
	scenes/data/tools/make_phantom.py scenes/data/tools/preview.py scenes/data/tools/README

# The volume scenes are not compared with POV-Ray (`// povray-compare: no`): their images
# at 160x120 are compared with committed ones instead.
TESTS += tests/test_volume_scenes.sh
EXTRA_DIST += tests/test_volume_scenes.sh tests/data/volume/golden/vdb_plume.png \
	tests/data/volume/golden/vdb_fire.png tests/data/volume/golden/medical_head.png
