// The failure of a solver that can make no progress (docs/physics.md §5): thrown out of an
// advance with a message naming the time, the grains and the model; the run loop then
// checkpoints its last stop and exits 1, as for an interrupt.
#pragma once
#include <stdexcept>
#include <string>

namespace shaker {

struct Stalled : std::runtime_error {
  explicit Stalled(const std::string& why) : std::runtime_error(why) {}
};

}  // namespace shaker
