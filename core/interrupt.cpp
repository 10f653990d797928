// The registry of files a second signal removes (core/interrupt.hpp): fixed slots, so that the
// signal handler only reads plain memory and calls unlink.
#include "core/interrupt.hpp"

#include <unistd.h>

#include <cstring>

namespace shaker {

namespace {
constexpr std::size_t kSlots = 8, kPathMax = 4096;
char g_paths[kSlots][kPathMax];
std::atomic<bool> g_used[kSlots];
}  // namespace

void register_file(const std::string& path) {
  if (path.size() >= kPathMax) return;
  for (std::size_t k = 0; k < kSlots; ++k) {
    if (g_used[k].load()) continue;
    std::memcpy(g_paths[k], path.c_str(), path.size() + 1);
    g_used[k].store(true);
    return;
  }
}

void unregister_file(const std::string& path) {
  for (std::size_t k = 0; k < kSlots; ++k)
    if (g_used[k].load() && path == g_paths[k]) {
      g_used[k].store(false);
      return;
    }
}

void remove_registered_files() noexcept {
  for (std::size_t k = 0; k < kSlots; ++k)
    if (g_used[k].load()) ::unlink(g_paths[k]);
}

}  // namespace shaker
