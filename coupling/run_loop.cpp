// The run loop's signal handling (coupling/run_loop.hpp): the first SIGINT/SIGTERM is recorded
// (the solvers poll it and the run checkpoints); a second one exits at once, removing the
// temporary and lock files it can.
#include "coupling/run_loop.hpp"

#include <unistd.h>

#include <csignal>

#include "core/interrupt.hpp"

namespace shaker {

namespace {
extern "C" void on_signal(int sig) {
  if (g_interrupt_signal.exchange(sig) != 0) {
    remove_registered_files();
    ::_exit(128 + sig);
  }
}
}  // namespace

SignalGuard::SignalGuard() {
  g_interrupt_signal.store(0);
  int_ = std::signal(SIGINT, on_signal);
  term_ = std::signal(SIGTERM, on_signal);
}

SignalGuard::~SignalGuard() {
  std::signal(SIGINT, int_);
  std::signal(SIGTERM, term_);
}

int pending_signal() { return g_interrupt_signal.load(); }

}  // namespace shaker
