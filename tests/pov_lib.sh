# pov_lib.sh: shell functions shared by the tests that render with POV-Ray and nimbus and
# compare the images (test_povray.sh, test_media_pov.sh); sourced, not run. The caller sets
# NB_POV_TIMEOUT (seconds per render).

# comment_file FILE: prints a file as TAP comments (at most 20 lines), so a failure's cause
# shows in the log.
comment_file() {
	[ -s "$1" ] && head -n 20 "$1" | sed 's/^/#   /'
}

# checksum FILE: prints the file's checksum (sha256sum, or POSIX cksum where that is missing).
checksum() {
	if command -v sha256sum >/dev/null 2>&1; then
		sha256sum < "$1" | cut -d' ' -f1
	else
		cksum < "$1" | tr ' ' '-'
	fi
}

# run_timeout CMD...: CMD, stopped after NB_POV_TIMEOUT seconds where timeout(1) exists.
run_timeout() {
	if command -v timeout >/dev/null 2>&1; then
		timeout "$NB_POV_TIMEOUT" "$@"
	else
		"$@"
	fi
}

# psnr_at_least P T: true when the PSNR P (a number, or inf for identical images) is T or more.
psnr_at_least() {
	awk -v p="$1" -v t="$2" 'BEGIN { if (p == "inf" || p == "+inf" || p + 0 >= t + 0) exit 0; exit 1 }'
}
