// gnuplot as a writer of one file of a result set: the script and its log live in the set's staging
// area, the PNG is drawn there and joins the set only when it is a complete image.
#pragma once
#include <filesystem>
#include <string>

#include "common/util/output_set.h"

namespace rastray::cli {

// gnuplot is on the PATH (looked up here, not through a shell).
bool gnuplot_available();
// Runs `script` (text whose `set output` is `set.stage_path(png)`) and adds png to the set. Throws
// Interrupted when a signal arrived meanwhile, std::runtime_error when gnuplot fails or its PNG is not
// complete (a full disk), with gnuplot's first message.
void plot_into(OutputSet& set, const std::filesystem::path& png, const std::string& script);
// A path quoted for a gnuplot script.
std::string gnuplot_quote(const std::string& text);

}  // namespace rastray::cli
