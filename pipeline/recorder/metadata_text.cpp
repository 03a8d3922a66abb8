#include "pipeline/recorder/metadata_text.hpp"

namespace ace::recorder {
namespace {

// Length of the UTF-8 sequence starting at s[i], 0 when it is not a valid one (overlong forms,
// surrogates and code points past U+10FFFF included).
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  unsigned min = 0;
  unsigned code = 0;
  if (c < 0x80) return 1;
  if ((c & 0xE0) == 0xC0) {
    n = 2, min = 0x80, code = c & 0x1Fu;
  } else if ((c & 0xF0) == 0xE0) {
    n = 3, min = 0x800, code = c & 0x0Fu;
  } else if ((c & 0xF8) == 0xF0) {
    n = 4, min = 0x10000, code = c & 0x07u;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3Fu);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return n;
}

}  // namespace

Status check_metadata_text(const std::string& text, const char* what) {
  if (text.size() > kMaxMetadataText) {
    return Status::error(std::string(what) + " is " + std::to_string(text.size()) +
                         " bytes; at most " + std::to_string(kMaxMetadataText));
  }
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7F) {
      return Status::error(std::string(what) + " holds a control character (byte " +
                           std::to_string(c) + " at " + std::to_string(i) + "): plain text only");
    }
    const std::size_t n = utf8_length(text, i);
    if (n == 0) {
      return Status::error(std::string(what) + " is not valid UTF-8 (at byte " + std::to_string(i) +
                           ")");
    }
    i += n;
  }
  return Status::ok();
}

}  // namespace ace::recorder
