// What the launcher does when a service exits on its own: pure bookkeeping,
// so that it can be tested without processes.
#pragma once

#include <cmath>
#include <string>

#include "ddsbot_config/config.hpp"

namespace ddsbot::launcher {

// A service's exit codes: 0 when it finished its run, 2 for a bad
// configuration, 3 for a failure at run time, 128+N when it stopped on
// signal N. (The launcher's SIGTERM is the only signal it expects.)
inline constexpr int kExitBadConfig = 2;

struct ExitInfo {
  bool signaled = false;
  int code = 0;  // exit code, or the signal number when signaled
  std::string describe() const;
  bool failed() const { return signaled || code != 0; }
  // It stopped cleanly on this signal, as a service does on SIGINT or SIGTERM.
  bool stopped_by(int signal_number) const { return !signaled && code == 128 + signal_number; }
};

struct RestartDecision {
  bool restart = false;
  double delay_s = 0.0;  // wait this long before starting it again
  std::string reason;    // why not, when restart is false
};

class RestartTracker {
 public:
  explicit RestartTracker(const config::ServiceSpec& spec) : spec_(spec) {}

  // Call once per unexpected exit. Backoff doubles each time: b, 2b, 4b, ...
  RestartDecision on_exit(const ExitInfo& exit) {
    RestartDecision decision;
    if (!exit.failed()) {
      decision.reason = "exited on its own";
      return decision;
    }
    if (!exit.signaled && exit.code == kExitBadConfig) {
      decision.reason = "bad configuration: it would fail the same way again";
      return decision;
    }
    if (spec_.restart == config::RestartPolicy::never) {
      decision.reason = "restart policy is 'never'";
      return decision;
    }
    if (restarts_ >= spec_.max_restarts) {
      decision.reason = "gave up after " + std::to_string(restarts_) + " restarts";
      return decision;
    }
    decision.restart = true;
    decision.delay_s = spec_.backoff_s * std::ldexp(1.0, restarts_);
    ++restarts_;
    return decision;
  }
  int restarts() const { return restarts_; }

 private:
  config::ServiceSpec spec_;
  int restarts_ = 0;
};

}  // namespace ddsbot::launcher
