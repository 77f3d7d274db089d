# Tests (parse_media).
