// Stopping on SIGINT and SIGTERM with what the run made cleaned up: the signal is taken by a
// thread of its own, and the run stops at its next file begun or committed (AtomicFile), unwinding
// as an error does, so temporary files, locks and folders being made are removed on the way out. A
// run that writes nothing for kStopGraceSeconds after the signal, or gets a second one, ends
// there and then.
//
//   int main() { gamecomic::stopCleanlyOnSignals(); ... catch (const Interrupted& stop) ... }
#pragma once

#include <stdexcept>

namespace gamecomic {

inline constexpr int kStopGraceSeconds = 5;

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// REQUIRES: called once, before any other thread starts (they inherit the blocked signals).
// The process's one piece of global state: signals are the process's.
void stopCleanlyOnSignals();

// Throws Interrupted when a signal asked the run to stop.
void throwIfInterrupted();

}  // namespace gamecomic
