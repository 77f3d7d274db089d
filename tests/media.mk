# Tests (media).
