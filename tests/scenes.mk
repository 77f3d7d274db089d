# Tests (scenes).
