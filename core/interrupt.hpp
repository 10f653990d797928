// Interrupt requests (SIGINT/SIGTERM, set by the driver's signal handler) polled by every solver's
// inner loop, and the files a second signal removes before the process exits at once.
#pragma once
#include <atomic>
#include <exception>
#include <string>

namespace shaker {

// The signal recorded so far, or 0. A relaxed load: cheap enough for an event loop's poll.
inline std::atomic<int> g_interrupt_signal{0};
inline bool interrupt_requested() { return g_interrupt_signal.load(std::memory_order_relaxed) != 0; }

// Thrown out of an advance when an interrupt is requested; the driver then checkpoints the last
// stop's state.
struct Interrupted : std::exception {
  const char* what() const noexcept override { return "interrupted"; }
};
inline void throw_if_interrupted() {
  if (interrupt_requested()) throw Interrupted();
}

// Files removed by remove_registered_files() (a temporary being written, a lock file). At most a
// few at once; registration beyond that is ignored (the normal paths still remove them).
void register_file(const std::string& path);
void unregister_file(const std::string& path);
// Async-signal-safe: unlinks every registered file (for a second signal's immediate exit).
void remove_registered_files() noexcept;

}  // namespace shaker
