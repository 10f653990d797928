// Reading a parsed scene table into a Scene, one row of the settings table at a time, with the
// single-key checks (type, range, known names), and merging --set overrides. Internal to the
// scene files of core/.
#pragma once
#include <set>
#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <vector>

#include "core/errors.hpp"
#include "core/scene.hpp"

namespace shaker::scene_detail {

// Bounds checked before toml++ sees a text: toml++ recurses over nested tables, so a hostile file
// (a 50 000-level dotted header) would overflow the stack, and a huge one exhaust memory. A
// valid scene nests 2 deep ([section] key = [array]) and is a few kB.
inline constexpr std::size_t kMaxSceneBytes = 4u << 20;
inline constexpr std::size_t kMaxNesting = 16;

// The deepest nesting in TOML text: header and key dots, arrays and inline tables, found by a
// lexical scan that skips strings and comments. An over-estimate is harmless; it only refuses.
std::size_t toml_nesting_depth(std::string_view text);

// Applies KEY=VALUE overrides onto the parsed table, reporting malformed ones; override_keys
// gets the keys set, so that their messages name "--set" instead of the file.
void apply_overrides(toml::table& root, const std::vector<Override>& overrides, Diagnostics& d,
                     std::set<std::string>& override_keys);

// Every row of scene_settings() read from root (defaults where absent), unknown sections and
// keys reported. No cross-key checks.
Scene read_settings(const toml::table& root, const std::string& file, const std::set<std::string>& override_keys,
                    Diagnostics& d);

}  // namespace shaker::scene_detail
