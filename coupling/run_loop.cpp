// The run loop's signal handling (coupling/run_loop.hpp): an interrupted run writes a checkpoint.
#include "coupling/run_loop.hpp"

#include <atomic>
#include <csignal>

namespace shaker {

namespace {
std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }
}  // namespace

SignalGuard::SignalGuard() : int_(std::signal(SIGINT, on_signal)), term_(std::signal(SIGTERM, on_signal)) {}

SignalGuard::~SignalGuard() {
  std::signal(SIGINT, int_);
  std::signal(SIGTERM, term_);
}

int pending_signal() { return g_signal.load(); }

}  // namespace shaker
