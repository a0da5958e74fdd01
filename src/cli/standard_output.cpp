#include "cli/standard_output.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace rastray::cli {

std::string standard_output_problem() {
  std::cout.flush();
  errno = 0;
  bool flushed = std::fflush(stdout) == 0;
  int error = errno;
  if (flushed && !std::ferror(stdout) && std::cout.good()) return "";
  // A write that failed earlier (std::endl flushes) leaves no errno behind, only the stream's error flag.
  return error != 0 ? std::strerror(error) : "a write failed";
}

}  // namespace rastray::cli
