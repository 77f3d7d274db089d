#!/bin/sh
# run.sh: builds the libFuzzer parser harness in its own build folder and fuzzes the scene
# parser for N seconds (default 180), seeded with every .pov file in tests/ and scenes/ and
# guided by a dictionary of POV-Ray keywords.
#
#   tests/fuzz/run.sh [SECONDS] [extra libFuzzer options...]
#
# Environment: FUZZ_BUILD (build folder, default /tmp/build-fuzz), CC (default clang),
# FUZZ_JOBS (parallel make jobs, default 2), FUZZ_CFLAGS (extra compiler flags, read when
# the folder is first configured; e.g. -fno-sanitize=float-cast-overflow to fuzz past a
# known finding, in a folder of its own).
# Findings (crash-*, leak-*, timeout-*, oom-*) land in $FUZZ_BUILD/fuzz-artifacts/; replay
# one with `$FUZZ_BUILD/tests/fuzz/fuzz_parser FILE`. The grown corpus is kept in
# $FUZZ_BUILD/fuzz-corpus/ so later runs start where this one stopped.
# Exit status: 0 when no crash, leak or out-of-memory was found (timeouts are listed but do
# not count: see below), 1 when one was, 2 on a setup error.
set -u

secs=${1:-180}
[ $# -gt 0 ] && shift
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${FUZZ_BUILD:-/tmp/build-fuzz}
jobs=${FUZZ_JOBS:-2}
: "${CC:=clang}"

die() {
	echo "run.sh: $*" >&2
	exit 2
}

command -v "$CC" >/dev/null 2>&1 || die "$CC not found (libFuzzer needs clang)"
[ -f "$src/configure" ] || (cd "$src" && autoreconf -fi) || die "autoreconf failed"
mkdir -p "$build" || die "cannot create $build"
cd "$build" || die "cannot enter $build"

# The library gets coverage instrumentation and sanitizers through CFLAGS; the harness
# itself adds -fsanitize=fuzzer (tests/pov.mk).
if ! [ -f Makefile ] || ! grep -q 'enable-fuzzing' config.status 2>/dev/null; then
	"$src/configure" -q CC="$CC" --enable-fuzzing --enable-sanitizers \
		CFLAGS="-g -O1 -fsanitize=fuzzer-no-link ${FUZZ_CFLAGS:-}" || die "configure failed"
fi
make -j"$jobs" tests/fuzz/fuzz_parser >make.log 2>&1 || {
	tail -n 30 make.log >&2
	die "building the harness failed (log: $build/make.log)"
}

seeds=$build/fuzz-seeds
corpus=$build/fuzz-corpus
artifacts=$build/fuzz-artifacts
rm -rf "$seeds"
mkdir -p "$seeds" "$corpus" "$artifacts"
i=0
for f in $(find "$src/tests" "$src/scenes" -name '*.pov' 2>/dev/null | sort); do
	i=$((i + 1))
	cp "$f" "$seeds/$i-$(basename "$f")"
done
echo "run.sh: $i seed scenes, fuzzing for $secs s"

dict=$build/fuzz-pov.dict
{
	for w in \
		'#version' '#declare' '#local' '#undef' '#include' '#if' '#ifdef' '#ifndef' \
		'#elseif' '#else' '#end' '#while' '#debug' '#warning' '#error' '#macro' '#for' \
		'#switch' '#case' '#range' '#break' '#default' '#fopen' '#read' '#write' \
		abs acos acosh adc_bailout all ambient ambient_light angle aperture append \
		area_light asin asinh assumed_gamma atan atan2 atanh background bezier_spline \
		bicubic_patch black_hole blob blue blur_samples bounded_by box boxed bozo \
		brilliance bumps camera case ceil checker clipped_by clock color colour \
		color_map conserve_energy cone confidence cos cosh crand cubic cubic_spline \
		cylinder cylindrical defined degrees density difference diffuse direction disc \
		div emission exp extinction fade_color fade_colour fade_distance fade_power \
		falloff false filter finish floor fog fresnel frequency function gradient \
		global_settings granite green height_field hexagon hollow image_height \
		image_width inside interior intersection intervals inverse ior irid isosurface \
		jitter lathe leopard light_source linear_spline look_at marble matrix \
		max_trace_level max media merge mesh metallic method min mod no no_image \
		no_reflection no_shadow noise_generator normal object off omega on onion open \
		orthographic panoramic parallel pattern perspective phong phong_size pi pigment \
		plane point_at poly polygon pow prism quadric quartic radians radius rainbow \
		ratio reflection refraction rgb rgbf rgbft rgbt right ripples rotate roughness \
		samples scale scattering select shadowless sin sinh sky sky_sphere smooth \
		sor specular sphere spherical spotlight sqrt sturm superellipsoid t tan tanh \
		text texture tightness torus transform translate transmit triangle true \
		turbulence u union up v variance vaxis_rotate vcross vdot version vlength \
		vnormalize vrotate warp wood wrinkles x y yes z \
		'{' '}' '<' '>' ',' ';' '=' '(' ')' '[' ']' '//' '/*' '*/' '<=' '>=' '!=' \
		'"' '.x' '.y' '.z' '.red' '.green' '.blue' '.filter' '.transmit' '1e300' \
		'-1e-300' '0.5' '1.0' '255' ; do
		# libFuzzer dictionary entries are C-style quoted strings.
		printf '"%s"\n' "$(printf '%s' "$w" | sed 's/\\/\\\\/g; s/"/\\"/g')"
	done
} > "$dict"

ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:allocator_may_return_null=1}
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_OPTIONS UBSAN_OPTIONS

# Run in an empty folder so relative #include names in generated inputs find nothing.
work=$build/fuzz-cwd
mkdir -p "$work"
cd "$work" || die "cannot enter $work"
# Fork mode lets the run go on past a timeout: an endless #while is stopped by the parser only
# after its 10^6-iteration limit, which takes minutes under the sanitizers. Timeouts are
# still saved as timeout-* files; crashes, leaks and out-of-memory stop the run.
"$build/tests/fuzz/fuzz_parser" -fork=1 -ignore_timeouts=1 -dict="$dict" \
	-max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
	-artifact_prefix="$artifacts/" "$@" "$corpus" "$seeds"
status=$?
bugs=$(ls "$artifacts" 2>/dev/null | grep -v -e '^timeout-' -e '^slow-unit-' | wc -l)
slow=$(ls "$artifacts" 2>/dev/null | grep -c -e '^timeout-' -e '^slow-unit-')
echo "run.sh: libFuzzer exit status $status; $bugs crash/leak/oom finding(s), $slow timeout(s) or slow unit(s)" \
	"in $artifacts"
[ "$bugs" -eq 0 ] && exit 0
exit 1
