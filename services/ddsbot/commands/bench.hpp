// `ddsbot bench`: the speed figures of this machine from one command, as a
// table and as one JSON line, so that runs can be compared:
//   - the raw Fast DDS round trip between two processes (ddsbot-pingpong),
//     with the graph's own QoS, transport and types;
//   - the default graph in lockstep: its tick time, simulated seconds per
//     wall second (launch included) and the tick's cost in round trips;
//   - the default graph in real time at 10 ms and at 1 ms: the state ->
//     command round trip and the cyclic clock's overruns and skipped ticks;
//   - resident memory per process and the time until the graph is matched.
// Each figure comes from a real `ddsbot launch`, never from a timed test.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ddsbot::launcher {

struct BenchRequest {
  double lockstep_s = 60.0;  // simulated seconds of the lockstep run
  double realtime_s = 10.0;  // wall seconds of the 10 ms realtime run
  // The 1 kHz comparison: this many wall seconds of the graph and as many of
  // the bare timer, interleaved in slices of kKilohertzSlice_s.
  double kilohertz_s = 60.0;
  int samples = 5000;        // ping-pong round trips
  int domain_id = 230;       // the runs use this domain and the two below it
  bool json_only = false;
  bool realtime_options = false;  // --rt: the realtime runs with launch's --rt
  // --transport: every run with this dds.transport; add_bench_command sets
  // dds.transport's declared default.
  std::string transport;
};

CLI::App* add_bench_command(CLI::App& app, BenchRequest& request);
int run_bench(const BenchRequest& request);

}  // namespace ddsbot::launcher
