#include "common/shading/option_settings.h"

#include <cstdlib>
#include <functional>
#include <limits>

#include "common/util/errors.h"
#include "common/util/number_text.h"

namespace rastray {

namespace {

constexpr double kNoLimit = std::numeric_limits<double>::max();

// One option: its key, how to read its value into the options, how to write it back as text.
struct SettingRule {
  std::string_view key;
  std::function<void(RenderOptions&, const std::string& value, const std::string& label)> set;
  std::function<std::string(const RenderOptions&)> get;
};

template <class E>
struct Choice {
  E value;
  std::string_view name;
};

// "a or b" for two choices, "one of a, b, c" for more.
template <class E>
std::string choices_words(const std::vector<Choice<E>>& choices) {
  std::string words = choices.size() > 2 ? "one of " : "";
  for (size_t i = 0; i < choices.size(); ++i)
    words += (i == 0 ? "" : choices.size() == 2 ? " or " : ", ") + std::string(choices[i].name);
  return words;
}

// `field` reaches the option inside RenderOptions (a member, or a member of roots).
template <class E, class Field>
SettingRule choice_rule(std::string_view key, Field field, std::vector<Choice<E>> choices) {
  return {key,
          [field, choices](RenderOptions& o, const std::string& v, const std::string& label) {
            for (const Choice<E>& c : choices)
              if (c.name == v) {
                field(o) = c.value;
                return;
              }
            throw InputError(label + ": expected " + choices_words(choices));
          },
          [field, choices](const RenderOptions& o) {
            for (const Choice<E>& c : choices)
              if (c.value == field(const_cast<RenderOptions&>(o))) return std::string(c.name);
            return std::string("?");
          }};
}

template <class E>
SettingRule choice_rule(std::string_view key, E RenderOptions::*member, std::vector<Choice<E>> choices) {
  return choice_rule<E>(key, [member](RenderOptions& o) -> E& { return o.*member; }, std::move(choices));
}

// The ladders' name tables (render_options.h) as choices.
template <class E, size_t N>
std::vector<Choice<E>> named(const std::pair<E, std::string_view> (&names)[N]) {
  std::vector<Choice<E>> out;
  for (const auto& [e, n] : names) out.push_back({e, n});
  return out;
}

int integer_value(const std::string& v, long long lo, long long hi, const std::string& label) {
  if (std::string problem = integer_problem(v, lo, hi); !problem.empty()) throw InputError(label + ": " + problem);
  return int(std::stoll(v));
}

double number_value(const std::string& v, double lo, double hi, const std::string& label) {
  if (std::string problem = number_problem(v, lo, hi); !problem.empty()) throw InputError(label + ": " + problem);
  return std::strtod(v.c_str(), nullptr);
}

bool switch_value(const std::string& v, const std::string& label) {
  if (v == "true" || v == "on" || v == "yes" || v == "1") return true;
  if (v == "false" || v == "off" || v == "no" || v == "0") return false;
  throw InputError(label + ": expected true or false, got " + shown_text(v));
}

std::string switch_text(bool on) { return on ? "true" : "false"; }

SettingRule int_rule(std::string_view key, int RenderOptions::*field, long long lo, long long hi) {
  return {key, [=](RenderOptions& o, const std::string& v, const std::string& l) { o.*field = integer_value(v, lo, hi, l); },
          [=](const RenderOptions& o) { return std::to_string(o.*field); }};
}

SettingRule number_rule(std::string_view key, double RenderOptions::*field, double lo, double hi) {
  return {key, [=](RenderOptions& o, const std::string& v, const std::string& l) { o.*field = number_value(v, lo, hi, l); },
          [=](const RenderOptions& o) { return number_text(o.*field); }};
}

SettingRule switch_rule(std::string_view key, bool RenderOptions::*field, bool inverted = false) {
  return {key,
          [=](RenderOptions& o, const std::string& v, const std::string& l) { o.*field = switch_value(v, l) != inverted; },
          [=](const RenderOptions& o) { return switch_text(o.*field != inverted); }};
}

// Samples per pixel: an s x s grid, so a square from 1 to 256.
void set_samples(RenderOptions& o, const std::string& v, const std::string& label) {
  int n = integer_problem(v, 1, 256).empty() ? int(std::stoll(v)) : 0;
  int s = 1;
  while ((s + 1) * (s + 1) <= n) ++s;
  if (n == 0 || s * s != n) throw InputError(label + ": expected a square from 1 to 256 (1, 4, 9, ...), got " + shown_text(v));
  o.samples_per_pixel = n;
}

const std::vector<SettingRule>& rules() {
  static const std::vector<SettingRule> table = {
      int_rule("threads", &RenderOptions::threads, 0, 256),
      choice_rule<ShadowOffset>("shadow-offset", &RenderOptions::shadow_offset,
                                {{ShadowOffset::Bound, "bound"}, {ShadowOffset::Epsilon, "epsilon"}}),
      number_rule("shadow-epsilon", &RenderOptions::shadow_epsilon, 0, kNoLimit),
      switch_rule("shadow-epsilon-fixed", &RenderOptions::shadow_epsilon_scaled, true),
      number_rule("shadow-bias", &RenderOptions::shadow_bias, 0, kNoLimit),
      number_rule("shadow-normal-offset", &RenderOptions::shadow_normal_offset, 0, 1000),
      int_rule("shadow-map-size", &RenderOptions::shadow_map_size, 0, 8192),
      int_rule("sphere-segments", &RenderOptions::sphere_segments, 0, 4096),
      int_rule("tessellation", &RenderOptions::tessellation, 0, 4096),
      choice_rule<geometry::RootFinder>(
          "root-finder", [](RenderOptions& o) -> geometry::RootFinder& { return o.roots.method; },
          named(kRootFinderNames)),
      choice_rule<geometry::RootBound>(
          "bound", [](RenderOptions& o) -> geometry::RootBound& { return o.roots.bound; }, named(kRootBoundNames)),
      {"root-tolerance",
       [](RenderOptions& o, const std::string& v, const std::string& l) { o.roots.tolerance = number_value(v, 0, kNoLimit, l); },
       [](const RenderOptions& o) { return number_text(o.roots.tolerance); }},
      {"root-steps",
       [](RenderOptions& o, const std::string& v, const std::string& l) { o.roots.max_steps = integer_value(v, 1, 1000000, l); },
       [](const RenderOptions& o) { return std::to_string(o.roots.max_steps); }},
      choice_rule<RayTriangleMethod>("ray-triangle", &RenderOptions::ray_triangle,
                                     {{RayTriangleMethod::Watertight, "watertight"},
                                      {RayTriangleMethod::MollerTrumbore, "moller"},
                                      {RayTriangleMethod::Planar, "planar"}}),
      choice_rule<Precision>("precision", &RenderOptions::precision,
                             {{Precision::Double, "double"}, {Precision::Float, "float"}}),
      choice_rule<TextureFilter>("texture-filter", &RenderOptions::texture_filter,
                                 {{TextureFilter::Bilinear, "bilinear"}, {TextureFilter::Nearest, "nearest"}}),
      {"spp", set_samples, [](const RenderOptions& o) { return std::to_string(o.samples_per_pixel); }},
      choice_rule<EdgeFunctions>("edge-functions", &RenderOptions::edge_functions,
                                 {{EdgeFunctions::Double, "double"},
                                  {EdgeFunctions::Float, "float"},
                                  {EdgeFunctions::Fixed4, "fixed4"},
                                  {EdgeFunctions::Fixed8, "fixed8"}}),
      switch_rule("top-left", &RenderOptions::top_left_rule),
      switch_rule("affine", &RenderOptions::perspective_correct, true),
      choice_rule<AccelStructure>("accel", &RenderOptions::accel, named(kAccelNames)),
      choice_rule<RasterTraversal>("raster-traversal", &RenderOptions::raster_traversal, named(kRasterTraversalNames)),
      choice_rule<DepthFormat>("depth-format", &RenderOptions::depth_format,
                               {{DepthFormat::EyeDouble, "eye"},
                                {DepthFormat::Float, "float"},
                                {DepthFormat::ReversedFloat, "reversed"},
                                {DepthFormat::Int24, "int24"}}),
      choice_rule<LoopSlip>(
          "slip", &RenderOptions::slip,
          {{LoopSlip::None, "none"}, {LoopSlip::LastHit, "last-hit"}, {LoopSlip::NoDepthWrite, "no-depth-write"}}),
  };
  return table;
}

const SettingRule* rule_named(std::string_view key) {
  for (const SettingRule& r : rules())
    if (r.key == key) return &r;
  return nullptr;
}

std::string keys_words() {
  std::string words;
  for (std::string_view k : setting_keys()) words += (words.empty() ? "" : ", ") + std::string(k);
  return words;
}

}  // namespace

SettingScope setting_scope(std::string_view key) {
  for (std::string_view k : {"shadow-offset", "shadow-epsilon", "shadow-epsilon-fixed", "root-finder", "bound",
                             "root-tolerance", "root-steps", "ray-triangle", "precision", "accel"})
    if (k == key) return SettingScope::Rays;
  for (std::string_view k : {"shadow-bias", "shadow-normal-offset", "shadow-map-size", "sphere-segments",
                             "tessellation", "edge-functions", "top-left", "affine", "raster-traversal", "depth-format"})
    if (k == key) return SettingScope::Raster;
  return SettingScope::Both;
}

std::vector<std::string_view> setting_keys() {
  std::vector<std::string_view> keys;
  for (const SettingRule& r : rules()) keys.push_back(r.key);
  return keys;
}

OptionSetting parse_setting(const std::string& text, const std::string& option) {
  size_t eq = text.find('=');
  OptionSetting s{text.substr(0, eq), eq == std::string::npos ? "true" : text.substr(eq + 1)};
  if (s.key == "no-top-left") s = {"top-left", switch_text(!switch_value(s.value, option + " " + shown_text(text)))};
  if (s.key.empty() || !rule_named(s.key))
    throw InputError(option + " " + shown_text(text) + ": expected KEY=VALUE with KEY one of " + keys_words());
  return s;
}

void apply_setting(RenderOptions& options, const OptionSetting& setting, const std::string& label) {
  const SettingRule* r = rule_named(setting.key);
  if (!r) throw InputError(label + ": no such option (expected one of " + keys_words() + ")");
  r->set(options, setting.value, label);
}

void apply_settings(RenderOptions& options, const std::vector<std::string>& settings, const std::string& option) {
  bool offset_given = false, epsilon_given = false;
  for (const std::string& text : settings) {
    OptionSetting s = parse_setting(text, option);
    apply_setting(options, s, option + " " + shown_text(text));
    offset_given |= s.key == "shadow-offset";
    epsilon_given |= s.key == "shadow-epsilon" || s.key == "shadow-epsilon-fixed";
  }
  if (epsilon_given && !offset_given) options.shadow_offset = ShadowOffset::Epsilon;
}

std::vector<std::string> settings_that_differ(const RenderOptions& side, const RenderOptions& base) {
  std::vector<std::string> out;
  bool epsilon = false, offset = false;
  for (const SettingRule& r : rules()) {
    std::string a = r.get(side);
    if (a == r.get(base)) continue;
    out.push_back(std::string(r.key) + "=" + a);
    epsilon |= r.key == "shadow-epsilon" || r.key == "shadow-epsilon-fixed";
    offset |= r.key == "shadow-offset";
  }
  // An epsilon given alone selects the epsilon offset (apply_settings): a side that keeps the bound says so.
  if (epsilon && !offset)
    out.push_back(std::string("shadow-offset=") + (side.shadow_offset == ShadowOffset::Bound ? "bound" : "epsilon"));
  return out;
}

std::string settings_words(const RenderOptions& side, const RenderOptions& base) {
  std::string words;
  for (const std::string& s : settings_that_differ(side, base)) words += (words.empty() ? "" : ", ") + s;
  return words;
}

std::string settings_words(const RenderOptions& side, const RenderOptions& base, bool rays) {
  std::string words;
  for (const std::string& s : settings_that_differ(side, base)) {
    SettingScope scope = setting_scope(s.substr(0, s.find('=')));
    if (scope == SettingScope::Both || (scope == SettingScope::Rays) == rays) words += (words.empty() ? "" : ", ") + s;
  }
  return words;
}

}  // namespace rastray
