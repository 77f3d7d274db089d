# Tests (density).
