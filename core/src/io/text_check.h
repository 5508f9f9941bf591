// Checks that a file the readers are given is UTF-8 text, so that a file saved in another
// encoding is named as such instead of failing later as "missing column" or a JSON error.
#pragma once

#include <string>

namespace bamboo::text_check {

/// InputError "the file is UTF-16; save it as UTF-8" for UTF-16 text with or without a
/// byte-order mark, "the file holds NUL bytes ..." for other binary data.
void check_utf8_text(const std::string& text);

}  // namespace bamboo::text_check
