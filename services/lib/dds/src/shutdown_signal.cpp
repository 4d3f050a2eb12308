#include "ddsbot_dds/shutdown_signal.hpp"

#include <pthread.h>
#include <signal.h>

namespace ddsbot::dds {

namespace {
// SIGUSR2 only wakes the watcher when we shut down on our own.
sigset_t handled_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR2);
  return set;
}
}  // namespace

ShutdownSignal::ShutdownSignal() {
  sigset_t set = handled_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  watcher_ = std::thread([this] {
    sigset_t wait_set = handled_signals();
    int number = 0;
    sigwait(&wait_set, &number);
    if (number != SIGUSR2) signal_.store(number);
    request();
  });
}

ShutdownSignal::~ShutdownSignal() {
  pthread_kill(watcher_.native_handle(), SIGUSR2);
  watcher_.join();
}

void ShutdownSignal::request() {
  requested_.store(true);
  guard_.set_trigger_value(true);
}

}  // namespace ddsbot::dds
