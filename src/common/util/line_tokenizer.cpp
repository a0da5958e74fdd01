#include "common/util/line_tokenizer.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/util/errors.h"

namespace rastray {

namespace {

int line_of(std::string_view text, size_t offset) {
  int line = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) ++line;
  }
  return line;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Length of a run of digits starting at `i`.
size_t digits_at(std::string_view s, size_t i) {
  size_t n = 0;
  while (i + n < s.size() && is_digit(s[i + n])) ++n;
  return n;
}

}  // namespace

std::string_view checked_text(std::string_view bytes, const std::string& file, const std::string& kind) {
  if (bytes.empty()) throw InputError(file + ": empty file, expected " + kind + " text");
  auto starts = [&](std::string_view prefix) { return bytes.substr(0, prefix.size()) == prefix; };
  // UTF-32 first: its little-endian mark begins with the UTF-16 one.
  if (starts(std::string_view("\xFF\xFE\0\0", 4)) || starts(std::string_view("\0\0\xFE\xFF", 4)))
    throw InputError(file + ": UTF-32 text, expected " + kind + " as ASCII or UTF-8 (save it as UTF-8)");
  if (starts("\xFF\xFE") || starts("\xFE\xFF"))
    throw InputError(file + ": UTF-16 text, expected " + kind + " as ASCII or UTF-8 (save it as UTF-8)");
  if (starts("\xEF\xBB\xBF")) bytes.remove_prefix(3);
  for (size_t i = 0; i < bytes.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(bytes[i]);
    if (c >= 0x20 || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
      if (c != 0x7F) continue;
    }
    std::string where_text = where(file, line_of(bytes, i));
    // ASCII written as UTF-16 without a byte-order mark: every other byte is NUL.
    bool utf16 = c == 0 && bytes.size() >= 4 && (bytes[0] == '\0') != (bytes[1] == '\0') &&
                 (bytes[2] == '\0') != (bytes[3] == '\0');
    if (utf16) throw InputError(file + ": UTF-16 text, expected " + kind + " as ASCII or UTF-8 (save it as UTF-8)");
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", c);
    throw InputError(where_text + ": byte " + hex + " is not text, expected " + kind +
                     " text (is this a binary file?)");
  }
  return bytes;
}

void for_each_line(std::string_view text, const std::function<void(const TextLine&)>& visit) {
  size_t pos = 0;
  int number = 0;
  TextLine line;
  bool continuing = false;
  while (pos < text.size()) {
    size_t end = pos;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    std::string_view physical = text.substr(pos, end - pos);
    ++number;
    pos = end;
    if (pos < text.size()) pos += (text[pos] == '\r' && pos + 1 < text.size() && text[pos + 1] == '\n') ? 2 : 1;
    if (!continuing) {
      line = TextLine{};
      line.number = number;
      line.text = physical;
    }
    bool continues = !physical.empty() && physical.back() == '\\';
    if (continues) physical.remove_suffix(1);
    for (size_t i = 0; i < physical.size();) {
      while (i < physical.size() &&
             (physical[i] == ' ' || physical[i] == '\t' || physical[i] == '\f' || physical[i] == '\v'))
        ++i;
      size_t start = i;
      while (i < physical.size() && physical[i] != ' ' && physical[i] != '\t' && physical[i] != '\f' &&
             physical[i] != '\v')
        ++i;
      if (i > start) line.tokens.push_back(physical.substr(start, i - start));
    }
    continuing = continues && pos < text.size();
    if (!continuing) visit(line);
  }
}

void drop_comment(std::vector<std::string_view>& tokens) {
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i].front() == '#') {
      tokens.resize(i);
      return;
    }
  }
}

std::string parse_real(std::string_view t, double& value) {
  // Check the shape first: from_chars alone would also take "inf", "nan" and hex digits.
  size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  size_t whole = digits_at(t, i);
  i += whole;
  size_t fraction = 0;
  if (i < t.size() && t[i] == '.') {
    fraction = digits_at(t, i + 1);
    i += 1 + fraction;
  }
  if (whole + fraction == 0) {
    std::string rest(t.substr(t.size() > 0 && (t[0] == '+' || t[0] == '-') ? 1 : 0));
    for (char& c : rest) c = char(std::tolower(static_cast<unsigned char>(c)));
    bool special = rest == "inf" || rest == "infinity" || rest == "nan";
    return special ? "is not finite" : "is not a number";
  }
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    size_t j = i + 1;
    if (j < t.size() && (t[j] == '+' || t[j] == '-')) ++j;
    size_t exponent = digits_at(t, j);
    if (exponent == 0) return "is not a number";
    i = j + exponent;
  }
  if (i != t.size()) return "is not a number";
  std::string_view number = t[0] == '+' ? t.substr(1) : t;
  double v = 0;
  auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), v);
  if (ec == std::errc::result_out_of_range) {
    // Too small is fine (it is zero); too large is not.
    size_t e = number.find_first_of("eE");
    if (e != std::string_view::npos && number.substr(e + 1, 1) == "-") {
      value = 0;
      return "";
    }
    return "is out of range for a 32-bit float";
  }
  if (ec != std::errc() || end != number.data() + number.size()) return "is not a number";
  if (!std::isfinite(v)) return "is not finite";
  if (std::fabs(v) > double(std::numeric_limits<float>::max())) return "is out of range for a 32-bit float";
  value = v;
  return "";
}

std::string parse_int32(std::string_view t, int32_t& value) {
  size_t i = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? 1 : 0;
  size_t n = digits_at(t, i);
  if (n == 0 || i + n != t.size()) return "is not an integer";
  std::string_view number = t[0] == '+' ? t.substr(1) : t;
  long long v = 0;
  auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), v);
  if (ec != std::errc() || v > std::numeric_limits<int32_t>::max() || v < std::numeric_limits<int32_t>::min())
    return "is too large";
  value = int32_t(v);
  return "";
}

bool fits_float(double v) { return std::fabs(v) <= double(std::numeric_limits<float>::max()); }

std::string printable(std::string_view text) {
  std::string out;
  for (char ch : text) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    } else {
      out += ch;
    }
  }
  return out;
}

std::string shortened(std::string_view text) {
  if (text.size() <= kMaxShownChars) return printable(text);
  return printable(text.substr(0, kMaxShownChars)) + "...";
}

std::string quoted(std::string_view token) {
  std::string out = "\"";
  size_t shown = 0;
  for (char ch : token) {
    if (++shown > 40) {
      out += "...";
      break;
    }
    unsigned char c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

}  // namespace rastray
