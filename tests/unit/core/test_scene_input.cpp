// Input that must be refused, and how (issue 17, classes 4 and 5): bounded size and nesting,
// one value per --set, a screenful of errors, every limit stated, each value's source named,
// no second error caused by a refused value.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.hpp"
#include "core/scene.hpp"
#include "core/scene_reader.hpp"
#include "core/scene_table.hpp"

using namespace shaker;

namespace {

const char* kBed = "[grains]\ncount = 1000\n[box]\nwidth = 20.0\nheight = 100.0\n";

InputError refusal(const std::string& text, const std::vector<Override>& o = {}) {
  try {
    parse_scene(text, "s.toml", o);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", "", "");
}

bool mentions(const InputError& e, const std::string& file, const std::string& key, const std::string& text) {
  for (const auto& d : e.diagnostics())
    if (d.file == file && d.key == key && d.what.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(SceneInput, DeepDottedHeaderRefusedBeforeParsing) {
  std::string deep = "[a";
  for (int i = 0; i < 50000; ++i) deep += ".a";
  const InputError e = refusal(deep + "]\n");
  ASSERT_EQ(e.diagnostics().size(), 1u);
  EXPECT_EQ(e.diagnostics()[0].file, "s.toml");
  EXPECT_NE(e.diagnostics()[0].what.find("nested too deep"), std::string::npos) << e.what();
  // Arrays, inline tables and dotted keys count too; strings and comments do not.
  EXPECT_TRUE(mentions(refusal("x = " + std::string(40, '[') + std::string(40, ']')), "s.toml", "", "too deep"));
  std::string inline_tables = "1";
  for (int i = 0; i < 40; ++i) inline_tables = "{a = " + inline_tables + "}";
  EXPECT_TRUE(mentions(refusal("x = " + inline_tables), "s.toml", "", "too deep"));
  std::string dotted = "a";
  for (int i = 0; i < 30; ++i) dotted += ".a";
  EXPECT_TRUE(mentions(refusal(dotted + " = 1\n"), "s.toml", "", "too deep"));
  EXPECT_NO_THROW(parse_scene("[grains] # " + std::string(100, '[') + "\nrestitution = 0.9\n[hydro]\n"
                              "boundary_file = \"a.b.c.d.e.f.g.h.i.j.k.l.m.n.o.p.q.r.s[[[[[[[[[[[[[[[[[[\"\n",
                              "s.toml"));
}

TEST(SceneInput, NestingDepthOfValidScenesIsSmall) {
  EXPECT_LE(scene_detail::toml_nesting_depth("[sampling]\nphases = [0.0, 0.5]\n"), 2u);
  EXPECT_EQ(scene_detail::toml_nesting_depth("[a.b.c]\n"), 3u);
  EXPECT_EQ(scene_detail::toml_nesting_depth("s = '''[[[[\n'''\n# [[[[\n"), 0u);
}

TEST(SceneInput, OversizedSceneRefused) {
  const std::string big(scene_detail::kMaxSceneBytes + 1, '#');
  EXPECT_TRUE(mentions(refusal(big), "s.toml", "", "scene too large"));
}

TEST(SceneInput, SetValueIsOneTomlValue) {
  // A line break would have dropped the rest silently; trailing text is no value either.
  EXPECT_TRUE(mentions(refusal(kBed, {{"grains.count", "5\nbox.width = 3"}}), "--set", "grains.count", "line break"));
  EXPECT_TRUE(mentions(refusal(kBed, {{"grains.count", "5 6"}}), "--set", "grains.count", "not one TOML value"));
  EXPECT_TRUE(mentions(refusal(kBed, {{"grains.count", "5, b = 2"}}), "--set", "grains.count", "not one TOML value"));
  // A bare word is still a string, and a quoted one too.
  EXPECT_EQ(parse_scene(kBed, "s.toml", {{"scene.mode", "dsmc"}}).scene.mode, Mode::dsmc);
  EXPECT_EQ(parse_scene(kBed, "s.toml", {{"scene.mode", "\"dsmc\""}}).scene.mode, Mode::dsmc);
  EXPECT_TRUE(mentions(refusal(kBed, {{"grains.count", "5"}, {"grains.count", "6"}}), "--set", "grains.count",
                       "set twice"));
}

TEST(SceneInput, WholeNumberBeyond64BitsIsOutOfRange) {
  const InputError e = refusal(kBed, {{"scene.seed", "9223372036854775808"}});
  EXPECT_TRUE(mentions(e, "--set", "scene.seed", "out of range")) << e.what();
  EXPECT_FALSE(mentions(e, "--set", "scene.seed", "whole number")) << e.what();
  EXPECT_TRUE(mentions(refusal(kBed, {{"grains.count", "-99999999999999999999"}}), "--set", "grains.count",
                       "out of range"));
}

TEST(SceneInput, AtMostAScreenfulOfErrors) {
  std::string text = "[grains]\n";
  for (int i = 0; i < 5000; ++i) text += "bad" + std::to_string(i) + " = 1\n";
  const InputError e = refusal(text);
  EXPECT_EQ(e.diagnostics().size(), kMaxDiagnostics);
  EXPECT_EQ(e.dropped(), 5000u - kMaxDiagnostics);
  const std::string r = e.report();
  EXPECT_EQ(static_cast<std::size_t>(std::count(r.begin(), r.end(), '\n')) + 1, kMaxDiagnosticsLines);
  EXPECT_NE(r.find("4980 more problems not shown"), std::string::npos) << r.substr(r.size() - 200);
}

TEST(SceneInput, MessagesAreOneLineWhateverTheInput) {
  const InputError e = refusal("[scene]\nmode = \"md\\nerror: forged\"\n");
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("md\\nerror"), std::string::npos) << e.what();
}

// Every number's message states both of its finite limits (frequency, amplitude and duration
// were reported as "value > 0" with hidden upper limits).
TEST(SceneInput, EveryLimitIsStated) {
  for (const Setting& row : scene_settings()) {
    if (row.type != SettingType::number) continue;
    const double beyond = std::isfinite(row.hi) ? row.hi * 10.0 + 1.0 : (std::isfinite(row.lo) ? row.lo - 1.0 : NAN);
    if (std::isnan(beyond)) continue;
    std::string given = std::to_string(beyond);
    try {
      parse_scene_settings("[" + row.section + "]\n" + row.key + " = " + given + "\n", "s.toml");
      ADD_FAILURE() << row.name() << " accepted " << given;
    } catch (const InputError& e) {
      ASSERT_FALSE(e.diagnostics().empty());
      const std::string& what = e.diagnostics()[0].what;
      char hi[32], lo[32];
      std::snprintf(hi, sizeof hi, "%g", row.hi);
      std::snprintf(lo, sizeof lo, "%g", row.lo);
      auto plain = [](std::string s) {  // 1e+07 -> 1e7
        for (auto p = s.find("e+0"); p != std::string::npos; p = s.find("e+0")) s.replace(p, 3, "e");
        for (auto p = s.find("e+"); p != std::string::npos; p = s.find("e+")) s.replace(p, 2, "e");
        return s;
      };
      if (std::isfinite(row.hi)) {
        EXPECT_NE(what.find(plain(hi)), std::string::npos) << row.name() << ": " << what;
      }
      if (std::isfinite(row.lo)) {
        EXPECT_NE(what.find(plain(lo)), std::string::npos) << row.name() << ": " << what;
      }
    }
  }
}

TEST(SceneInput, CrossKeyErrorCausedBySetNamesSet) {
  // box.height from --set makes the file's plate amplitude reach the lid.
  const InputError e = refusal(kBed, {{"box.height", "7"}});
  ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
  EXPECT_EQ(e.diagnostics()[0].file, "--set");
  EXPECT_EQ(e.diagnostics()[0].key, "plate.amplitude");
  EXPECT_NE(e.diagnostics()[0].what.find("from --set: box.height"), std::string::npos) << e.what();
  // Without --set the same problem is the file's.
  const InputError f = refusal("[box]\nheight = 7\n");
  EXPECT_EQ(f.diagnostics().at(0).file, "s.toml");
}

TEST(SceneInput, NoSecondErrorAfterARefusedValue) {
  // box.height refused: its default (300) stands in; no cross-key complaint about grains in a
  // box nobody gave, nor about a lid the refused height would have placed.
  const InputError e = refusal("[grains]\ncount = 2000000\n[box]\nwidth = 20.0\nheight = -3\n");
  ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
  EXPECT_EQ(e.diagnostics()[0].key, "box.height");
  const InputError s = refusal("[box]\nwidth = 20\n", {{"box.height", "-3"}, {"hybrid.band", "\"manual\""}, {"hybrid.band_top", "50"},
                                                       {"scene.mode", "hybrid"}});
  EXPECT_EQ(s.diagnostics().size(), 1u) << s.what();
}

TEST(SceneInput, NoSecondErrorAfterAMisspeltKeyOrSection) {
  // [grain] meant [grains]: the default count (8333) is no one's, so "do not fit" would be false.
  const InputError e = refusal("[grain]\ncount = 5\n[box]\nwidth = 4\nheight = 10\n");
  ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
  EXPECT_NE(e.diagnostics()[0].what.find("did you mean \"grains\""), std::string::npos);
  const InputError k = refusal("[grains]\ncont = 5\n[box]\nwidth = 4\nheight = 10\n");
  ASSERT_EQ(k.diagnostics().size(), 1u) << k.what();
  EXPECT_EQ(k.diagnostics()[0].key, "grains.cont");
}

TEST(SceneInput, WholeNumberWrittenAsRealIsExplained) {
  EXPECT_TRUE(mentions(refusal(kBed, {{"grains.count", "1e3"}}), "--set", "grains.count",
                       "written as a whole number, without a point or exponent (given 1000.0, e.g. 1000;"));
}
