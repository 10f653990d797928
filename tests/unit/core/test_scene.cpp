// Scene parsing and validation: every rule, good and bad, table-driven; overrides; malformed TOML.
// The settings table itself (defaults, round trips) is tested in test_scene_table.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <numbers>
#include <string>

#include "core/errors.hpp"
#include "core/scene.hpp"
#include "core/scene_check.hpp"
#include "core/scene_table.hpp"

using namespace shaker;

namespace {

const char* kBase = R"(
[scene]
mode = "md"
geometry = "vibrated_bed"
seed = 7
[grains]
count = 1000
restitution = 0.9
friction = 0.5
tangential_restitution = 0.35
[box]
width = 20.0
height = 100.0
[plate]
amplitude = 3.0
frequency = 169.0
[run]
transient_cycles = 2
sample_cycles = 4
block_cycles = 2
)";

std::vector<Diagnostic> errors_of(const std::string& text, const std::vector<Override>& o = {}) {
  try {
    parse_scene(text, "s.toml", o);
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

// A round trip compared field by field over every row of the settings table (comparing to_toml
// with itself would pass a key dropped at its default).
void expect_same_settings(const Scene& want, const Scene& got) {
  for (const Setting& row : scene_settings()) EXPECT_EQ(row.get(got), row.get(want)) << row.name();
}

}  // namespace

TEST(Scene, BaseIsValidAndTyped) {
  const Scene s = parse_scene(kBase, "s.toml");
  EXPECT_EQ(s.scene.seed, 7u);
  EXPECT_EQ(s.grains.count, 1000);
  EXPECT_DOUBLE_EQ(s.box.width, 20.0);
  EXPECT_EQ(s.grains.restitution_law, RestitutionLaw::walton);
  EXPECT_EQ(s.sampling.phases.size(), 5u);  // default
}

TEST(Scene, EmptyFileTakesDefaults) {
  const Scene s = parse_scene("", "empty.toml");
  EXPECT_EQ(s.scene.mode, Mode::md);
  EXPECT_DOUBLE_EQ(s.grains.restitution, 0.9);
}

// Round trips of every key through to_toml: test_scene_table.cpp.
TEST(Scene, ResolvedSceneIsValid) {
  const Scene s = parse_scene(kBase, "s.toml");
  const Scene s2 = parse_scene(to_toml(s), "resolved.toml");  // cross-key checks pass again
  expect_same_settings(s, s2);
}

struct BadCase {
  const char* name;
  std::string section_key;  // "section.key" = value appended via override-free TOML edit
  std::string value;
  std::string expect_key;  // key named in the message
  std::string expect_text; // part of the message
};

class SceneBad : public ::testing::TestWithParam<BadCase> {};

// Each case replaces (or adds) one key in the base scene through --set semantics applied to the
// TOML text, then checks the single resulting message names the key and says what is allowed.
TEST_P(SceneBad, ReportsKeyValueAndAllowed) {
  const BadCase& c = GetParam();
  const auto d = errors_of(kBase, {{c.section_key, c.value}});
  ASSERT_FALSE(d.empty()) << c.name;
  bool found = false;
  for (const auto& x : d) {
    if (x.key == c.expect_key && x.what.find(c.expect_text) != std::string::npos) found = true;
  }
  std::string all;
  for (const auto& x : d) all += x.format() + "\n";
  EXPECT_TRUE(found) << c.name << ":\n" << all;
  for (const auto& x : d) EXPECT_NE(x.what.find("allowed"), std::string::npos) << x.format();
}

INSTANTIATE_TEST_SUITE_P(
    Rules, SceneBad,
    ::testing::Values(
        BadCase{"e above 1", "grains.restitution", "1.5", "grains.restitution", "given 1.5"},
        BadCase{"e below 0", "grains.restitution", "-0.1", "grains.restitution", "out of range"},
        BadCase{"e zero in md", "grains.restitution", "0", "grains.restitution", "cannot be run by the event-driven MD"},
        BadCase{"beta0 above 1", "grains.tangential_restitution", "1.2", "grains.tangential_restitution", "-1 <= value <= 1"},
        BadCase{"beta0 below -1", "grains.tangential_restitution", "-1.01", "grains.tangential_restitution", "out of range"},
        BadCase{"negative mu", "grains.friction", "-0.5", "grains.friction", "0 <= value"},
        BadCase{"zero count", "grains.count", "0", "grains.count", "out of range"},
        BadCase{"negative count", "grains.count", "-5", "grains.count", "out of range"},
        BadCase{"count as float", "grains.count", "10.5", "grains.count", "whole number"},
        BadCase{"narrow box", "box.width", "3.9", "box.width", "4 <= value"},
        BadCase{"nan", "grains.restitution", "nan", "grains.restitution", "out of range"},
        BadCase{"inf", "plate.frequency", "inf", "plate.frequency", "out of range"},
        BadCase{"string for number", "grains.restitution", "\"high\"", "grains.restitution", "must be a number"},
        BadCase{"phase 1", "sampling.phases", "[0.0, 1.0]", "sampling.phases", "value < 1"},
        BadCase{"phase negative", "sampling.phases", "[-0.2]", "sampling.phases", "0 <= value"},
        BadCase{"phases unsorted", "sampling.phases", "[0.5, 0.2]", "sampling.phases", "strictly increasing"},
        BadCase{"phases empty", "sampling.phases", "[]", "sampling.phases", "at least one"},
        BadCase{"zero column width", "sampling.lateral_column_width", "0", "sampling.lateral_column_width", "0 < value"},
        BadCase{"negative column width", "sampling.lateral_column_width", "-5", "sampling.lateral_column_width", "out of range"},
        BadCase{"column wider than box", "sampling.lateral_column_width", "25", "sampling.lateral_column_width", "wider than the box"},
        BadCase{"column width string", "sampling.lateral_column_width", "\"wide\"", "sampling.lateral_column_width", "must be a number"},
        BadCase{"bands unsorted", "sampling.lateral_bands", "[0, 20, 10]", "sampling.lateral_bands", "strictly increasing"},
        BadCase{"bands repeated", "sampling.lateral_bands", "[0, 10, 10]", "sampling.lateral_bands", "strictly increasing"},
        BadCase{"one band edge", "sampling.lateral_bands", "[5]", "sampling.lateral_bands", "at least 2 edges"},
        BadCase{"bands empty", "sampling.lateral_bands", "[]", "sampling.lateral_bands", "must not be empty"},
        BadCase{"band edge string", "sampling.lateral_bands", "[0, \"x\"]", "sampling.lateral_bands", "array of numbers"},
        BadCase{"band edge inf", "sampling.lateral_bands", "[0, inf]", "sampling.lateral_bands", "out of range"},
        BadCase{"bad law", "grains.restitution_law", "\"waltn\"", "grains.restitution_law", "did you mean \"walton\""},
        BadCase{"bad mode", "scene.mode", "\"mdd\"", "scene.mode", "did you mean \"md\""},
        BadCase{"bad geometry", "scene.geometry", "\"cube\"", "scene.geometry", "allowed"},
        BadCase{"unknown key", "grains.restitutoin", "0.9", "grains.restitutoin", "did you mean \"grains.restitution\""},
        BadCase{"too many grains", "grains.count", "2000000", "grains.count", "do not fit below the lid"},
        BadCase{"plate reaches lid", "plate.amplitude", "49.5", "plate.amplitude", "reaches the lid"},
        BadCase{"zero frequency", "plate.frequency", "0", "plate.frequency", "0 < value <= 1e7 (Hz)"},
        BadCase{"negative gravity", "scene.gravity", "-9.81", "scene.gravity", "0 < value (m/s^2)"},
        BadCase{"zero bin", "sampling.bin_height", "0", "sampling.bin_height", "0 < value <= 1e6"},
        BadCase{"block longer than sampling", "run.block_cycles", "10", "run.block_cycles", "longer than the sampling"},
        BadCase{"zero band bottom", "hybrid.band_bottom", "0", "hybrid.band_bottom", "0 < value <= 1e7"},
        BadCase{"negative exchange interval", "hybrid.exchange_interval", "-0.1", "hybrid.exchange_interval", "0 < value <= 1000"},
        BadCase{"negative cross cell width", "hybrid.cross_cell_width", "-1", "hybrid.cross_cell_width", "0 <= value"},
        BadCase{"unknown hybrid key", "hybrid.band_botom", "30", "hybrid.band_botom", "did you mean \"hybrid.band_bottom\""},
        BadCase{"duration with bed", "run.duration", "5.0", "run.duration", "periodic_cube"},
        BadCase{"bad dsmc collision", "dsmc.collision", "\"enskg\"", "dsmc.collision", "did you mean \"enskog\""},
        BadCase{"bad enskog density", "dsmc.enskog_density", "\"row\"", "dsmc.enskog_density", "allowed"},
        BadCase{"negative dsmc step", "dsmc.time_step", "-0.1", "dsmc.time_step", "0 <= value"},
        BadCase{"negative cell height", "dsmc.cell_height", "-1", "dsmc.cell_height", "0 <= value"},
        BadCase{"negative cell width", "dsmc.cell_width", "-1", "dsmc.cell_width", "0 <= value"},
        BadCase{"negative subcells", "dsmc.subcell_simulators", "-2", "dsmc.subcell_simulators", "0 <= value"},
        BadCase{"zero weight", "dsmc.weight", "0", "dsmc.weight", "0 < value <= 1e9"},
        BadCase{"unknown dsmc key", "dsmc.cel_height", "0.5", "dsmc.cel_height", "did you mean \"dsmc.cell_height\""}),
    [](const ::testing::TestParamInfo<BadCase>& i) {
      std::string n = i.param.name;
      for (auto& ch : n) if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(Scene, LateralMapKeys) {
  const Scene s = parse_scene(kBase, "s.toml");  // box.width 20
  EXPECT_DOUBLE_EQ(s.sampling.lateral_column_width, 10.0);
  EXPECT_EQ(s.sampling.lateral_bands, (std::vector<double>{0, 10, 20, 35, 60, 100}));
  const Scene narrow = parse_scene(kBase, "s.toml", {{"box.width", "8"}});  // default: the whole box
  EXPECT_DOUBLE_EQ(narrow.sampling.lateral_column_width, 8.0);
  const Scene t = parse_scene(kBase, "s.toml", {{"sampling.lateral_column_width", "20"},
                                                {"sampling.lateral_bands", "[-3, 0.5, 40]"}});
  EXPECT_DOUBLE_EQ(t.sampling.lateral_column_width, 20.0);
  EXPECT_EQ(t.sampling.lateral_bands, (std::vector<double>{-3, 0.5, 40}));
  const std::string toml = to_toml(t);
  EXPECT_NE(toml.find("lateral_column_width = 20"), std::string::npos) << toml;
  EXPECT_NE(toml.find("lateral_bands = [-3.0, 0.5, 40.0]"), std::string::npos) << toml;
  expect_same_settings(t, parse_scene(toml, "resolved.toml"));
  EXPECT_NE(to_toml(narrow).find("lateral_column_width = 8"), std::string::npos);
}

// The hybrid's cross-key rules apply in mode "hybrid" only (the keys are inert otherwise).
TEST(Scene, HybridBandRules) {
  const Scene ok = parse_scene(kBase, "s.toml", {{"scene.mode", "\"hybrid\""}});
  EXPECT_EQ(ok.scene.mode, Mode::hybrid);
  EXPECT_DOUBLE_EQ(ok.hybrid.band_bottom, 35.0);
  EXPECT_DOUBLE_EQ(ok.hybrid.band_top, 45.0);
  EXPECT_DOUBLE_EQ(ok.hybrid.exchange_interval, 0.1);
  EXPECT_DOUBLE_EQ(ok.hybrid.cross_cell_width, 10.0);
  expect_same_settings(ok, parse_scene(to_toml(ok), "resolved.toml"));
  EXPECT_TRUE(errors_of(kBase, {{"hybrid.band_top", "20"}}).empty());  // mode md: not checked
  auto first = [](const std::vector<Diagnostic>& d) { return d.empty() ? Diagnostic{} : d.front(); };
  const Override hyb{"scene.mode", "\"hybrid\""}, manual{"hybrid.band", "\"manual\""};
  auto d = errors_of(kBase, {hyb, manual, {"hybrid.band_top", "30"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(first(d).key, "hybrid.band_top");
  EXPECT_NE(first(d).what.find("must lie above hybrid.band_bottom"), std::string::npos) << first(d).what;
  d = errors_of(kBase, {hyb, manual, {"hybrid.band_bottom", "3.5"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(first(d).what.find("too close to the plate"), std::string::npos) << first(d).what;
  d = errors_of(kBase, {hyb, manual, {"hybrid.band_top", "99.5"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(first(d).what.find("at or above the lid"), std::string::npos) << first(d).what;
  // The automatic band (the default): a hand-placed edge would be ignored, so it is refused;
  // the pilot must fit in the transient and the band between plate and lid.
  EXPECT_EQ(ok.hybrid.band, HybridSection::Band::automatic);
  d = errors_of(kBase, {hyb, {"hybrid.band_bottom", "30"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(first(d).key, "hybrid.band_bottom");
  EXPECT_NE(first(d).what.find("used only with hybrid.band = \"manual\""), std::string::npos) << first(d).what;
  d = errors_of(kBase, {hyb, {"hybrid.pilot_cycles", "51"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(first(d).key, "hybrid.pilot_cycles");
  d = errors_of(kBase, {hyb, {"hybrid.band_width", "96"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(first(d).key, "hybrid.band_width");
  EXPECT_TRUE(errors_of(kBase, {hyb, {"hybrid.band_width", "95"}}).empty());
  // The pilot must count at least one exchange interval (pilot 2 cycles: its last one counts)
  // and place the band within the transient.
  d = errors_of(kBase, {hyb, {"run.transient_cycles", "50"}, {"hybrid.pilot_cycles", "2"}, {"hybrid.exchange_interval", "0.6"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(first(d).key, "hybrid.exchange_interval");
  EXPECT_NE(first(d).what.find("too long for the pilot"), std::string::npos) << first(d).what;
  EXPECT_TRUE(errors_of(kBase, {hyb, {"run.transient_cycles", "50"}, {"hybrid.pilot_cycles", "2"}, {"hybrid.exchange_interval", "0.5"}}).empty());
  d = errors_of(kBase, {hyb, {"run.transient_cycles", "10"}, {"hybrid.pilot_cycles", "10"}, {"hybrid.exchange_interval", "0.3"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(first(d).what.find("places the band after the transient"), std::string::npos) << first(d).what;
  EXPECT_TRUE(errors_of(kBase, {hyb, {"run.transient_cycles", "10"}, {"hybrid.pilot_cycles", "10"}, {"hybrid.exchange_interval", "0.25"}}).empty());
  d = errors_of(kBase, {hyb, {"scene.geometry", "\"periodic_cube\""}, {"run.duration", "1"}});
  EXPECT_TRUE(std::any_of(d.begin(), d.end(), [](const Diagnostic& x) {
    return x.key == "scene.geometry" && x.what.find("allowed \"vibrated_bed\"") != std::string::npos;
  }));
  d = errors_of(kBase, {hyb, {"dsmc.weight", "2"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(first(d).key, "dsmc.weight");
}

TEST(Scene, ReportsAllProblemsAtOnce) {
  const auto d = errors_of(kBase, {{"grains.restitution", "2"}, {"grains.friction", "-1"}, {"box.width", "1"}});
  EXPECT_EQ(d.size(), 3u);
}

TEST(Scene, OverrideMessagesNameTheCommandLine) {
  const auto d = errors_of(kBase, {{"grains.restitution", "2"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, "--set");
  EXPECT_EQ(d[0].format().rfind("error: --set: grains.restitution: ", 0), 0u) << d[0].format();
}

TEST(Scene, FileMessagesNameTheFileAndLine) {
  std::string text = kBase;
  text += "[sampling]\nbin_height = -1\n";
  const auto d = errors_of(text);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, "s.toml");
  EXPECT_NE(d[0].what.find("at line 22"), std::string::npos) << d[0].format();
}

TEST(Scene, GoodOverridesApply) {
  const Scene s = parse_scene(kBase, "s.toml", {{"grains.restitution", "0.85"}, {"scene.mode", "md"},
                                                {"grains.restitution_law", "constant"}, {"sampling.phases", "[0.25]"}});
  EXPECT_DOUBLE_EQ(s.grains.restitution, 0.85);
  EXPECT_EQ(s.grains.restitution_law, RestitutionLaw::constant);
  ASSERT_EQ(s.sampling.phases.size(), 1u);
  EXPECT_DOUBLE_EQ(s.sampling.phases[0], 0.25);
}

TEST(Scene, MalformedOverrides) {
  EXPECT_THROW(parse_override("grains.restitution"), InputError);
  EXPECT_THROW(parse_override("=3"), InputError);
  auto d = errors_of(kBase, {{"restitution", "0.5"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].what.find("SECTION.KEY"), std::string::npos);
  d = errors_of(kBase, {{"grain.restitution", "0.5"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].what.find("did you mean \"grains\""), std::string::npos);
}

TEST(Scene, MalformedTomlGivesLineAndColumn) {
  const auto d = errors_of("[grains]\ncount = = 3\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].what.find("line 2"), std::string::npos) << d[0].format();
  EXPECT_NE(d[0].what.find("column"), std::string::npos) << d[0].format();
}

TEST(Scene, UnknownSectionSuggests) {
  const auto d = errors_of(std::string(kBase) + "[grain]\ncount = 3\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key, "grain");
  EXPECT_NE(d[0].what.find("did you mean \"grains\""), std::string::npos);
}

TEST(Scene, MissingFile) {
  try {
    load_scene("/nonexistent/scene.toml");
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].file, "/nonexistent/scene.toml");
  }
}

TEST(Scene, PeriodicCubeRules) {
  const std::string cube = "[scene]\ngeometry = \"periodic_cube\"\n[grains]\ncount = 500\n[box]\nwidth = 20\n[run]\nduration = 10\n";
  EXPECT_NO_THROW(parse_scene(cube, "c.toml"));
  auto d = errors_of(cube + "[plate]\namplitude = 1\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key, "plate");
  d = errors_of(cube, {{"run.duration", "0"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key, "run.duration");
  d = errors_of(cube, {{"grains.count", "1"}});  // no temperature about the mean velocity
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key, "grains.count");
  d = errors_of(cube, {{"grains.count", "8001"}});  // 20^3 lattice sites
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key, "grains.count");
}

TEST(Scene, DsmcRules) {
  const std::vector<Override> dsmc = {{"scene.mode", "\"dsmc\""}};
  const Scene s = parse_scene(kBase, "s.toml", {{"scene.mode", "\"dsmc\""}, {"dsmc.collision", "\"enskog\""},
                                                {"dsmc.cell_width", "5"}});
  EXPECT_EQ(s.scene.mode, Mode::dsmc);
  EXPECT_EQ(s.dsmc.collision, DsmcSection::Collision::enskog);
  EXPECT_DOUBLE_EQ(s.dsmc.cell_width, 5.0);
  EXPECT_DOUBLE_EQ(s.dsmc.weight, 1.0);
  const Scene s2 = parse_scene(to_toml(s), "resolved.toml");
  expect_same_settings(s, s2);
  EXPECT_EQ(s2.dsmc.collision, DsmcSection::Collision::enskog);
  auto one = [&](const char* key, const char* value, const char* text) {
    auto o = dsmc;
    o.push_back({key, value});
    const auto d = errors_of(kBase, o);
    ASSERT_EQ(d.size(), 1u) << key;
    EXPECT_EQ(d[0].key, key);
    EXPECT_NE(d[0].what.find(text), std::string::npos) << d[0].format();
    EXPECT_NE(d[0].what.find("allowed"), std::string::npos) << d[0].format();
  };
  one("dsmc.weight", "2", "allowed 1");
  one("dsmc.cell_width", "21", "wider than the box");
  one("dsmc.cell_height", "101", "taller than the box");
  // The same values are not checked in md mode (the section is inert there).
  EXPECT_TRUE(errors_of(kBase, {{"dsmc.weight", "2"}}).empty());
}

TEST(Scene, DerivedFigures) {
  const Scene s = parse_scene(kBase, "s.toml");
  const auto f = derive_figures(s);
  EXPECT_NEAR(f.grains_per_area, 1000.0 / 400.0, 1e-12);
  // A (2 pi f)^2 / g with the default grains (165 um) and gravity (9.81 m/s^2), to round-off.
  const double omega = 2.0 * std::numbers::pi * 169.0;
  EXPECT_NEAR(f.a_max_over_g, 3.0 * 165e-6 * omega * omega / 9.81, 1e-13 * 56.9);
  EXPECT_NEAR(f.layer_depth, 2.5 * (std::numbers::pi / 6.0) / 0.64, 1e-12);  // N/area (pi/6) / 0.64
  const std::string report = check_report(s);
  EXPECT_NE(report.find("V_max"), std::string::npos);
  EXPECT_NE(report.find("[grains]"), std::string::npos);
}

TEST(Errors, NearestAndDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(nearest("frction", {"friction", "count"}), "friction");
  EXPECT_EQ(nearest("zzzzzzzz", {"friction", "count"}), "");
}
