// The scene settings table: every row round-trips through to_toml and back, each alone and all
// at once with non-default values generated from the rows; row defaults equal the structs'.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "core/scene.hpp"
#include "core/scene_table.hpp"

using namespace shaker;

namespace {

std::string text_of(const SettingValue& v) {
  std::ostringstream o;
  o.precision(17);
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::vector<double>>) {
          o << "[";
          for (double e : x) o << e << " ";
          o << "]";
        } else if constexpr (std::is_same_v<T, std::string>) {
          o << '"' << x << '"';
        } else {
          o << x;
        }
      },
      v);
  return o.str();
}

bool accepts(const Setting& row, double x) {
  return std::isfinite(x) && (row.lo_open ? x > row.lo : x >= row.lo) && (row.hi_open ? x < row.hi : x <= row.hi);
}

// A value the row accepts on its own that differs from its default, from its type and range
// alone, so that a new row is covered without editing this test.
SettingValue non_default(const Setting& row) {
  switch (row.type) {
    case SettingType::number: {
      const double d = std::get<double>(row.default_value);
      for (double x : {row.lo + 0.375 * (row.hi - row.lo), d + 1.25, d - 1.25, 0.5 * (d + row.lo), 0.5 * (d + row.hi)})
        if (accepts(row, x) && x != d) return x;
      break;
    }
    case SettingType::integer: {
      const auto d = std::get<std::int64_t>(row.default_value);
      return d <= row.int_hi - 2 ? d + 2 : d - 1;  // + 2: run.block_cycles 0 resolves to 1
    }
    case SettingType::choice: {
      const auto& d = std::get<std::string>(row.default_value);
      for (std::size_t i = 0; i < row.options.size(); ++i)
        if (row.options[i] == d) return row.options[(i + 1) % row.options.size()];
      break;
    }
    case SettingType::number_array: {
      const double lo = std::isfinite(row.lo) ? row.lo : -7.5;
      const double hi = std::isfinite(row.hi) ? row.hi : 12.25;
      return std::vector<double>{lo + 0.125 * (hi - lo), lo + 0.625 * (hi - lo)};
    }
    case SettingType::path: return "/nonexistent/" + row.key + ".h5";  // absolute: read back as written
    case SettingType::string: return std::get<std::string>(row.default_value) + "_other";
  }
  ADD_FAILURE() << row.name() << ": no non-default value found";
  return row.default_value;
}

// Reads to_toml(s) back (single-key checks only) and compares every row's value.
void expect_round_trip(const Scene& s, const std::string& what) {
  const std::string text = to_toml(s);
  Scene back;
  try {
    back = parse_scene_settings(text, "resolved.toml");
  } catch (const InputError& e) {
    FAIL() << what << ": " << e.what() << "\n" << text;
  }
  for (const Setting& row : scene_settings())
    EXPECT_EQ(row.get(back), row.get(s)) << what << ": " << row.name() << " read back as " << text_of(row.get(back))
                                         << ", written " << text_of(row.get(s));
}

}  // namespace

TEST(SceneTable, KeysAreUniqueAndSectionsTogether) {
  std::set<std::string> names, done;
  std::string current;
  for (const Setting& row : scene_settings()) {
    EXPECT_TRUE(names.insert(row.name()).second) << row.name() << " twice";
    if (row.section != current) {
      EXPECT_TRUE(done.insert(row.section).second) << "rows of [" << row.section << "] are not together";
      current = row.section;
    }
    EXPECT_FALSE(row.doc.empty()) << row.name();
    EXPECT_EQ(row.doc.find('|'), std::string::npos) << row.name() << ": a '|' breaks the docs' table";
  }
  EXPECT_EQ(done, (std::set<std::string>(scene_sections().begin(), scene_sections().end())));
}

// The rows' defaults and the structs' default member initialisers cannot drift apart.
TEST(SceneTable, RowDefaultsAreTheStructDefaults) {
  const Scene s{};
  for (const Setting& row : scene_settings()) {
    EXPECT_EQ(row.default_value, row.get(s)) << row.name();
    if (row.default_from) {
      EXPECT_EQ(row.default_from(s), row.default_value) << row.name();
      EXPECT_FALSE(row.default_text.empty()) << row.name() << ": a computed default needs its docs text";
    }
    if (row.type == SettingType::number) {
      EXPECT_TRUE(accepts(row, std::get<double>(row.default_value))) << row.name();
    }
    if (row.type == SettingType::integer) {
      const auto d = std::get<std::int64_t>(row.default_value);
      EXPECT_TRUE(d >= row.int_lo && d <= row.int_hi) << row.name();
    }
  }
}

// An empty scene takes every row's default (a resolve step may replace it).
TEST(SceneTable, EmptySceneTakesTheRowDefaults) {
  const Scene s = parse_scene("", "empty.toml");
  for (const Setting& row : scene_settings())
    if (!row.resolve) {
      EXPECT_EQ(row.get(s), row.default_value) << row.name();
    }
  EXPECT_EQ(s.run.block_cycles, 1);  // 0 resolved: 40 sample cycles in one-cycle blocks
}

// Each row alone set to a non-default value in the resolved default scene comes back from the
// resolved TOML, and no other row changes with it.
TEST(SceneTable, EachRowRoundTrips) {
  const Scene resolved = parse_scene_settings("", "empty.toml");
  for (const Setting& row : scene_settings()) {
    Scene s = resolved;
    const SettingValue v = non_default(row);
    ASSERT_NE(v, row.default_value) << row.name();
    row.set(s, v);
    ASSERT_EQ(row.get(s), v) << row.name();
    expect_round_trip(s, row.name() + " = " + text_of(v));
  }
}

// Every key at a non-default value at once. No valid scene has that (dsmc.weight != 1 wants mode
// md, which is the default), hence the single-key reader; scene.geometry stays vibrated_bed
// because a cube's resolved scene has no [plate] (EachRowRoundTrips covers it).
TEST(SceneTable, EveryKeyNonDefaultRoundTrips) {
  Scene s{};
  for (const Setting& row : scene_settings())
    if (row.name() != "scene.geometry") row.set(s, non_default(row));
  for (const Setting& row : scene_settings())
    if (row.name() != "scene.geometry") {
      EXPECT_NE(row.get(s), row.default_value) << row.name();
    }
  expect_round_trip(s, "every key");
  // The text names every key once.
  const std::string text = to_toml(s);
  for (const Setting& row : scene_settings())
    EXPECT_NE(text.find("\n" + row.key + " = "), std::string::npos) << row.name() << " missing:\n" << text;
}

// The names to_string() gives are those the choice rows accept.
TEST(SceneTable, ChoiceNamesAreToString) {
  const Scene s{};
  for (const Setting& row : scene_settings()) {
    if (row.type != SettingType::choice) continue;
    for (const std::string& name : row.options) {
      Scene t = s;
      row.set(t, name);
      EXPECT_EQ(row.get(t), SettingValue(name)) << row.name();
    }
  }
  EXPECT_STREQ(to_string(Mode::hybrid), "hybrid");
  EXPECT_STREQ(to_string(HydroSection::Continuation::automatic), "auto");
  EXPECT_STREQ(to_string(DsmcSection::EnskogDensity::cell), "cell");
}
