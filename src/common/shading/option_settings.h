// The renderer options by the names the command line gives them, read from KEY=VALUE text. The shared
// command-line options, the per-side settings (--left-set / --right-set) and the viewer's lessons all go
// through this one table, so a key means the same thing everywhere.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "common/shading/render_options.h"

namespace rastray {

struct OptionSetting {
  std::string key, value;
};

// "KEY=VALUE", or a bare "KEY" for a switch (value "true"); throws InputError naming `option` when the
// text has no key or names no option.
OptionSetting parse_setting(const std::string& text, const std::string& option);
// Sets one option from its text; throws InputError "LABEL: expected ..." (LABEL names where it came from,
// e.g. "--left-set shadow-epsilon=x" or "--precision x").
void apply_setting(RenderOptions& options, const OptionSetting& setting, const std::string& label);
// Several "KEY=VALUE" texts in order. As on the command line, setting shadow-epsilon or shadow-epsilon-fixed
// selects shadow-offset=epsilon unless the list sets shadow-offset itself.
void apply_settings(RenderOptions& options, const std::vector<std::string>& settings, const std::string& option);

// Which loops an option changes: the ray-testing loops (raytrace, raytrace-naive, raster-naive), the
// triangle rasterizers (raster, gl), or both.
enum class SettingScope { Rays, Raster, Both };
SettingScope setting_scope(std::string_view key);

// Every key, in the order of the help text.
std::vector<std::string_view> setting_keys();
// Where `side` differs from `base`, as KEY=VALUE texts in the table's order (what a side changed: its label).
std::vector<std::string> settings_that_differ(const RenderOptions& side, const RenderOptions& base);
// The same, joined by ", " ("" when they are the same); with `rays` given, only the options that change
// that kind of loop (a ray-testing one when true).
std::string settings_words(const RenderOptions& side, const RenderOptions& base);
std::string settings_words(const RenderOptions& side, const RenderOptions& base, bool rays);

}  // namespace rastray
