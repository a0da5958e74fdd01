// Names and values with newlines, tabs, carriage returns, other control characters or bytes that are not
// UTF-8, in every kind of name and value a message quotes: the message is still one line, with them escaped
// (\n, \t, \r, \xNN). Before, a newline in a scene path, --out, --renderer or --size gave a message of two or
// three lines (and a terminal acted on the control characters).
#include <gtest/gtest.h>

#include "badinput/bad_input_support.h"
#include "common/util/errors.h"

namespace rastray::test {
namespace {

TEST(EscapedMessages, OneLineIsWhatPrintingMakesOfAnyText) {
  EXPECT_EQ(rastray::one_line("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(rastray::one_line(std::string("\x01\x1b[31m\x7f", 7)), "\\x01\\x1B[31m\\x7F");
  EXPECT_EQ(rastray::one_line("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82"),
            "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82");  // UTF-8 stays
  EXPECT_EQ(rastray::one_line("\xff\xc3"), "\\xFF\\xC3");  // not UTF-8 (a lone byte, a sequence cut short)
  EXPECT_EQ(rastray::one_line("\xc0\xaf \xed\xa0\x80"), "\\xC0\\xAF \\xED\\xA0\\x80");  // an overlong '/', a surrogate
  EXPECT_EQ(rastray::one_line("\xc2\x9b"), "\\xC2\\x9B");  // U+009B, a C1 control (CSI)
  EXPECT_EQ(rastray::one_line(std::string("nul\0x", 5)), "nul\\x00x");
}

struct Row {
  std::string args;  // {D}: the scratch folder; {NL}, {TAB}, {CR}, {ESC}, {FF}: the characters
  std::string fragment;  // in the one line, escaped
};

std::string expand(std::string text, const std::filesystem::path& dir) {
  const std::pair<std::string, std::string> subs[] = {{"{D}", dir.string()}, {"{NL}", "\n"},    {"{TAB}", "\t"},
                                                      {"{CR}", "\r"},        {"{ESC}", "\x1b"}, {"{FF}", "\xff"}};
  for (const auto& [from, to] : subs)
    for (size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
  return text;
}

TEST(EscapedMessages, EveryKindOfNameAndValueIsEscapedOnOneLine) {
  auto dir = temp_dir();
  write_bytes(dir / "m.obj", triangle_obj());
  write_bytes(dir / "tab.json", R"({"caption": "x", "tab": "lab\nnowhere"})");
  write_bytes(dir / "key.json", R"({"caption": "x", "col\nour": 1})");
  const std::vector<Row> rows = {
      {"render '{D}/a{NL}b.obj' --out '{D}/o.png'", "a\\nb.obj: no such file"},  // a scene path
      {"render '{D}/{FF}.obj' --out '{D}/o.png'", "\\xFF.obj"},
      {"render '{D}/m.obj' --out '{D}/o{NL}.jpg'", "--out " + dir.string() + "/o\\n.jpg: expected a .png"},
      {"render '{D}/m.obj' --renderer 'ras{TAB}ter{CR}' --out '{D}/o.png'", "ras\\tter\\r"},
      {"render '{D}/m.obj' --size '1{NL}x2' --out '{D}/o.png'", "--size 1\\nx2"},
      {"render '{D}/m.obj' --threads '1{NL}' --out '{D}/o.png'", "got 1\\n"},  // a number, as CLI11 reports it
      {"render '{D}/m.obj' --out '{D}/o.png' '--bogus{ESC}[31m'", "--bogus\\x1B[31m"},  // an unknown option
      {"compare --left-set 'shadow-epsilon={ESC}' --out '{D}/out'", "shadow-epsilon=\\x1B"},
      {"view --lesson '{D}/l{NL}.json'", "l\\n.json"},  // a lesson's path, field names and values
      {"view --lesson '{D}/tab.json'", "\"lab\\nnowhere\""},
      {"view --lesson '{D}/key.json'", "unknown field \"col\\nour\""},
      {"diff '{D}/a{CR}.png' '{D}/b.png'", "a\\r.png"},
  };
  for (const Row& row : rows) {
    std::string args = expand(row.args, dir);
    SCOPED_TRACE(rastray::one_line(args));
    expect_bad_input(run_cli(args), {row.fragment});
  }
}

TEST(EscapedMessages, AWarningQuotingANameIsOneLine) {
  auto dir = temp_dir();
  write_bytes(dir / "s.json", R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "width": 8, "height": 6},
    "materials": {"m": {"texture": "lost\nfile.png"}},
    "meshes": [{"shape": "quad", "corner": [-1, -1, 0], "u": [2, 0, 0], "v": [0, 2, 0], "material": "m"}],
    "lights": [{"position": [0, 0, 3]}]})");
  CommandResult r = run_cli("render " + quote(dir / "s.json") + " --renderer raster --out " + quote(dir / "o.png"));
  expect_one_warning(r, {"lost\\nfile.png"});
}

}  // namespace
}  // namespace rastray::test
