#include "commands/bench.hpp"
#include "commands/shipped_config.hpp"

#include <pthread.h>
#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "launch/child_process.hpp"
#include "ddsbot_node/lifecycle.hpp"
#include "ddsbot_core/cyclic_clock.hpp"
#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/tables.hpp"

namespace ddsbot::launcher {

namespace fs = std::filesystem;

namespace {

const char* const kHelp = R"(Each figure, and where it comes from:
  pingpong_p50_us, pingpong_p99_us   one WheelState there and back between two processes
      (ddsbot-pingpong), with the control path's QoS (a reliable writer, a best-effort
      reader) and the runs' transport (--transport): the bound
      of a tick
  pingpong_reliable_p50_us, _p99_us  the same with a reliable reader: what a reliable
      control path would cost
  lockstep_tick_p50_us, _p99_us      wall time from one tick's wheel states to the next's,
      measured by the plant over the default graph (config/sim.yaml) in lockstep
  lockstep_round_trips               lockstep_tick_p50 / pingpong_p50: a tick's cost in
      DDS round trips (the plant waits for one answer per tick; the rest is overhead)
  lockstep_reliable_round_trips      lockstep_tick_p50 / pingpong_reliable_p50
  lockstep_speed                     simulated s per wall s of that run, launch included
  lockstep_recorded_speed            the same run with the recorder (launch --out), right after
  recorder_cost                      1 - lockstep_recorded_speed / lockstep_speed
  lockstep_recorded_tick_p50_us      that run's lockstep tick p50: the recorder's cost once
      running, without the run's start and end
  matched_ms                         launch until the first tick was stepped
  rt10_*                             realtime plant at 10 ms: the state -> command round
      trip p50, p99, max (us), the cyclic clock's overruns and skipped ticks (with --rt:
      launched with --rt)
  rt1_*, timer_1ms_*, rt1_skip_ratio  the 1 kHz comparison, interleaved: slices of 10 s
      of the graph at 1 ms (rt1_: as rt10_; p50 the slices' median, p99 and max the
      worst slice's) and of the platform's own floor, one thread of this process sleeping
      to absolute 1 ms deadlines (SCHED_FIFO where permitted) as the plant's clock does,
      with no DDS and no graph (timer_1ms_: its wake-up latency p99 and max in us, its
      overruns and skipped ticks), alternating until each has had --kilohertz-s; the
      ratio of their skipped ticks (null when the timer skipped none). A machine that
      misses in the timer misses at 1 kHz whatever the graph does (a virtual machine's
      vCPU can be descheduled for milliseconds); interleaving puts both under the same
      weather
  rss_mib                            each process's resident memory at the run's end
  transport                          the dds.transport of every run: automatic (Fast DDS's
      shared memory between the processes of this host, UDP for discovery), udp, or shm
      (shared memory only))";

struct Run {
  int exit_code = -1;
  std::vector<std::string> lines;
};

// One `ddsbot launch` of `config`, its output kept.
Run launch(const std::string& config, int domain_id, double duration_s,
           const std::vector<std::string>& options = {}) {
  const std::optional<std::string> self = find_executable("ddsbot");
  if (!self) throw std::runtime_error("ddsbot not found next to itself");
  std::vector<std::string> args{"launch", config, "--domain", std::to_string(domain_id),
                                "--duration", std::to_string(duration_s)};
  args.insert(args.end(), options.begin(), options.end());
  // Each run ends by itself (its duration, or the ping-pong's samples);
  // Ctrl-C ends the bench and, through the launcher, the run.
  FinishedProgram finished = run_to_end(*self, args, std::chrono::hours(24));
  return Run{finished.exit.code, std::move(finished.lines)};
}

// The first match of `pattern` in the run's lines: its captures as numbers.
std::optional<std::vector<double>> find(const Run& run, const std::string& pattern) {
  const std::regex re(pattern);
  for (const std::string& line : run.lines) {
    std::smatch m;
    if (!std::regex_search(line, m, re)) continue;
    std::vector<double> values;
    for (std::size_t i = 1; i < m.size(); ++i) values.push_back(std::stod(m[i]));
    return values;
  }
  return std::nullopt;
}

std::vector<double> need(const Run& run, const std::string& pattern, const char* what) {
  auto values = find(run, pattern);
  if (!values) {
    std::string tail;
    for (std::size_t i = run.lines.size() > 5 ? run.lines.size() - 5 : 0; i < run.lines.size();
         ++i) {
      tail += "\n  " + run.lines[i];
    }
    throw std::runtime_error(std::string("bench: no ") + what + " in the run's output:" + tail);
  }
  return *values;
}

std::map<std::string, double> memory_table(const Run& run) {
  std::map<std::string, double> rss;
  const std::regex row(R"(^(\S+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)$)");
  bool in_table = false;
  for (const std::string& line : run.lines) {
    if (line.rfind("memory", 0) == 0) {
      in_table = true;
      continue;
    }
    std::smatch m;
    if (in_table && std::regex_match(line, m, row)) {
      rss[m[1]] = std::stod(m[3]);
    } else if (in_table) {
      in_table = false;
    }
  }
  return rss;
}

// The shipped config folder, where sim.yaml and robot.yaml are.
fs::path config_dir() { return shipped_config_dir(); }

std::string write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

struct Realtime {
  double p50_us, p99_us, max_us, overruns, skipped;
};

// The runs' dds section: --transport's.
std::string transport_section(const std::string& transport) {
  return "dds: { transport: " + transport + " }\n";
}

// config/sim.yaml with --transport's dds.transport, in `work`, its robot and
// services files named where they are (yaml-cpp, as the config loader reads it).
std::string lockstep_graph(const fs::path& work, const fs::path& config,
                           const std::string& transport) {
  YAML::Node graph = YAML::LoadFile((config / "sim.yaml").string());
  for (const char* key : {"robot", "services"}) {
    if (graph[key].IsScalar()) graph[key] = (config / graph[key].as<std::string>()).string();
  }
  graph["dds"]["transport"] = transport;
  YAML::Emitter out;
  out << graph;
  return write(work / "sim.yaml", std::string(out.c_str()) + "\n");
}

Realtime realtime_run(const fs::path& work, const fs::path& config, double period_s,
                      double duration_s, int domain_id, const std::vector<std::string>& options,
                      const std::string& transport) {
  const std::string tag = std::to_string(static_cast<int>(period_s * 1e3 + 0.5)) + "ms";
  // The robot with this period; the default graph with a realtime plant.
  std::ifstream robot_in(config / "robot.yaml");
  std::ostringstream robot_text;
  robot_text << robot_in.rdbuf();
  std::string robot = robot_text.str();
  robot = std::regex_replace(robot, std::regex(R"(sample_period_s: [0-9.eE+-]+)"),
                             "sample_period_s: " + std::to_string(period_s));
  const std::string robot_path = write(work / ("robot_" + tag + ".yaml"), robot);
  const std::string graph =
      write(work / ("realtime_" + tag + ".yaml"),
            "robot: " + robot_path + "\nplant: { clock: realtime }\nscenario:\n  segments:\n" +
                "    - { type: step, duration_s: 1.0e6, velocity_rad_s: 1.0 }\n" +
                "services: " + (config / "services.yaml").string() + "\n" +
                transport_section(transport));
  const Run run = launch(graph, domain_id, duration_s, options);
  if (run.exit_code != 0) throw std::runtime_error("bench: the realtime run at " + tag + " failed");
  const auto rt = need(run, R"(round trip: n=\d+ median (\d+) us, p99 (\d+) us, max (\d+) us)",
                       "state -> command round trip");
  const auto clock = need(run, R"((\d+) overruns, (\d+) ticks skipped)", "realtime clock line");
  return Realtime{rt[0], rt[1], rt[2], clock[0], clock[1]};
}

struct TimerProbe {
  double p99_us = 0, max_us = 0, overruns = 0, skipped = 0;
  bool fifo = false;
};

constexpr double kKilohertzSlice_s = 10.0;

// The plant's cyclic clock alone, in a thread of its own.
TimerProbe timer_probe(double duration_s) {
  TimerProbe probe;
  std::thread thread([&] {
    sched_param param{};
    param.sched_priority = 20;
    probe.fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
    const auto now_ns = [] {
      timespec t{};
      clock_gettime(CLOCK_MONOTONIC, &t);
      return std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec;
    };
    core::CyclicClock clock(1'000'000);
    const std::int64_t start_ns = now_ns();
    clock.start(start_ns);
    const auto end_ns = start_ns + static_cast<std::int64_t>(duration_s * 1e9);
    while (clock.deadline_ns() < end_ns) {
      const timespec until{static_cast<time_t>(clock.deadline_ns() / 1'000'000'000),
                           static_cast<long>(clock.deadline_ns() % 1'000'000'000)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr);
      clock.tick(now_ns());
    }
    probe.p99_us = 1e-3 * static_cast<double>(clock.wake_latency().quantile_ns(0.99));
    probe.max_us = 1e-3 * static_cast<double>(clock.wake_latency().max_ns());
    probe.overruns = static_cast<double>(clock.overruns());
    probe.skipped = static_cast<double>(clock.skipped());
  });
  thread.join();
  return probe;
}

// The graph at 1 ms and the bare timer, slice by slice in turn, so that what
// the machine does meanwhile (a vCPU descheduled, a neighbour's load)
// weighs on both alike.
struct Kilohertz {
  Realtime graph{};
  TimerProbe timer{};
  int slices = 0;
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

Kilohertz compare_kilohertz(const fs::path& work, const fs::path& config, double total_s,
                            int domain_id, const std::vector<std::string>& options,
                            const std::string& transport,
                            const std::function<void(const std::string&)>& say) {
  Kilohertz k;
  std::vector<double> p50s;
  for (double done_s = 0.0; done_s < total_s - 1e-9; done_s += kKilohertzSlice_s) {
    const double slice_s = std::min(kKilohertzSlice_s, total_s - done_s);
    ++k.slices;
    say("1 kHz, slice " + std::to_string(k.slices) + ": the bare timer, then the graph");
    const TimerProbe timer = timer_probe(slice_s);
    k.timer.fifo = timer.fifo;
    k.timer.p99_us = std::max(k.timer.p99_us, timer.p99_us);
    k.timer.max_us = std::max(k.timer.max_us, timer.max_us);
    k.timer.overruns += timer.overruns;
    k.timer.skipped += timer.skipped;
    const Realtime graph =
        realtime_run(work, config, 0.001, slice_s, domain_id, options, transport);
    p50s.push_back(graph.p50_us);
    k.graph.p99_us = std::max(k.graph.p99_us, graph.p99_us);
    k.graph.max_us = std::max(k.graph.max_us, graph.max_us);
    k.graph.overruns += graph.overruns;
    k.graph.skipped += graph.skipped;
  }
  k.graph.p50_us = median(p50s);
  return k;
}

}  // namespace

CLI::App* add_bench_command(CLI::App& app, BenchRequest& request) {
  CLI::App* command = app.add_subcommand(
      "bench", "measure this machine: DDS round trip, lockstep tick, realtime loop, memory");
  command->footer(kHelp);
  command->add_option("--lockstep-s", request.lockstep_s, "simulated seconds of the lockstep run")
      ->check(CLI::Range(1.0, 3600.0));
  command->add_option("--realtime-s", request.realtime_s, "wall seconds of the 10 ms realtime run")
      ->check(CLI::Range(1.0, 3600.0));
  command
      ->add_option("--kilohertz-s", request.kilohertz_s,
                   "wall seconds of the graph at 1 ms, and as many of the bare timer, "
                   "interleaved in 10 s slices (default 60)")
      ->check(CLI::Range(1.0, 3600.0));
  command->add_option("--samples", request.samples, "ping-pong round trips measured")
      ->check(CLI::Range(100, 1'000'000));
  command->add_option("--domain", request.domain_id, "DDS domain of the runs (and the next two)")
      ->check(CLI::Range(0, 230));
  command->add_flag("--json", request.json_only, "print only the JSON line");
  request.transport = config::to_string(config::dds_table().defaults().transport);
  command
      ->add_option("--transport", request.transport,
                   "every run, the ping-pong's too, with this dds.transport: automatic (shared "
                   "memory between the processes, UDP for discovery), udp or shm (shared memory "
                   "only); default: dds.transport's")
      ->capture_default_str()
      ->check(CLI::IsMember(config::enum_names<config::DdsTransport>()));
  command->add_flag("--rt", request.realtime_options,
                    "run the realtime graphs with launch's --rt: the control path under SCHED_FIFO "
                    "(a service says in its log when that is not permitted)");
  return command;
}

int run_bench(const BenchRequest& request) {
  const fs::path config = config_dir();
  const fs::path work = fs::temp_directory_path() / ("ddsbot-bench-" + std::to_string(getpid()));
  fs::create_directories(work);
  const auto say = [&](const char* text) {
    if (!request.json_only) std::fprintf(stderr, "bench: %s\n", text);
  };

  const auto ping_pong = [&](const char* name, const std::string& extra) {
    const std::string pingpong = write(
        work / name,
        "robot: " + (config / "robot.yaml").string() + "\nservices:\n" +
            "  - { name: echo, executable: ddsbot-pingpong, args: [--role, echo" + extra + "] }\n" +
            "  - { name: ping, executable: ddsbot-pingpong, clock: true, args: [--role, ping, " +
            "--samples, " + std::to_string(request.samples) + extra + "] }\n" +
            transport_section(request.transport));
    const Run ping = launch(pingpong, request.domain_id, 0.0);
    return need(ping, R"(ping-pong round trip: n=\d+ median (\d+) us, p99 (\d+) us)",
                "ping-pong figure");
  };
  say("DDS ping-pong between two processes, best effort and reliable");
  const auto rtt = ping_pong("pingpong.yaml", "");
  const auto reliable_rtt = ping_pong("pingpong_reliable.yaml", ", --reliable");

  say("the default graph in lockstep");
  const std::string sim = lockstep_graph(work, config, request.transport);
  const Run lockstep = launch(sim, request.domain_id, request.lockstep_s);
  if (lockstep.exit_code != 0) throw std::runtime_error("bench: the lockstep run failed");
  const auto tick = need(lockstep, R"(lockstep tick: n=\d+ median (\d+) us, p99 (\d+) us)",
                         "lockstep tick figure");
  const auto speed = need(lockstep, R"(sim/wall ([\d.]+))", "sim/wall figure");
  say("the same with the recorder (launch --out)");
  const Run recorded =
      launch(sim, request.domain_id, request.lockstep_s, {"--out", (work / "recording").string()});
  if (recorded.exit_code != 0) throw std::runtime_error("bench: the recorded lockstep run failed");
  const auto recorded_speed = need(recorded, R"(sim/wall ([\d.]+))", "sim/wall figure");
  const auto recorded_tick = need(recorded, R"(lockstep tick: n=\d+ median (\d+) us, p99 (\d+) us)",
                                  "lockstep tick figure");
  const double recorder_cost = 1.0 - recorded_speed[0] / speed[0];
  const auto matched = need(lockstep, R"(first tick stepped\) (\d+) ms)", "matching time");
  const auto rss = memory_table(lockstep);

  say("realtime at 10 ms");
  const std::vector<std::string> rt_options =
      request.realtime_options ? std::vector<std::string>{"--rt"}
                               : std::vector<std::string>{};
  const Realtime rt10 =
      realtime_run(work, config, 0.01, request.realtime_s, request.domain_id - 1, rt_options,
                   request.transport);
  const Kilohertz kilohertz =
      compare_kilohertz(work, config, request.kilohertz_s, request.domain_id - 2, rt_options,
                        request.transport, [&](const std::string& text) { say(text.c_str()); });
  const Realtime& rt1 = kilohertz.graph;
  const TimerProbe& timer = kilohertz.timer;
  fs::remove_all(work);
  // How many times the bare timer's misses the graph's are; none to compare
  // with when the timer missed nothing.
  const std::optional<double> skip_ratio =
      timer.skipped > 0 ? std::optional<double>(rt1.skipped / timer.skipped) : std::nullopt;
  char ratio_text[32] = "null";
  if (skip_ratio) std::snprintf(ratio_text, sizeof ratio_text, "%.2f", *skip_ratio);

  const double round_trips = tick[0] / rtt[0];
  const double reliable_round_trips = tick[0] / reliable_rtt[0];
  if (!request.json_only) {
    std::printf("DDS ping-pong             p50 %6.0f us   p99 %6.0f us  (best effort)\n", rtt[0],
                rtt[1]);
    std::printf("DDS ping-pong             p50 %6.0f us   p99 %6.0f us  (reliable)\n",
                reliable_rtt[0], reliable_rtt[1]);
    std::printf(
        "lockstep tick             p50 %6.0f us   p99 %6.0f us   = %.2f round trips (%.2f "
        "reliable ones)\n",
        tick[0], tick[1], round_trips, reliable_round_trips);
    std::printf(
        "lockstep speed            %.2f simulated s per wall s (launch included), "
        "matched after %.0f ms\n",
        speed[0], matched[0]);
    std::printf(
        "lockstep with recorder    %.2f simulated s per wall s: %.1f %% slower; tick p50 %.0f us\n",
        recorded_speed[0], 100.0 * recorder_cost, recorded_tick[0]);
    for (const auto& [name, rt] : {std::pair<const char*, Realtime>{"realtime 10 ms", rt10},
                                   std::pair<const char*, Realtime>{"realtime 1 ms", rt1}}) {
      std::printf(
          "%-14s state->cmd p50 %6.0f us   p99 %6.0f us   max %6.0f us; %.0f overruns, "
          "%.0f skipped\n",
          name, rt.p50_us, rt.p99_us, rt.max_us, rt.overruns, rt.skipped);
    }
    std::printf(
        "bare 1 ms timer (%s)  wake-up p99 %6.0f us   max %6.0f us; %.0f overruns, %.0f "
        "skipped\n",
        timer.fifo ? "SCHED_FIFO" : "normal", timer.p99_us, timer.max_us, timer.overruns,
        timer.skipped);
    std::printf(
        "1 kHz, %d interleaved slices of each: the graph skipped %.0f ticks, the bare timer "
        "%.0f: %s\n",
        kilohertz.slices, rt1.skipped, timer.skipped,
        skip_ratio ? (std::string(ratio_text) + " times as many").c_str()
                   : "no ratio (the timer skipped none)");
    for (const auto& [name, mib] : rss) std::printf("rss %-22s %6.1f MiB\n", name.c_str(), mib);
    if (request.realtime_options) std::printf("(the realtime runs with --rt)\n");
    std::printf("(dds.transport: %s)\n", request.transport.c_str());
  }
  std::string rss_json;
  for (const auto& [name, mib] : rss) {
    char item[96];
    std::snprintf(item, sizeof item, "%s\"%s\":%.1f", rss_json.empty() ? "" : ",", name.c_str(),
                  mib);
    rss_json += item;
  }
  std::printf(
      "{\"pingpong_p50_us\":%.0f,\"pingpong_p99_us\":%.0f,\"pingpong_reliable_p50_us\":%.0f,"
      "\"pingpong_reliable_p99_us\":%.0f,\"lockstep_tick_p50_us\":%.0f,"
      "\"lockstep_tick_p99_us\":%.0f,\"lockstep_round_trips\":%.2f,"
      "\"lockstep_reliable_round_trips\":%.2f,\"lockstep_speed\":%.2f,"
      "\"lockstep_recorded_speed\":%.2f,\"recorder_cost\":%.3f,"
      "\"lockstep_recorded_tick_p50_us\":%.0f,\"matched_ms\":%.0f,\"rt10_p50_us\":%.0f,\"rt10_p99_us\":%.0f,\"rt10_max_us\":%.0f,"
      "\"rt10_overruns\":%.0f,\"rt10_skipped\":%.0f,\"rt1_p50_us\":%.0f,\"rt1_p99_us\":%.0f,"
      "\"rt1_max_us\":%.0f,\"rt1_overruns\":%.0f,\"rt1_skipped\":%.0f,\"timer_1ms_p99_us\":%.0f,"
      "\"timer_1ms_max_us\":%.0f,\"timer_1ms_overruns\":%.0f,\"timer_1ms_skipped\":%.0f,"
      "\"rt1_skip_ratio\":%s,\"kilohertz_slices\":%d,\"rss_mib\":{%s},\"rt\":%s,"
      "\"transport\":\"%s\"}\n",
      rtt[0], rtt[1], reliable_rtt[0], reliable_rtt[1], tick[0], tick[1], round_trips,
      reliable_round_trips, speed[0], recorded_speed[0], recorder_cost, recorded_tick[0], matched[0], rt10.p50_us, rt10.p99_us, rt10.max_us,
      rt10.overruns, rt10.skipped, rt1.p50_us, rt1.p99_us, rt1.max_us, rt1.overruns, rt1.skipped,
      timer.p99_us, timer.max_us, timer.overruns, timer.skipped, ratio_text, kilohertz.slices,
      rss_json.c_str(),
      request.realtime_options ? "true" : "false",
      request.transport.c_str());
  return 0;
}

}  // namespace ddsbot::launcher
