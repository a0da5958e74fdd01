// Errors for bad user input: one clear line naming the file (and line/field) and what was wrong.
// The CLI maps InputError to exit status 2; everything else is exit status 1.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace rastray {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "file:line" for error messages (line <= 0 gives just "file").
inline std::string where(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

// A message as it may be printed: one line whatever names and values it quotes. Newlines, tabs and carriage
// returns become \n, \t, \r; other control characters (C0, DEL, C1) and bytes that are not UTF-8 become \xNN.
// Every line rastray prints on stderr goes through this, where it is printed.
std::string one_line(std::string_view text);

}  // namespace rastray
