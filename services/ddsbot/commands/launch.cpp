#include "commands/launch.hpp"

#include "commands/export.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "ddsbot_recording_files/recording_folder.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_node/lifecycle.hpp"
#include "ddsbot_node/run_id.hpp"
#include "launch/launcher.hpp"
#include "launch/recording_summary.hpp"

namespace ddsbot::launcher {

namespace {

std::uintmax_t size_of(const std::filesystem::path& dir) {
  std::uintmax_t total = 0;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file(ec)) total += it->file_size(ec);
  }
  return total;
}

}  // namespace

void prune_recordings(const std::string& dir, double budget_mib) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  // The runs there: folders holding a recording, oldest first.
  std::vector<std::pair<fs::file_time_type, fs::path>> runs;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_directory(ec) && fs::exists(entry.path() / recording::kMcapFile, ec)) {
      runs.emplace_back(fs::last_write_time(entry.path() / recording::kMcapFile, ec), entry.path());
    }
  }
  std::sort(runs.begin(), runs.end());
  std::uintmax_t total = size_of(dir);
  const auto budget = static_cast<std::uintmax_t>(budget_mib * 1024.0 * 1024.0);
  for (const auto& [when, path] : runs) {
    if (total <= budget) break;
    const std::uintmax_t size = size_of(path);
    fs::remove_all(path, ec);
    if (ec) continue;
    total -= std::min(total, size);
    std::printf("[launch] run.record: removed %s (%.1f MiB), the oldest, past the budget of %g MiB\n",
                path.c_str(), static_cast<double>(size) / (1024.0 * 1024.0), budget_mib);
  }
}

namespace {

// Whole or not at all: written to FILE.tmp, then renamed.
void write_json_file(const std::string& path, const nlohmann::json& report) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << report.dump(2) << "\n";
    if (!out.flush()) throw std::runtime_error("--summary-json: cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

void add_graph_options(CLI::App& command, GraphRequest& request) {
  command.add_option("config", request.config_path, "graph config, e.g. config/sim.yaml")
      ->required();
  command.add_option("--mode", request.mode, "override the config's mode")
      ->check(CLI::IsMember(config::enum_names<config::Mode>()));
  command
      .add_option("--domain", request.domain_id,
                  "DDS domain id (default: DDSBOT_DOMAIN_ID, else the config's dds.domain_id)")
      ->check(CLI::Range(0, config::kMaxDomainId));
}

CLI::App* add_launch_command(CLI::App& app, LaunchRequest& request) {
  CLI::App* launch = app.add_subcommand("launch", "start every service of a config");
  GraphRequest& graph = request.graph;
  add_graph_options(*launch, graph);
  launch->add_option("-d,--duration", graph.duration,
                     "simulated seconds to run, then print the summary and exit "
                     "(default: run.duration_s; 0: until Ctrl-C)");
  launch->add_option("--trace-dir", graph.trace_dir,
                     "services write CSV traces into this folder (default: run.trace_dir)");
  CLI::Option* host =
      launch->add_option("--host", graph.host,
                         "a graph over several machines: start only the services with this "
                         "`host:` label (needs --run-id, the same on every machine)");
  launch
      ->add_option("--only", graph.only,
                   "start only these services, e.g. --only plant,scenario; the rest of the "
                   "graph joins with the same --run-id (another launcher, or a service run by "
                   "hand, in a debugger say)")
      ->delimiter(',')
      ->excludes(host);
  launch->add_flag("--rt", request.realtime,
                   "run the control path under SCHED_FIFO: the services with "
                   "`control_path: true`, and the clock one priority above; the rest keep "
                   "the normal scheduler (needs root, CAP_SYS_NICE or an rtprio limit; said "
                   "per service when refused)");
  launch->add_option("--rt-priority", request.rt_priority, "the control path's SCHED_FIFO priority")
      ->check(CLI::Range(1, 98));
  launch
      ->add_option("--cpus", request.scheduling.cpus,
                   "pin every service to these CPUs, e.g. --cpus 1 (the launcher stays free)")
      ->delimiter(',')
      ->check(CLI::Range(0, 1023));
  launch->add_flag("--lock-memory", request.scheduling.lock_memory,
                   "every service locks its memory (mlockall), so no page fault stalls a "
                   "tick; needs an unlimited memlock limit (ulimit -l)");
  launch->add_option("-o,--out", graph.out_dir,
                     "record the run into this folder: every topic into recording.mcap as "
                     "it goes, and at the end recording.tsv and recording.mat (MATLAB and "
                     "Octave read both) derived from it, for ddsbot sysid and ddsbot plot");
  launch->add_option("--set", graph.changes,
                     "change a live-tunable key at a run time, KEY=VALUE@T (message time, s), "
                     "e.g. controller.kp_v_s_per_rad=4@10; in lockstep the same changes give "
                     "the same traces every run (`ddsbot set` changes a run that is going)");
  launch->add_flag("--live", graph.live,
                   "watch it live: add ddsbot-foxglove-bridge, every topic to Foxglove at "
                   "ws://127.0.0.1:8765 and the live page at http://127.0.0.1:8765/ "
                   "(bridge.address, bridge.port)");
  launch->add_flag("--allow-drive", graph.allow_drive,
                   "--live, and clients may drive the robot (bridge.allow_drive: true): "
                   "Foxglove's teleop panel, the live page's keys");
  launch->add_flag("--ros2", graph.ros2,
                   "speak ROS 2 too: add ddsbot-ros2, the robot's odom, tf, joint_states "
                   "and diagnostics on ROS 2's topics, driven by its cmd_vel "
                   "(ros2.domain_id, ros2.namespace; docs/ros2.md)");
  launch->add_flag("--force", graph.force,
                   "with --out: replace a recording already in the folder (and the files "
                   "derived from it: identified.yaml, the figures); without it such a "
                   "folder is refused");
  launch->add_flag("--lossless", graph.lossless,
                   "with --out: a wheel state that never reached the recorder fails the "
                   "run (in lockstep the clock waits for the recorder, so none should)");
  launch->add_option("--summary-json", request.summary_json,
                     "also write the summary as JSON to this file (segment means, pose errors, "
                     "speed, restarts, link health, memory, the recording's counts, the verdict "
                     "and why), for scripts and CI; schema in docs/running.md");
  launch
      ->add_option("--run-id", request.run_id,
                   "name of this run and of its DDS partition, ddsbot-run-<id>, for outside "
                   "tools to join (default: date, time and pid)")
      ->check([](const std::string& id) { return check_run_id(id); });
  return launch;
}

int run_launch(LaunchRequest request) {
  if (request.realtime) request.scheduling.fifo_priority = request.rt_priority;
  const GraphRequest& graph = request.graph;
  if (graph.host && request.run_id.empty()) {
    std::fprintf(stderr,
                 "error: --host needs --run-id: every machine's launcher must join the same "
                 "run (e.g. --run-id lab-1 on each)\n");
    return kExitConfigError;
  }
  if (!graph.only.empty() && request.run_id.empty()) {
    std::fprintf(stderr,
                 "error: --only needs --run-id: the rest of the graph must join the same run "
                 "(e.g. --run-id lab-1 here and for the other services)\n");
    return kExitConfigError;
  }
  if ((graph.force || graph.lossless) && !graph.out_dir) {
    std::fprintf(stderr, "error: --force and --lossless go with --out DIR\n");
    return kExitConfigError;
  }
  const std::string id = request.run_id.empty() ? new_run_id() : request.run_id;
  PreparedGraph prepared = prepare_graph(graph);
  const config::RunSection& run = prepared.config.run;
  if (!graph.out_dir && !run.record.empty()) {
    // run.record: every run kept, the oldest removed past the budget.
    prune_recordings(run.record, run.record_budget_mib);
    request.graph.out_dir = (std::filesystem::path(run.record) / id).string();
    std::printf("[launch] recording into %s (run.record, a budget of %g MiB)\n",
                request.graph.out_dir->c_str(), run.record_budget_mib);
    prepared = prepare_graph(graph);
  }
  Launcher launcher(std::move(prepared), id, request.scheduling);
  const int code = launcher.run();
  if (graph.out_dir) {
    export_after_run(*graph.out_dir);
    print_recording_summary(*graph.out_dir, id);
  }
  if (!request.summary_json.empty()) {
    nlohmann::json report = launcher.report();
    report["recording"] = graph.out_dir ? recording_json(*graph.out_dir, id) : nullptr;
    write_json_file(request.summary_json, report);
  }
  return code;
}

}  // namespace ddsbot::launcher
