#include "stop_signal.h"

#include <atomic>

namespace vigil::cli {
namespace {

// Written by the handler: lock-free atomics are async-signal-safe.
std::atomic<int> received_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

void OnSignal(int signal) { received_signal.store(signal); }

}  // namespace

StopOnSignal::StopOnSignal() {
  received_signal.store(0);
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  // One-shot: the handler resets to the default, so a second signal ends
  // the process if the solver does not come back soon.
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopOnSignal::~StopOnSignal() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

bool StopOnSignal::requested() const { return received_signal.load() != 0; }
int StopOnSignal::signal() const { return received_signal.load(); }

}  // namespace vigil::cli
