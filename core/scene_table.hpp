// The scene settings, one row per key: section, key, accessor into the Scene structs, type,
// default, range, unit, the note messages add to the range and a one-line doc. Parsing, to_toml,
// `shaker check` and docs/scene.md all walk these rows, so a new setting is one row plus its
// struct member and its use.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "core/scene.hpp"

namespace shaker {

// A setting's value as a scene writes it: a number, a whole number, text (a choice's name, a
// path or a string) or an array of numbers.
using SettingValue = std::variant<double, std::int64_t, std::string, std::vector<double>>;

enum class SettingType { number, integer, choice, number_array, path, string };

struct Setting {
  std::string section, key;
  SettingType type = SettingType::number;
  // number: accepted values lo .. hi, each end open or closed. number_array: the same for each
  // element (the lower end is always closed).
  double lo = 0.0, hi = 0.0;
  bool lo_open = false, hi_open = false;
  std::int64_t int_lo = 0, int_hi = 0;  // integer: lo <= value <= hi
  std::vector<std::string> options;     // choice: the names, in the order messages list them
  std::string unit;                     // for the docs; "" when dimensionless
  std::string note;                     // number: said after the range in messages ("" = none)
  std::string doc;                      // one line for docs/scene.md
  SettingValue default_value;           // equals the struct's default member initialiser
  // A default that depends on keys read before this one (empty: default_value), and how the
  // docs state it.
  std::function<SettingValue(const Scene&)> default_from;
  std::string default_text;
  // A step after reading, e.g. run.block_cycles = 0 replaced by the value it stands for.
  std::function<void(Scene&)> resolve;
  std::function<SettingValue(const Scene&)> get;
  std::function<void(Scene&, const SettingValue&)> set;

  std::string name() const { return section + "." + key; }
};

// Every setting, in reading order (a section's rows together). Messages follow this order.
const std::vector<Setting>& scene_settings();
// The sections, in the order messages and docs/scene.md list them.
const std::vector<std::string>& scene_sections();

// TOML text -> Scene with the single-key checks only (no cross-key checks): lets a test give
// every key a non-default value, which no valid scene can. Throws InputError.
Scene parse_scene_settings(const std::string& toml_text, const std::string& file);

}  // namespace shaker
