// The figures the viewer shows, as data before they are drawn: each a few words with its number, its unit
// and a sentence saying what it counts (the tooltip). A panel's figures are a list of lines in the order they
// are read; the normal layout draws them all, the projector layout as many as fit its column, by priority,
// and the screenshot's sidecar records every one of them with its exact value (drawn or not), so a test can
// hold the numbers of two layouts to each other and to the command line's.
#pragma once
#include <imgui.h>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rastray::viewer {

struct Fact {
  std::string key = {};  // the sidecar's name for the number ("left.covered"); empty: words without a number
  std::string text = {};  // what is drawn: "covered 11 919 px"
  std::string unit = {};  // "px", "tests", "ms", ... (every fact with a number has one)
  std::string tooltip = {};  // what it counts, in a sentence
  nlohmann::json value = nullptr;  // the number, exact (null: words only)
  ImU32 colour = 0;  // 0: the text colour
  ImU32 swatch = 0;  // != 0: a colour square before the words (an entry of a colour key)
  bool dim = false;  // a secondary line (timings, notes)
  bool mono = false;  // in the monospaced font (columns of numbers)
  bool timing = false;  // a time: differs run to run, so recorded under "times", not "numbers"
};

// One line of a panel's figures: its facts flow left to right and wrap, or a drawing of its own (a colour
// bar) `custom_height` high. Lines with a lower `priority` number are kept first when room is short.
struct FactLine {
  std::vector<Fact> items;
  int priority = 5;
  float custom_height = 0;
  std::function<void(float width)> custom;
};
using FactList = std::vector<FactLine>;

// A single fact on a line of its own.
FactLine fact_line(Fact fact, int priority = 5);
// A number with narrow no-break spaces between thousands (U+202F: a line never wraps inside it): 1 270 499.
std::string thousands(uint64_t v);

// The height `line` takes at `width` (wrapped), in the current fonts.
float fact_line_height(const FactLine& line, float width, ImFont* mono);
// Draws `line` at the cursor, `width` wide; hovering a fact shows its tooltip.
void draw_fact_line(const FactLine& line, float width, ImFont* mono);
// Which lines fit in `height`: by priority (then order), each line whole or not at all.
std::vector<bool> fit_facts(const FactList& facts, float width, float height, ImFont* mono);
// Draws the lines marked in `shown` (all when it is empty), in their order.
void draw_facts(const FactList& facts, float width, ImFont* mono, const std::vector<bool>& shown = {});

// Every fact of the list: [{key, text, unit, tooltip, value, drawn}], `shown` as for draw_facts.
nlohmann::json facts_json(const FactList& facts, const std::vector<bool>& shown = {});
// The numbers of the list (not the timings) into `numbers` (key -> value), the timings into `times`.
void collect_numbers(const FactList& facts, nlohmann::json& numbers, nlohmann::json& times);

}  // namespace rastray::viewer
