# Tests (media_pov).
