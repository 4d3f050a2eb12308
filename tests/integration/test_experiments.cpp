// The experiments through the launcher: the recorder (nothing lost, whole
// files however it is stopped) and the open-loop step (no wheel left powered
// when it is cut short).
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <filesystem>
#include <future>
#include <regex>
#include <thread>

#include "ddsbot_recording_files/columns.hpp"
#include "ddsbot_recording_files/recording.hpp"
#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

namespace column = recording::column;
using core::Side;

// No file is left half-written: only the renamed results remain.
void expect_no_temporary_files(const std::string& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }
}

// A realtime graph with a step longer than any test's run, to be stopped.
const std::string kRealtimeLongStep = std::string(R"(
plant: { clock: realtime }
scenario:
  segments:
    - { type: step, duration_s: 60.0, velocity_rad_s: 1.0 }
)") + default_services("on-failure", 0.2);

TEST(MatFiles, TheCliAndTheRecorderOpenMatioOnlyWhenTheyNeedIt) {
  // Linked, libmatio would bring some thirty libraries into every `ddsbot`
  // command and every recorder, MAT files or not. The tests below write and
  // read MAT files through both programs.
  for (const char* program : {"ddsbot", "ddsbot-recorder"}) {
    const LaunchResult dynamic =
        run_program({"/usr/bin/readelf", "-d", bin_path(program)}, std::chrono::seconds(30));
    ASSERT_EQ(dynamic.exit_code, 0) << dynamic.text();
    EXPECT_TRUE(dynamic.has_line("(NEEDED)")) << dynamic.text();  // the listing is there
    EXPECT_FALSE(dynamic.has_line("libmatio")) << program << " links libmatio";
  }
}

TEST(Recorder, SixtySecondsAtOneHundredHertzLoseNothing) {
  const std::string dir = make_test_dir("recorder_60s");
  const std::string out = dir + "/run";
  const std::string config =
      write_graph(dir, std::string(kNoisyLockstepPath) + default_services("on-failure", 0.2));
  const LaunchResult run =
      run_launch(config, 124, {"--duration", "60", "--trace-dir", dir, "--out", out},
                 std::chrono::seconds(100));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  // Ticks 0 .. 6000 at 10 ms: 6001 samples, each one recorded.
  EXPECT_EQ(run.summary["recording"]["rows"], 6001) << run.text();
  EXPECT_EQ(run.summary["recording"]["states_lost"], 0) << run.text();

  const recording::Recording tsv = recording::read_recording(out + "/recording.tsv");
  const recording::Recording mat = recording::read_recording(out + "/recording.mat");
  ASSERT_EQ(tsv.rows(), 6001u);
  ASSERT_EQ(mat.rows(), 6001u);
  // The recording holds what the plant published, sample for sample: its
  // counts against the plant's own trace, and the seq runs without a gap.
  const CsvTable plant = read_csv(dir + "/plant.csv");
  ASSERT_EQ(plant.rows.size(), 6001u);
  const auto& counts = tsv.at(column::wheel(Side::left, column::kCounts));
  const auto& seq = tsv.at(column::kSeq);
  const auto& command = mat.at(column::wheel(Side::right, column::kCommand));
  for (std::size_t i = 0; i < tsv.rows(); ++i) {
    ASSERT_EQ(seq[i], static_cast<double>(i));
    ASSERT_EQ(counts[i], plant.rows[i][plant.column("left_counts")]) << "row " << i;
    ASSERT_FALSE(std::isnan(command[i])) << "row " << i;
  }
  EXPECT_DOUBLE_EQ(tsv.at(column::kTime).back(), 60.0);
  // Ground truth in simulated mode; the course's data layout in the MAT file.
  EXPECT_FALSE(std::isnan(tsv.at(column::kTruthX).back()));
  ASSERT_NE(mat.find(column::wheel(Side::left, column::kVelocity)), nullptr);
  expect_no_temporary_files(out);
}

// The clock starts once every service is READY, and a late-matching reader
// gets only a writer's last 100 samples: in real time the recorder is READY
// only once it hears the plant's and the controllers' writers. Without
// controllers it never is, and says what it waits for.
TEST(Recorder, IsReadyOnlyOnceItHearsTheControlPath) {
  const std::string dir = make_test_dir("recorder_unmatched");
  const std::string config =
      write_graph(dir,
                  "run: { startup_timeout_s: 2.0 }\n"
                  "plant: { clock: realtime }\n"
                  "services:\n"
                  "  - { name: plant, executable: ddsbot-plant, clock: true }\n"
                  "  - { name: scenario, executable: ddsbot-scenario }\n");
  const LaunchResult run =
      run_launch(config, 186, {"--duration", "5", "--out", dir + "/run"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  // By the time the launcher tells, the failed plant may have taken its
  // state writers with it: only the commands are sure to be named.
  std::string line;
  for (const std::string& l : run.lines) {
    if (l.rfind("[launch] never said READY: recorder (waiting for a writer of ", 0) == 0) line = l;
  }
  EXPECT_NE(line.find("ddsbot/wheel/left/command, "), std::string::npos) << run.text();
  EXPECT_NE(line.find("ddsbot/wheel/right/command)"), std::string::npos) << run.text();
}

TEST(Recorder, StoppedBySigtermLeavesValidFiles) {
  const std::string dir = make_test_dir("recorder_sigterm");
  const std::string out = dir + "/run";
  const std::string config = write_graph(dir, kRealtimeLongStep);
  const LaunchResult run =
      run_launch(config, 125, {"--duration", "0", "--out", out}, std::chrono::seconds(60),
                 signal_service_at("recorder", "[plant] t=2.0 s", SIGTERM));
  ASSERT_FALSE(run.timed_out) << run.text();
  // A signal the launcher did not send fails the run, and everything stops.
  EXPECT_EQ(run.exit_code, 1) << run.text();
  const recording::Recording tsv = recording::read_recording(out + "/recording.tsv");
  const recording::Recording mat = recording::read_recording(out + "/recording.mat");
  // About 2 s at 100 Hz: whole files, the same rows in both.
  EXPECT_GE(tsv.rows(), 150u);
  EXPECT_LE(tsv.rows(), 400u);
  EXPECT_EQ(mat.rows(), tsv.rows());
  EXPECT_EQ(mat.at(column::kSeq), tsv.at(column::kSeq));
  EXPECT_NE(read_file(out + "/recording_summary.yaml").find("states_lost: 0 "), std::string::npos);
  expect_no_temporary_files(out);
}

// The open-loop step of config/experiments/open_loop_step.yaml, in real time
// so that it can be cut short at 2 s, with 3 V on both motors.
std::string open_loop_realtime(const std::string& scenario_restart) {
  return std::string(R"(
plant: { clock: realtime }
controller: { setpoint_timeout_s: 0.5 }
scenario:
  segments:
    - { type: voltage, duration_s: 1.0, voltage_v: 0.0 }
    - { type: voltage, duration_s: 2.0, voltage_v: 3.0 }
    - { type: voltage, duration_s: 1.0, voltage_v: 0.0 }
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left] }
  - { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right] }
  - { name: scenario, executable: ddsbot-scenario, )") +
         scenario_restart + " }\n";
}

TEST(OpenLoopExperiment, AKilledScenarioLeavesNoWheelPowered) {
  const std::string dir = make_test_dir("open_loop_killed");
  // The scenario comes back only after the run (backoff 10 s): what the
  // wheels get after the kill is the fail-safe's doing alone.
  const std::string config =
      write_graph(dir, open_loop_realtime("restart: on-failure, backoff_s: 10.0"));
  const LaunchResult run =
      run_launch(config, 126, {"--duration", "4", "--trace-dir", dir}, std::chrono::seconds(60),
                 kill_service_at("scenario", "[plant] t=2.0 s"));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  const CsvTable plant = read_csv(dir + "/plant.csv");
  const std::size_t t = plant.column("t_s");
  const std::size_t left = plant.column("left_applied_v");
  const std::size_t right = plant.column("right_applied_v");
  // 3 V on the 8-bit PWM: round(3/7.8*255) = 98 steps, 98/255*7.8 = 2.99765 V.
  double last_powered_s = -1.0;
  bool powered_after_kill = false;
  for (const auto& row : plant.rows) {
    if (row[t] > 1.1 && row[t] < 1.9) {
      ASSERT_NEAR(row[left], 2.99765, 1e-4) << "t=" << row[t];
      ASSERT_NEAR(row[right], 2.99765, 1e-4) << "t=" << row[t];
    }
    if (row[left] != 0.0 || row[right] != 0.0) last_powered_s = row[t];
    if (row[t] >= 2.0) powered_after_kill = true;
  }
  ASSERT_TRUE(powered_after_kill) << "the run reached past the kill";
  // The kill comes as the plant says t=2.0 s (give it 0.3 s of wall-clock
  // slack on a loaded machine); the last voltage holds for the setpoint
  // timeout, 0.5 s, then exactly 0 V to the end at 4 s.
  EXPECT_GT(last_powered_s, 2.0);
  EXPECT_LE(last_powered_s, 2.0 + 0.3 + 0.5 + 0.02);
  EXPECT_GE(plant.rows.back()[t], 3.99);
}

TEST(OpenLoopExperiment, CtrlCEndsItWithTheRecordingWhole) {
  const std::string dir = make_test_dir("open_loop_ctrl_c");
  const std::string out = dir + "/run";
  const std::string config = write_graph(dir, open_loop_realtime("restart: never"));
  const LaunchResult run =
      run_launch(config, 129, {"--duration", "4", "--out", out}, std::chrono::seconds(60),
                 [done = false](const std::string& line, pid_t launcher,
                                const std::map<std::string, std::vector<pid_t>>&) mutable {
                   if (!done && line.find("[plant] t=2.0 s") != std::string::npos) {
                     done = true;
                     kill(launcher, SIGINT);
                   }
                 });
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 128 + SIGINT) << run.text();
  for (const auto& [service, pids] : run.pids) {
    for (pid_t pid : pids) EXPECT_FALSE(process_alive(pid)) << service << " pid " << pid;
  }
  const recording::Recording tsv = recording::read_recording(out + "/recording.tsv");
  EXPECT_GE(tsv.rows(), 150u);
  // The step was on when it stopped: the recording shows 3 V applied.
  EXPECT_NEAR(tsv.at(column::wheel(Side::left, column::kVoltage))[150], 2.99765, 1e-4);
  EXPECT_EQ(run.summary["recording"]["rows"], tsv.rows()) << run.text();
  expect_no_temporary_files(out);
}

// `ddsbot record` joins a run that another `ddsbot launch` started, by its
// run id, and records it until Ctrl-C. It is READY only once it hears the
// graph's wheel states and commands, so it is started first and the graph
// after it.
TEST(Recorder, RecordJoinsARunningGraphByItsRunId) {
  const std::string dir = make_test_dir("record_joins");
  const std::string out = dir + "/run";
  const std::string config = write_graph(dir, kRealtimeLongStep);
  const std::string run_id = "record-test-136";
  std::promise<pid_t> ready;
  std::future<pid_t> recorder_pid = ready.get_future();
  std::thread recorder([&] {
    const LaunchResult r = run_program(
        {bin_path("ddsbot"), "record", config, "--run-id", run_id, "--out", out, "--domain", "136"},
        std::chrono::seconds(60),
        [&ready, told = false](const std::string& line, pid_t pid,
                               const std::map<std::string, std::vector<pid_t>>&) mutable {
          if (!told && line.find("recording into") != std::string::npos) {
            told = true;
            ready.set_value(pid);
          }
        });
    EXPECT_EQ(r.exit_code, 128 + SIGINT) << r.text();
    EXPECT_TRUE(r.has_line("recorded ")) << r.text();
  });
  ASSERT_EQ(recorder_pid.wait_for(std::chrono::seconds(20)), std::future_status::ready);
  const LaunchResult run =
      run_launch(config, 136, {"--duration", "2", "--run-id", run_id}, std::chrono::seconds(60));
  kill(recorder_pid.get(), SIGINT);
  recorder.join();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  // Ticks 0 .. 200 of the run; the recorder was matched before the plant's
  // first tick (the plant waits for every service of its own run first, and
  // a late joiner still gets the writers' last 100 samples).
  const recording::Recording tsv = recording::read_recording(out + "/recording.tsv");
  EXPECT_EQ(tsv.rows(), 201u);
  EXPECT_EQ(tsv.at(column::kSeq).front(), 0.0);
  EXPECT_NE(read_file(out + "/recording_summary.yaml").find("states_lost: 0 "), std::string::npos);
}

// A folder that holds a recording is not overwritten by accident: `launch
// --out` refuses it (exit 2, nothing started) unless --force; with --force a
// run that fails before its first sample writes nothing (the old recording
// stays as it was); one that records replaces it and removes what was
// derived from the old one (identified.yaml).
TEST(Recorder, AFolderWithARecordingIsRefusedAndAFailedRunWritesNothing) {
  const std::string dir = make_test_dir("recorder_refuse");
  const std::string out = dir + "/run";
  const std::string good =
      write_graph(dir, std::string(kNoisyLockstepPath) + default_services("never", 0.2));
  const LaunchResult first = run_launch(good, 209, {"--duration", "1", "--out", out},
                                        std::chrono::seconds(60));
  ASSERT_EQ(first.exit_code, 0) << first.text();
  const std::string tsv = read_file(out + "/recording.tsv");
  write_file(out + "/identified.yaml", "motors: {}\n");

  const LaunchResult refused = run_launch(good, 209, {"--duration", "1", "--out", out},
                                          std::chrono::seconds(60));
  EXPECT_EQ(refused.exit_code, 2) << refused.text();
  EXPECT_TRUE(refused.pids.empty()) << refused.text();
  EXPECT_EQ(read_file(out + "/recording.tsv"), tsv);

  // A graph that never starts its clock: the scenario is missing, nobody
  // answers... a service that is never ready fails the run at start-up.
  const std::string failing_dir = dir + "/failing";
  std::filesystem::create_directories(failing_dir);
  const std::string failing = write_graph(failing_dir, std::string(R"(
run: { startup_timeout_s: 1.0 }
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left] }
  - { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right] }
  - { name: stuck, executable: ddsbot-test-node, args: [--never-ready] }
)"));
  const LaunchResult failed = run_launch(failing, 209, {"--duration", "1", "--out", out, "--force"},
                                         std::chrono::seconds(60));
  EXPECT_EQ(failed.exit_code, 1) << failed.text();
  EXPECT_EQ(read_file(out + "/recording.tsv"), tsv) << "a failed run replaced the recording";
  EXPECT_TRUE(std::filesystem::exists(out + "/identified.yaml"));

  const LaunchResult replaced = run_launch(good, 209, {"--duration", "2", "--out", out, "--force"},
                                           std::chrono::seconds(60));
  EXPECT_EQ(replaced.exit_code, 0) << replaced.text();
  EXPECT_EQ(recording::read_recording(out + "/recording.tsv").rows(), 201u);
  EXPECT_FALSE(std::filesystem::exists(out + "/identified.yaml"))
      << "identified.yaml described the recording that was replaced";
  std::filesystem::remove_all(dir);
}

// In lockstep the clock holds back for the graph's recorder: stopped for a
// while (SIGSTOP), the recorder falls behind by at most the writers'
// repairable history, and loses nothing, however long the stop.
TEST(Recorder, AStoppedRecorderHoldsTheLockstepClockBackAndLosesNothing) {
  const std::string dir = make_test_dir("recorder_held");
  const std::string out = dir + "/run";
  const std::string config =
      write_graph(dir, std::string(kNoisyLockstepPath) + default_services("never", 0.2));
  pid_t stopped = 0;
  const LineHook hook = [&](const std::string& line, pid_t,
                            const std::map<std::string, std::vector<pid_t>>& pids) {
    if (stopped == 0 && line.find("[plant] t=3.0 s") != std::string::npos) {
      stopped = pids.at("recorder").back();
      kill(stopped, SIGSTOP);
    } else if (stopped > 0 && line.find("waits for the recorder") != std::string::npos) {
      kill(stopped, SIGCONT);  // the clock noticed: it held still for half a second
    }
  };
  const LaunchResult run = run_launch(config, 210, {"--duration", "20", "--out", out, "--lossless"},
                                      std::chrono::seconds(100), hook);
  if (stopped > 0) kill(stopped, SIGCONT);
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  const recording::Recording tsv = recording::read_recording(out + "/recording.tsv");
  ASSERT_EQ(tsv.rows(), 2001u);
  const auto& seq = tsv.at(column::kSeq);
  for (std::size_t i = 0; i < tsv.rows(); ++i) ASSERT_EQ(seq[i], static_cast<double>(i));
  const std::string summary = read_file(out + "/recording_summary.yaml");
  EXPECT_NE(summary.find("states_lost: 0 "), std::string::npos) << summary;
  EXPECT_NE(summary.find("rows_without_command: 0 "), std::string::npos) << summary;
  std::filesystem::remove_all(dir);
}

// Where the pace cannot be held (real time), a loss is warned of as it
// happens, and with --lossless it fails the run.
TEST(Recorder, ALostSampleFailsALosslessRecording) {
  const std::string dir = make_test_dir("recorder_lossless");
  const std::string out = dir + "/run";
  // At 1 kHz, so that a few seconds stopped are far more samples than the
  // writers keep (100) and the recorder's socket buffer holds (4 MiB).
  write_robot_with_period(dir, "0.001");
  std::string graph = std::string("robot: robot.yaml\n") + kRealtimeLongStep;
  write_file(dir + "/graph.yaml", graph);
  const std::string config = dir + "/graph.yaml";
  pid_t stopped = 0;
  const LineHook hook = [&](const std::string& line, pid_t,
                            const std::map<std::string, std::vector<pid_t>>& pids) {
    if (stopped == 0 && line.find("[plant] t=1.0 s") != std::string::npos) {
      stopped = pids.at("recorder").back();
      kill(stopped, SIGSTOP);
    } else if (stopped > 0 && line.find("[plant] t=4.0 s") != std::string::npos) {
      kill(stopped, SIGCONT);  // 3000 ticks later
    }
  };
  const LaunchResult run = run_launch(config, 211, {"--duration", "8", "--out", out, "--lossless"},
                                      std::chrono::seconds(100), hook);
  if (stopped > 0) kill(stopped, SIGCONT);
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_TRUE(run.has_problem("recorder: lossless recording: ")) << run.text();
  // What it had is written, the loss counted.
  const std::string summary = read_file(out + "/recording_summary.yaml");
  EXPECT_EQ(summary.find("states_lost: 0 "), std::string::npos) << summary;
  std::filesystem::remove_all(dir);
}

// `ddsbot record` of a run that is not there says what it waits for and
// gives up after --timeout; into a folder another recorder is recording
// into (the launcher's own --out), it is refused.
TEST(Recorder, RecordSaysWhatItWaitsForTimesOutAndKeepsOutOfAnotherRecordersFolder) {
  const std::string dir = make_test_dir("record_timeout");
  const std::string config = write_graph(dir, kRealtimeLongStep);
  const LaunchResult lonely =
      run_program({bin_path("ddsbot"), "record", config, "--run-id", "no-such-run", "--out",
                   dir + "/lonely", "--domain", "212", "--timeout", "2"},
                  std::chrono::seconds(30));
  EXPECT_NE(lonely.exit_code, 0) << lonely.text();
  EXPECT_TRUE(lonely.has_line("waiting up to 2 s for run no-such-run")) << lonely.text();
  EXPECT_TRUE(lonely.has_line("not ready within 2.0 s (--ready-timeout): waiting for a writer of "
                              "ddsbot/wheel/left/state"))
      << lonely.text();
  EXPECT_FALSE(std::filesystem::exists(dir + "/lonely/recording.tsv"));

  const std::string out = dir + "/run";
  LaunchResult second;
  const LineHook hook = [&, done = false](const std::string& line, pid_t launcher,
                                          const std::map<std::string, std::vector<pid_t>>&) mutable {
    if (done || line.find("[plant] t=1.0 s") == std::string::npos) return;
    done = true;
    second = run_program({bin_path("ddsbot"), "record", config, "--run-id", "record-212", "--out",
                          out, "--domain", "212", "--timeout", "5"},
                         std::chrono::seconds(30));
    kill(launcher, SIGINT);
  };
  const LaunchResult run = run_launch(config, 212, {"--duration", "0", "--out", out, "--run-id",
                                                    "record-212"},
                                      std::chrono::seconds(60), hook);
  EXPECT_EQ(run.exit_code, 130) << run.text();
  EXPECT_EQ(second.exit_code, 2) << second.text();
  EXPECT_TRUE(second.has_line("another recorder is recording into")) << second.text();
  // The launcher's recording is its own: its config, its run.
  EXPECT_NE(read_file(out + "/recording_summary.yaml").find("run_id: \"record-212\""),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

// K and sigma of one wheel from identified.yaml's motors block.
std::pair<double, double> identified(const std::string& yaml, const std::string& wheel) {
  const std::regex line(wheel + R"(: \{ gain_rad_per_v_s: ([0-9.]+), sigma_per_s: ([0-9.]+) \})");
  std::smatch m;
  if (!std::regex_search(yaml, m, line)) {
    ADD_FAILURE() << "no " << wheel << " motor in:\n" << yaml;
    return {0.0, 0.0};
  }
  return {std::stod(m[1]), std::stod(m[2])};
}

// The course's workflow end to end on the shipped experiment: record the step,
// identify it, plot it. Its plant.true_motors differ from robot.yaml's model
// (K = 2.2, sigma = 5); sysid must find the true ones, within 2 %.
TEST(Experiments, TheShippedOpenLoopStepIsRecordedIdentifiedAndPlotted) {
  const std::string dir = make_test_dir("open_loop_workflow");
  const std::string out = dir + "/step";
  const LaunchResult run = run_launch(source_path("config/experiments/open_loop_step.yaml"), 135,
                                      {"--out", out}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  EXPECT_EQ(run.summary["recording"]["rows"], 401) << run.text();
  EXPECT_EQ(run.summary["recording"]["states_lost"], 0) << run.text();

  const LaunchResult sysid =
      run_program({bin_path("ddsbot"), "sysid", out + "/recording.mat"}, std::chrono::seconds(30));
  ASSERT_EQ(sysid.exit_code, 0) << sysid.text();
  const std::string yaml = read_file(out + "/identified.yaml");
  const auto [left_k, left_sigma] = identified(yaml, "left");
  const auto [right_k, right_sigma] = identified(yaml, "right");
  EXPECT_NEAR(left_k, 2.05, 0.02 * 2.05);
  EXPECT_NEAR(left_sigma, 4.6, 0.02 * 4.6);
  EXPECT_NEAR(right_k, 2.35, 0.02 * 2.35);
  EXPECT_NEAR(right_sigma, 5.4, 0.02 * 5.4);

  const LaunchResult plot =
      run_program({bin_path("ddsbot"), "plot", out}, std::chrono::seconds(60));
  ASSERT_EQ(plot.exit_code, 0) << plot.text();
  for (const char* name : {"open_loop.png", "open_loop.svg", "path.png", "path.gif", "path.html"}) {
    EXPECT_GT(std::filesystem::file_size(out + "/" + name), 1000u) << name;
  }
  // An open-loop run has no closed-loop figure.
  EXPECT_FALSE(std::filesystem::exists(out + "/closed_loop.png"));
}

}  // namespace
}  // namespace ddsbot::testing
