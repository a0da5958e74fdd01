// Errors for bad user input: one clear line naming the file (and line/field) and what was wrong.
// The CLI maps InputError to exit status 2; everything else is exit status 1.
#pragma once

#include <stdexcept>
#include <string>

namespace rastray {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "file:line" for error messages (line <= 0 gives just "file").
inline std::string where(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

}  // namespace rastray
