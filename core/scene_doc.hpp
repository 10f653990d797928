// The scene reference page (docs/scene.md), generated from the settings table.
#pragma once
#include <string>

namespace shaker {

// The whole page: its hand-written prose and one table per section from scene_settings().
// `shaker-docs scene` prints it; a unit test compares it with the committed docs/scene.md.
std::string scene_reference_page();

}  // namespace shaker
