// ddsbot: the command-line front end. Each subcommand is a file of
// commands/; this only dispatches, and turns start-up errors into messages
// and exit codes.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <exception>

#include "commands/bench.hpp"
#include "commands/check.hpp"
#include "commands/design.hpp"
#include "commands/export.hpp"
#include "commands/graph.hpp"
#include "commands/launch.hpp"
#include "commands/params.hpp"
#include "commands/plot.hpp"
#include "commands/record.hpp"
#include "commands/set.hpp"
#include "commands/keys.hpp"
#include "commands/teleop.hpp"
#include "commands/replay.hpp"
#include "commands/sweep.hpp"
#include "commands/sysid.hpp"
#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_dds/process_exit.hpp"
#include "ddsbot_node/exit_codes.hpp"

namespace {

using namespace ddsbot;

// Runs `body`, turning start-up errors into messages and exit codes.
template <typename Body>
int guarded(Body body) {
  try {
    return body();
  } catch (...) {
    return exit_code_of_current_exception();
  }
}

}  // namespace

static int dispatch(int argc, char** argv) {
  // SIGCHLD is reaped by polling; block nothing else here: the launcher's
  // ShutdownSignal takes SIGINT and SIGTERM.
  // A file-size limit (ulimit -f) makes a write fail, said as such, rather
  // than kill the launcher while it derives a recording's tables.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app("ddsbot: a differential-drive robot as a graph of Fast DDS services");
  app.require_subcommand(1);
  launcher::LaunchRequest launch;
  CLI::App* launch_cmd = launcher::add_launch_command(app, launch);
  launcher::CheckRequest check;
  CLI::App* check_cmd = launcher::add_check_command(app, check);
  launcher::GraphCommandRequest graph;
  CLI::App* graph_cmd = launcher::add_graph_command(app, graph);
  launcher::RecordRequest record;
  CLI::App* record_cmd = launcher::add_record_command(app, record);
  launcher::ParamsRequest params;
  CLI::App* params_cmd = launcher::add_params_command(app, params);
  launcher::SysidRequest sysid;
  CLI::App* sysid_cmd = launcher::add_sysid_command(app, sysid);
  launcher::DesignRequest design;
  CLI::App* design_cmd = launcher::add_design_command(app, design);
  launcher::PlotRequest plot;
  CLI::App* plot_cmd = launcher::add_plot_command(app, plot);
  launcher::BenchRequest bench;
  CLI::App* bench_cmd = launcher::add_bench_command(app, bench);
  launcher::ExportRequest export_request;
  CLI::App* export_cmd = launcher::add_export_command(app, export_request);
  launcher::RecoverRequest recover;
  CLI::App* recover_cmd = launcher::add_recover_command(app, recover);
  launcher::ReplayRequest replay;
  CLI::App* replay_cmd = launcher::add_replay_command(app, replay);
  launcher::SetRequest set;
  CLI::App* set_cmd = launcher::add_set_command(app, set);
  launcher::KeysRequest keys;
  const launcher::KeysCommands keys_cmd = launcher::add_keys_command(app, keys);
  launcher::SweepRequest sweep;
  CLI::App* sweep_cmd = launcher::add_sweep_command(app, sweep);
  launcher::TeleopRequest teleop;
  CLI::App* teleop_cmd = launcher::add_teleop_command(app, teleop);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitConfigError;
  }
  if (*launch_cmd) return guarded([&] { return launcher::run_launch(launch); });
  if (*check_cmd) return guarded([&] { return launcher::run_check(check); });
  if (*graph_cmd) return guarded([&] { return launcher::run_graph(graph); });
  if (*record_cmd) return guarded([&] { return launcher::run_record(record); });
  if (*params_cmd) return guarded([&] { return launcher::run_params(params); });
  if (*sysid_cmd) return guarded([&] { return launcher::run_sysid(sysid); });
  if (*design_cmd) return guarded([&] { return launcher::run_design(design); });
  if (*plot_cmd) return guarded([&] { return launcher::run_plot(plot); });
  if (*bench_cmd) return guarded([&] { return launcher::run_bench(bench); });
  if (*export_cmd) return guarded([&] { return launcher::run_export(export_request); });
  if (*recover_cmd) return guarded([&] { return launcher::run_recover(recover); });
  if (*replay_cmd) return guarded([&] { return launcher::run_replay(replay); });
  if (*sweep_cmd) return guarded([&] { return launcher::run_sweep(sweep); });
  if (*set_cmd) return guarded([&] { return launcher::run_set(set); });
  if (*keys_cmd.init) return guarded([&] { return launcher::run_keys_init(keys); });
  if (*keys_cmd.add) return guarded([&] { return launcher::run_keys_add(keys); });
  if (*teleop_cmd) {
    teleop.passed_on = teleop_cmd->remaining();
    return guarded([&] { return launcher::run_teleop(teleop); });
  }
  return kExitConfigError;
}

// Every command's participants are gone when dispatch returns.
int main(int argc, char** argv) { ddsbot::dds::end_process(dispatch(argc, argv)); }
