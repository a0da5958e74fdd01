// Standard output that could not be written (a full disk, /dev/full, a closed pipe) is a failure, not a
// success: the command's results are lost.
#pragma once
#include <string>

namespace rastray::cli {

// Flushes std::cout and stdout; "" when everything written reached them, else why not ("No space left on device").
std::string standard_output_problem();

}  // namespace rastray::cli
