// UTF-16 and binary files named before parsing (see io/text_check.h).
#include "io/text_check.h"

#include <algorithm>

#include "bamboo/error.h"

namespace bamboo::text_check {

void check_utf8_text(const std::string& text) {
  const bool bom = text.size() >= 2 && ((text[0] == '\xFF' && text[1] == '\xFE') ||
                                        (text[0] == '\xFE' && text[1] == '\xFF'));
  // without a mark, ASCII in UTF-16 has a NUL in every other byte of its first characters
  const std::size_t probe = std::min<std::size_t>(text.size(), 64);
  int even_nuls = 0;
  int odd_nuls = 0;
  for (std::size_t i = 0; i < probe; ++i) {
    if (text[i] == '\0') ++(i % 2 == 0 ? even_nuls : odd_nuls);
  }
  const int pairs = static_cast<int>(probe / 2);
  const bool unmarked = pairs >= 2 && (even_nuls * 4 >= pairs * 3 || odd_nuls * 4 >= pairs * 3);
  if (bom || unmarked) throw InputError("the file is UTF-16; save it as UTF-8");
  if (text.find('\0') != std::string::npos) {
    throw InputError("the file holds NUL bytes, so it is not text; save it as UTF-8 text");
  }
}

}  // namespace bamboo::text_check
