// ddsbot: the command-line front end. `ddsbot launch CONFIG` runs a graph;
// `ddsbot check CONFIG` validates it exactly as launch would, without
// starting anything; `ddsbot params` prints the reference of every key.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "bench_command.hpp"
#include "config/config_enums.hpp"
#include "config/config_loader.hpp"
#include "config/param_reference.hpp"
#include "ddsbot_common/lifecycle.hpp"
#include "ddsbot_common/run_id.hpp"
#include "design_command.hpp"
#include "graph_check.hpp"
#include "launcher.hpp"
#include "plot_command.hpp"
#include "record_command.hpp"
#include "recording_summary.hpp"
#include "sysid_command.hpp"

namespace {

using namespace ddsbot;

// Runs `body`, turning start-up errors into messages and exit codes.
template <typename Body>
int guarded(Body body) {
  try {
    return body();
  } catch (const config::ConfigErrors& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitConfigError;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitConfigError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitRuntimeError;
  }
}

void add_graph_options(CLI::App& command, launcher::GraphRequest& request) {
  command.add_option("config", request.config_path, "graph config, e.g. config/sim.yaml")
      ->required();
  command.add_option("--mode", request.mode, "override the config's mode")
      ->check(CLI::IsMember({"simulated", "hardware"}));
  command
      .add_option("--domain", request.domain_id,
                  "DDS domain id (default: DDSBOT_DOMAIN_ID, else the config's dds.domain_id)")
      ->check(CLI::Range(0, 232));
}

}  // namespace

int main(int argc, char** argv) {
  // SIGCHLD is reaped by polling; block nothing else here: the launcher's
  // ShutdownSignal takes SIGINT and SIGTERM.
  CLI::App app("ddsbot: a differential-drive robot as a graph of Fast DDS services");
  app.require_subcommand(1);

  launcher::GraphRequest launch_request;
  std::string run_id;
  CLI::App* launch_cmd = app.add_subcommand("launch", "start every service of a config");
  add_graph_options(*launch_cmd, launch_request);
  launch_cmd->add_option("-d,--duration", launch_request.duration,
                         "simulated seconds to run, then print the summary and exit "
                         "(default: run.duration_s; 0: until Ctrl-C)");
  launch_cmd->add_option("--trace-dir", launch_request.trace_dir,
                         "services write CSV traces into this folder (default: run.trace_dir)");
  CLI::Option* host_opt =
      launch_cmd->add_option("--host", launch_request.host,
                             "a graph over several machines: start only the services with this "
                             "`host:` label (needs --run-id, the same on every machine)");
  launch_cmd
      ->add_option("--only", launch_request.only,
                   "start only these services, e.g. --only plant,scenario; the rest of the "
                   "graph joins with the same --run-id (another launcher, or a service run by "
                   "hand, in a debugger say)")
      ->delimiter(',')
      ->excludes(host_opt);
  launcher::Scheduling scheduling;
  bool realtime = false;
  int rt_priority = 20;
  launch_cmd->add_flag("--rt", realtime,
                       "run the control path under SCHED_FIFO: the services with "
                       "`control_path: true`, and the clock one priority above; the rest keep "
                       "the normal scheduler (needs root, CAP_SYS_NICE or an rtprio limit; said "
                       "per service when refused)");
  launch_cmd->add_option("--rt-priority", rt_priority, "the control path's SCHED_FIFO priority")
      ->check(CLI::Range(1, 98));
  launch_cmd
      ->add_option("--cpus", scheduling.cpus,
                   "pin every service to these CPUs, e.g. --cpus 1 (the launcher stays free)")
      ->delimiter(',')
      ->check(CLI::Range(0, 1023));
  launch_cmd->add_flag("--lock-memory", scheduling.lock_memory,
                       "every service locks its memory (mlockall), so no page fault stalls a "
                       "tick; needs an unlimited memlock limit (ulimit -l)");
  launch_cmd->add_option("-o,--out", launch_request.out_dir,
                         "record the run into this folder: recording.tsv, recording.mat (MATLAB "
                         "and Octave read both), for ddsbot sysid and ddsbot plot");
  launch_cmd->add_flag("--force", launch_request.force,
                       "with --out: replace a recording already in the folder (and the files "
                       "derived from it: identified.yaml, the figures); without it such a "
                       "folder is refused");
  launch_cmd->add_flag("--lossless", launch_request.lossless,
                       "with --out: a wheel state that never reached the recorder fails the "
                       "run (in lockstep the clock waits for the recorder, so none should)");
  launch_cmd
      ->add_option("--run-id", run_id,
                   "name of this run and of its DDS partition, ddsbot-run-<id>, for outside "
                   "tools to join (default: date, time and pid)")
      ->check([](const std::string& id) { return check_run_id(id); });

  launcher::GraphRequest check_request;
  bool effective = false;
  CLI::App* check_cmd =
      app.add_subcommand("check", "validate a config as launch would, and start nothing");
  add_graph_options(*check_cmd, check_request);
  check_cmd->add_flag("--effective", effective,
                      "print the effective config: every key, defaults filled in");

  launcher::RecordRequest record_request;
  CLI::App* record_cmd = app.add_subcommand(
      "record",
      "record a run that is already going (started by `ddsbot launch`, which prints its run "
      "id) until Ctrl-C; `ddsbot launch --out DIR` records its own run");
  launcher::add_record_options(*record_cmd, record_request);

  bool markdown = false;
  CLI::App* params_cmd =
      app.add_subcommand("params", "print every config key: type, default, unit, range, meaning");
  params_cmd->add_flag("--markdown", markdown, "as the Markdown table of the README");

  launcher::SysidRequest sysid_request;
  CLI::App* sysid_cmd = launcher::add_sysid_command(app, sysid_request);
  launcher::DesignRequest design_request;
  CLI::App* design_cmd = launcher::add_design_command(app, design_request);
  launcher::PlotRequest plot_request;
  CLI::App* plot_cmd = launcher::add_plot_command(app, plot_request);
  launcher::BenchRequest bench_request;
  CLI::App* bench_cmd = launcher::add_bench_command(app, bench_request);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitConfigError;
  }
  if (*params_cmd) {
    const auto groups = config::param_reference();
    std::fputs((markdown ? config::render_reference_markdown(groups)
                         : config::render_reference_text(groups))
                   .c_str(),
               stdout);
    return 0;
  }
  if (*record_cmd) return guarded([&] { return launcher::exec_recorder(record_request); });
  if (*sysid_cmd) return guarded([&] { return launcher::run_sysid(sysid_request); });
  if (*design_cmd) return guarded([&] { return launcher::run_design(design_request); });
  if (*plot_cmd) return guarded([&] { return launcher::run_plot(plot_request); });
  if (*bench_cmd) return guarded([&] { return launcher::run_bench(bench_request); });
  if (*check_cmd) {
    return guarded([&] {
      const launcher::PreparedGraph graph = launcher::prepare_graph(check_request);
      if (effective) std::fputs(config::to_yaml(graph.config).c_str(), stdout);
      std::printf("%s: ok (%zu services in mode %s)\n", check_request.config_path.c_str(),
                  graph.services.size(), config::to_string(graph.config.mode));
      return 0;
    });
  }
  if (realtime) scheduling.fifo_priority = rt_priority;
  if (launch_request.host && run_id.empty()) {
    std::fprintf(stderr,
                 "error: --host needs --run-id: every machine's launcher must join the same "
                 "run (e.g. --run-id lab-1 on each)\n");
    return kExitConfigError;
  }
  if (!launch_request.only.empty() && run_id.empty()) {
    std::fprintf(stderr,
                 "error: --only needs --run-id: the rest of the graph must join the same run "
                 "(e.g. --run-id lab-1 here and for the other services)\n");
    return kExitConfigError;
  }
  if ((launch_request.force || launch_request.lossless) && !launch_request.out_dir) {
    std::fprintf(stderr, "error: --force and --lossless go with --out DIR\n");
    return kExitConfigError;
  }
  return guarded([&] {
    const std::string id = run_id.empty() ? new_run_id() : run_id;
    launcher::Launcher launcher(launcher::prepare_graph(launch_request), id, scheduling);
    const int code = launcher.run();
    if (launch_request.out_dir) launcher::print_recording_summary(*launch_request.out_dir, id);
    return code;
  });
}
