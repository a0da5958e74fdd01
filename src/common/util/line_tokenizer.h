// Line-oriented text formats (OBJ, MTL): refusing content that is not text, splitting logical lines
// into tokens, and strict numbers, so every complaint can say "file:LINE: what was expected".
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace rastray {

// Throws InputError when `bytes` is not text: empty, UTF-16 or UTF-32, a NUL or another control byte
// (what binary files are full of). Returns the text without a leading UTF-8 byte-order mark.
// `kind` names the format in messages ("OBJ").
std::string_view checked_text(std::string_view bytes, const std::string& file, const std::string& kind);

// One logical line: a trailing backslash continues it on the next physical line.
struct TextLine {
  int number = 0;  // 1-based, of its first physical line
  std::string_view text;  // without the line ending (continuations: the first line only)
  std::vector<std::string_view> tokens;  // separated by spaces and tabs, all physical lines joined
};
// Calls `visit` for every logical line; lines end in \n, \r\n or a lone \r.
void for_each_line(std::string_view text, const std::function<void(const TextLine&)>& visit);

// Drops the tokens from the first one that starts with '#' (a trailing comment).
void drop_comment(std::vector<std::string_view>& tokens);

// A real number as OBJ writes it: [+-] digits [. digits] [(e|E) [+-] digits], digits on at least one
// side of the point. Returns "" and sets `value`, or what is wrong: "is not a number", "is not finite",
// "is out of range for a 32-bit float" (the precision meshes are kept in).
std::string parse_real(std::string_view token, double& value);

// A decimal integer [+-] digits that fits in 32 bits. Returns "" and sets `value`, or what is wrong.
std::string parse_int32(std::string_view token, int32_t& value);

// Finite and within the float range (what scene data is stored in): the double-to-float conversion is defined.
bool fits_float(double v);

// `text` with control bytes shown as \xNN, so a message stays one line.
std::string printable(std::string_view text);

// As printable, cut to its first kMaxShownChars characters and "..." when longer: for names and values
// from a file (a JSON key, a material name) that can be megabytes long.
inline constexpr size_t kMaxShownChars = 60;
std::string shortened(std::string_view text);

// "\"tok\"" with non-printable bytes shown as \xNN and long tokens cut, for messages.
std::string quoted(std::string_view token);

}  // namespace rastray
