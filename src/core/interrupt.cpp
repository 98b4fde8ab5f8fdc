// SIGINT and SIGTERM taken by a thread of their own (see interrupt.h).
#include "core/interrupt.h"

#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <string>
#include <thread>

namespace gamecomic {
namespace {

std::atomic<int> stopSignal{0};

}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error(std::string("stopped by ") + (signal == SIGINT ? "SIGINT" : "SIGTERM")),
      signal_(signal) {}

void stopCleanlyOnSignals() {
  sigset_t stops;
  sigemptyset(&stops);
  sigaddset(&stops, SIGINT);
  sigaddset(&stops, SIGTERM);
  if (pthread_sigmask(SIG_BLOCK, &stops, nullptr) != 0) return;
  std::thread([stops] {
    int signal = 0;
    if (sigwait(&stops, &signal) != 0) return;
    stopSignal = signal;
    // A run that writes nothing more, or is sent a second signal, is ended as the signal would
    // have ended it.
    const timespec grace{kStopGraceSeconds, 0};
    sigtimedwait(&stops, nullptr, &grace);
    _exit(128 + signal);
  }).detach();
}

void throwIfInterrupted() {
  if (const int signal = stopSignal.load()) throw Interrupted(signal);
}

}  // namespace gamecomic
