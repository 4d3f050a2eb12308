// ddsbot-ros2-probe: an outside ROS 2 client that checks, on the wire, what
// the ddsbot-ros2 service publishes. It shares no code or type definition
// with the product: its types come from ros2_interfaces.idl, written from
// the ROS 2 .msg files. See README.md.

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "probe_options.hpp"
#include "probe_session.hpp"

namespace {

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void request_stop(int /*signal*/) { stop_requested.store(true); }

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

constexpr int exit_ok = 0;
constexpr int exit_failure = 1;
constexpr int exit_bad_arguments = 2;

}  // namespace

int main(int argc, char** argv) {
  const ros2_probe::ParseResult parsed = ros2_probe::parse_options(argc, argv);
  if (parsed.outcome == ros2_probe::ParseOutcome::help) {
    std::fputs(ros2_probe::usage_text().c_str(), stdout);
    return exit_ok;
  }
  if (parsed.outcome == ros2_probe::ParseOutcome::bad_arguments) {
    std::fprintf(stderr, "ddsbot-ros2-probe: %s\n%s", parsed.error.c_str(),
                 ros2_probe::usage_text().c_str());
    return exit_bad_arguments;
  }
  install_stop_handlers();
  std::error_code error;
  std::filesystem::create_directories(parsed.options.out_dir, error);
  if (error) {
    std::fprintf(stderr, "ddsbot-ros2-probe: cannot create %s: %s\n",
                 parsed.options.out_dir.c_str(), error.message().c_str());
    return exit_failure;
  }
  ros2_probe::ProbeSession session(parsed.options);
  if (!session.start()) {
    return exit_failure;
  }
  session.run_until(stop_requested);
  session.finish();
  return exit_ok;
}
