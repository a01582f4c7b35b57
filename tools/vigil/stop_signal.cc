#include "stop_signal.h"

#include <atomic>

namespace vigil::cli {
namespace {

// Written by the handler: lock-free atomics are async-signal-safe.
std::atomic<int> received_signal{0};
std::atomic<bool> stop_requested{false};
static_assert(std::atomic<int>::is_always_lock_free);
static_assert(std::atomic<bool>::is_always_lock_free);

void OnSignal(int signal) {
  received_signal.store(signal);
  stop_requested.store(true);
}

}  // namespace

StopOnSignal::StopOnSignal() {
  received_signal.store(0);
  stop_requested.store(false);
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
const std::atomic<bool>* StopOnSignal::flag() const { return &stop_requested; }

}  // namespace vigil::cli
