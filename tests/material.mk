# Tests (material).
