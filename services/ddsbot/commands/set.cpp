#include "commands/set.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/effective_config.hpp"
#include "ddsbot_config/live_tunable.hpp"
#include "ddsbot_core/stamp.hpp"
#include "ddsbot_dds/network.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_node/exit_codes.hpp"
#include "ddsbot_node/graph_network.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "ddsbot_node/run_id.hpp"
#include "ddsbot_node/topics.hpp"
#include "msg/ParameterPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::launcher {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(20);

int wheel_controllers(const config::Config& config) {
  int n = 0;
  for (const config::ServiceSpec& s : config.services) {
    if (config::runs_in_mode(s, config.mode) && s.executable == "ddsbot-wheel-controller") ++n;
  }
  return n;
}

}  // namespace

CLI::App* add_set_command(CLI::App& app, SetRequest& request) {
  CLI::App& command = *app.add_subcommand(
      "set", "change live-tunable keys (gains, setpoint timeout, limits) in a running graph");
  command.add_option("config", request.config_path, "the run's graph config")->required();
  command.add_option("pairs", request.pairs, "KEY VALUE [KEY VALUE ...], e.g. controller.kp_v_s_per_rad 3.0")
      ->required();
  command
      .add_option("--run-id", request.run_id, "the run to change: the id `ddsbot launch` printed first")
      ->required()
      ->check([](const std::string& id) { return check_run_id(id); });
  command.add_option("--at-s", request.at_s,
                     "the run time (message time, s) it applies from; in lockstep the same "
                     "changes at the same times give the same traces. Default: a moment after "
                     "the newest tick")
      ->check(CLI::Range(0.0, 1e7));
  command.add_option("--domain", request.domain_id, "DDS domain id, as given to launch")
      ->check(CLI::Range(0, config::kMaxDomainId));
  command.add_option("--timeout", request.timeout_s, "seconds to wait for the run's controllers")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  command.footer("The live-tunable keys: " + [] {
    std::string list;
    for (const std::string& k : config::live_tunable_keys()) list += (list.empty() ? "" : ", ") + k;
    return list;
  }());
  return &command;
}

int run_set(const SetRequest& request) {
  if (request.pairs.size() % 2 != 0) {
    std::fprintf(stderr, "error: expected KEY VALUE pairs, got %zu words\n", request.pairs.size());
    return kExitConfigError;
  }
  std::vector<std::pair<std::string, double>> changes;
  for (std::size_t i = 0; i < request.pairs.size(); i += 2) {
    double value = 0;
    const std::string problem = config::check_live_value(request.pairs[i], request.pairs[i + 1], value);
    if (!problem.empty()) {
      std::fprintf(stderr, "error: %s\n", problem.c_str());
      return kExitConfigError;
    }
    changes.emplace_back(request.pairs[i], value);
  }
  const config::Config config = config::load_effective_config(
      request.config_path, std::nullopt,
      request.domain_id ? request.domain_id : config::domain_id_from_environment());
  dds::Participant participant(config.dds.domain_id, kSetIdentity, partition_of(request.run_id),
                               false, graph_network(config, kSetIdentity));
  auto writer = participant.make_writer<msg::ParameterChangePubSubType>(topics::kParameterChange,
                                                                      dds::Channel::stream);
  auto state = participant.make_reader<msg::WheelStatePubSubType>(
      topics::wheel_state(core::Side::left), dds::Channel::latest);
  const int expected = wheel_controllers(config);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(request.timeout_s));
  std::int64_t newest_ns = -1;
  // Its readers (every controller), and without --at-s the run's time.
  while (writer.matched_readers() < expected || (!request.at_s && newest_ns < 0)) {
    msg::WheelState s;
    while (state.take(s)) newest_ns = std::max(newest_ns, s.header().stamp_ns());
    if (Clock::now() > deadline) {
      std::fprintf(stderr,
                   "error: run %s: %d of its %d wheel controllers found%s within %.1f s (is it "
                   "running, on this domain?)\n",
                   request.run_id.c_str(), writer.matched_readers(), expected,
                   !request.at_s && newest_ns < 0 ? ", no wheel state" : "", request.timeout_s);
      return 1;
    }
    std::this_thread::sleep_for(kPoll);
  }
  const std::int64_t from_ns =
      request.at_s ? core::to_ns(*request.at_s)
                   : newest_ns + core::to_ns(config::live_change_lead_s(config.lockstep()));
  std::uint64_t seq = 0;
  for (const auto& [key, value] : changes) {
    msg::ParameterChange change;
    change.header().seq(seq++);
    change.header().stamp_ns(from_ns);
    change.key(key);
    change.value(value);
    change.source("ddsbot set");
    writer.write(change);
  }
  if (!writer.wait_for_acknowledgments(std::chrono::milliseconds(5000))) {
    std::fprintf(stderr, "warning: not every reader acknowledged the change\n");
  }
  for (const auto& [key, value] : changes) {
    std::printf("%s = %g from t=%.3f s (run %s, %d readers)\n", key.c_str(), value,
                core::to_s(from_ns), request.run_id.c_str(), writer.matched_readers());
  }
  return 0;
}

}  // namespace ddsbot::launcher
