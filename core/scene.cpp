// Scene entry points: TOML text or file -> validated Scene (the rows of core/scene_table.cpp read
// by core/scene_reader.cpp, then the cross-key checks of scene_check.cpp), and the resolved scene
// back to TOML, walking the same rows.
#include "core/scene.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "core/errors.hpp"
#include "core/scene_reader.hpp"
#include "core/scene_table.hpp"

namespace shaker {

void check_scene_consistency(const Scene& s, Diagnostics& diags);  // scene_check.cpp

CollisionParams Scene::collision() const {
  CollisionParams p;
  p.e0 = grains.restitution;
  p.law = grains.restitution_law;
  p.mu = grains.friction;
  p.beta0 = grains.tangential_restitution;
  return p;
}

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", text, "must be KEY=VALUE (given \"" + text + "\", e.g. grains.restitution=0.85)");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

namespace {

toml::table parse_toml(const std::string& toml_text, const std::string& file) {
  using scene_detail::kMaxNesting;
  using scene_detail::kMaxSceneBytes;
  if (toml_text.size() > kMaxSceneBytes) {
    throw InputError(file, "", "scene too large (given " + std::to_string(toml_text.size()) + " bytes, allowed at most " +
                                   std::to_string(kMaxSceneBytes) + ")");
  }
  if (const std::size_t depth = scene_detail::toml_nesting_depth(toml_text); depth > kMaxNesting) {
    throw InputError(file, "", "tables, keys or arrays nested too deep (given " + std::to_string(depth) +
                                   " levels, allowed at most " + std::to_string(kMaxNesting) +
                                   "; a scene needs 2: [section] key = [values])");
  }
  try {
    return toml::parse(toml_text, file);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw InputError(file, "",
                     "malformed TOML at line " + std::to_string(src.begin.line) + ", column " +
                         std::to_string(src.begin.column) + ": " + std::string(e.description()));
  }
}

}  // namespace

Scene parse_scene(const std::string& toml_text, const std::string& file,
                  const std::vector<Override>& overrides) {
  toml::table root = parse_toml(toml_text, file);
  Diagnostics d;
  std::set<std::string> override_keys;
  scene_detail::apply_overrides(root, overrides, d, override_keys);
  Scene s = scene_detail::read_settings(root, file, override_keys, d);
  s.set_keys = override_keys;
  check_scene_consistency(s, d);
  if (!d.empty()) d.raise();
  return s;
}

Scene parse_scene_settings(const std::string& toml_text, const std::string& file) {
  const toml::table root = parse_toml(toml_text, file);
  Diagnostics d;
  Scene s = scene_detail::read_settings(root, file, {}, d);
  if (!d.empty()) d.raise();
  return s;
}

Scene load_scene(const std::string& path, const std::vector<Override>& overrides) {
  // Only a regular file: a directory would read as empty (the default scene), a FIFO or a device
  // would block or never end.
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, "", "cannot open the scene file (missing or unreadable)");
  if (!fs::is_regular_file(st)) {
    const char* kind = fs::is_directory(st) ? "a directory" : fs::is_fifo(st) ? "a FIFO" :
                       fs::is_character_file(st) || fs::is_block_file(st) ? "a device" : "not a regular file";
    throw InputError(path, "", std::string("not a scene file (given ") + kind + ", allowed a regular TOML file)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the scene file (missing or unreadable)");
  // At most one byte past the limit is read, so a file that grows while read stays bounded.
  std::string text(scene_detail::kMaxSceneBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputError(path, "", "cannot read the scene file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > scene_detail::kMaxSceneBytes) {
    throw InputError(path, "", "scene too large (more than " + std::to_string(scene_detail::kMaxSceneBytes) +
                                   " bytes, allowed at most that)");
  }
  return parse_scene(text, path, overrides);
}

namespace {

// Shortest decimal that reads back as the same double (toml++'s printer uses 17 digits).
std::string format_float(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string format_value(const toml::node& v) {
  if (auto f = v.as_floating_point()) return format_float(f->get());
  if (auto a = v.as_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + format_value(*a->get(i));
    return s + "]";
  }
  std::ostringstream o;
  v.visit([&](const auto& x) { o << x; });
  return o.str();
}

// The resolved scene as TOML: one [section] per table, keys in the table's (sorted) order.
std::string format_toml(const toml::table& root) {
  std::string out;
  for (const auto& [name, sec] : root) {
    const auto* t = sec.as_table();
    if (!t) continue;
    out += (out.empty() ? "[" : "\n[") + std::string(name.str()) + "]\n";
    for (const auto& [k, v] : *t) out += std::string(k.str()) + " = " + format_value(v) + "\n";
  }
  return out;
}

void insert(toml::table& t, const std::string& key, const SettingValue& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::vector<double>>) {
          toml::array a;
          for (double e : x) a.push_back(e);
          t.insert(key, std::move(a));
        } else {
          t.insert(key, x);
        }
      },
      v);
}

}  // namespace

std::string to_toml(const Scene& s) {
  toml::table root;
  for (const Setting& row : scene_settings()) {
    // A periodic cube has no plate: a [plate] there would be refused on reading.
    if (row.section == "plate" && s.scene.geometry != GeometryKind::vibrated_bed) continue;
    if (!root.contains(row.section)) root.insert(row.section, toml::table{});
    insert(*root.get(row.section)->as_table(), row.key, row.get(s));
  }
  return format_toml(root);
}

}  // namespace shaker
