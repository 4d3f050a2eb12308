// `ddsbot sweep` end to end: real lockstep graphs, several at once, each in
// its own partition; their metrics against the in-process prediction of the
// same config (which in lockstep must agree to the last bit) and against the
// first-order loop's closed form; bad sweeps refused before anything runs;
// a run killed mid-sweep.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

namespace fs = std::filesystem;

// The course's closed-loop step (§3.5), shortened: 0 rad/s to t = 1 s, then
// 1 rad/s for 1.5 s.
std::string step_config(const std::string& dir, const std::string& extra = "") {
  return write_graph(dir, std::string(R"(
scenario:
  segments:
    - { type: hold, duration_s: 1.0, velocity_rad_s: 0.0 }
    - { type: step, duration_s: 1.5, velocity_rad_s: 1.0 }
run: { duration_s: 2.5 }
)") + extra + default_services("never", 0.2));
}

LaunchResult sweep(const std::vector<std::string>& args, std::chrono::seconds timeout = std::chrono::seconds(180),
                   const LineHook& hook = {}) {
  std::vector<std::string> argv{bin_path("ddsbot"), "sweep"};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv, timeout, hook);
}

nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_file(path)); }

TEST(Sweep, EachRunIsAGraphOfItsOwnThatDoesWhatThePredictionSays) {
  const std::string dir = make_test_dir("sweep_kp");
  const std::string out = dir + "/sweep";
  const LaunchResult run = sweep({step_config(dir), "--set", "controller.kp_v_s_per_rad=1:2:3",
                                  "--jobs", "2", "--domain", "216", "--out", out});
  ASSERT_EQ(run.exit_code, 0) << run.text();
  const nlohmann::json table = read_json(out + "/sweep.json");
  ASSERT_EQ(table["runs"].size(), 2u);
  for (const nlohmann::json& r : table["runs"]) {
    ASSERT_EQ(r["status"], "ok") << r.dump();
    // Two graphs ran at once, one domain; each did exactly what the
    // in-process prediction of its config does, every metric to the bit.
    for (const char* side : {"left", "right"}) {
      EXPECT_EQ(r["metrics"][side], r["predicted"][side]) << side << ": " << r.dump();
    }
    // A P loop on a first-order motor of DC gain K settles at
    // K*Kp/(1 + K*Kp) of its setpoint; K = 2.2 rad/(V*s) (config/robot.yaml).
    // Kp = 1: 2.2/3.2, an error of 0.3125 rad/s; Kp = 3: 6.6/7.6, 0.1316.
    // The 8-bit PWM's 0.03 V steps and the encoder move it a little.
    const double kp = r["values"]["controller.kp_v_s_per_rad"];
    const double expected_error = 1.0 / (1.0 + 2.2 * kp);
    EXPECT_NEAR(r["metrics"]["left"]["steady_state_error_rad_s"].get<double>(), expected_error, 0.01);
    // The step starts at 0: the peak command is Kp * 1 rad/s.
    EXPECT_NEAR(r["metrics"]["left"]["peak_voltage_v"].get<double>(), kp, 0.05);
    EXPECT_LT(r["metrics"]["pose_error_m"].get<double>(), 1e-3);  // straight, in place
    EXPECT_EQ(r["duration_s"], 2.5);
    // No traces are left behind, but the run's config, log and summary are.
    const std::string run_dir = out + "/runs/000" + std::to_string(r["run"].get<int>());
    EXPECT_FALSE(fs::exists(run_dir + "/traces"));
    EXPECT_NE(read_file(run_dir + "/config.yaml").find("kp_v_s_per_rad: " + std::to_string(int(kp))),
              std::string::npos);
    EXPECT_EQ(read_json(run_dir + "/summary.json")["verdict"], "complete");
  }
  // Faster with the larger gain: the table agrees with the physics.
  EXPECT_GT(table["runs"][0]["metrics"]["left"]["rise_time_s"].get<double>(),
            table["runs"][1]["metrics"]["left"]["rise_time_s"].get<double>());
  EXPECT_GT(table["throughput_sim_s_per_s"].get<double>(), 0.0);
  EXPECT_GT(table["prediction_throughput_sim_s_per_s_per_core"].get<double>(), 0.0);
  // The table: a header and a row per run, in order.
  std::ifstream tsv(out + "/sweep.tsv");
  std::string header, first, second, extra;
  std::getline(tsv, header);
  std::getline(tsv, first);
  std::getline(tsv, second);
  EXPECT_FALSE(std::getline(tsv, extra));
  EXPECT_EQ(header.rfind("run\tcontroller.kp_v_s_per_rad\tseed\tstatus\texit_code\tleft_rise_time_ms", 0), 0u);
  EXPECT_EQ(first.rfind("1\t1\t0\tok\t0\t", 0), 0u) << first;
  EXPECT_EQ(second.rfind("2\t3\t0\tok\t0\t", 0), 0u) << second;
  EXPECT_GT(fs::file_size(out + "/sweep_controller.kp_v_s_per_rad.png"), 10'000u);
}

TEST(Sweep, SeedsGiveDifferentNoiseAndKeepLeavesEachRunsRecording) {
  const std::string dir = make_test_dir("sweep_seeds");
  const std::string out = dir + "/sweep";
  const LaunchResult run =
      sweep({step_config(dir), "--set", "controller.kp_v_s_per_rad=2", "--seeds", "2", "--keep",
             "--no-figures", "--domain", "217", "--out", out});
  ASSERT_EQ(run.exit_code, 0) << run.text();
  const nlohmann::json runs = read_json(out + "/sweep.json")["runs"];
  ASSERT_EQ(runs.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(runs[i]["seed"], i + 1);
    EXPECT_EQ(runs[i]["metrics"]["left"], runs[i]["predicted"]["left"]) << runs[i].dump();
    const std::string run_dir = out + "/runs/000" + std::to_string(i + 1);
    EXPECT_TRUE(fs::exists(run_dir + "/traces/plant.csv"));
    EXPECT_GT(fs::file_size(run_dir + "/rec/recording.mcap"), 1000u);
    EXPECT_NE(read_file(run_dir + "/config.yaml").find("seed: " + std::to_string(i + 1)),
              std::string::npos);
  }
  // The noise is on and differs by seed: so does what the controller did.
  EXPECT_GT(runs[0]["metrics"]["left"]["command_noise_rms_v"].get<double>(), 0.0);
  EXPECT_NE(runs[0]["metrics"]["left"]["command_noise_rms_v"],
            runs[1]["metrics"]["left"]["command_noise_rms_v"]);
  EXPECT_FALSE(fs::exists(out + "/sweep_controller.kp_v_s_per_rad.png"));
}

TEST(Sweep, ABadSweepIsRefusedBeforeAnythingRuns) {
  const std::string dir = make_test_dir("sweep_bad");
  const std::string config = step_config(dir);
  const std::string out = dir + "/sweep";
  struct Case {
    std::vector<std::string> args;
    std::string said;
  };
  const std::vector<Case> cases = {
      {{"--set", "controller.kp_v_s_per_ra=1,2"}, "did you mean controller.kp_v_s_per_rad?"},
      {{"--set", "controller.kp_v_s_per_rad=3:1:1"}, "has no values"},
      {{"--set", "controller.velocity_estimator=1,2"}, "only numeric keys can be swept"},
      {{"--set", "controller.kp_v_s_per_rad=one"}, "'one' is not a number"},
      {{"--set", "controller.kp_v_s_per_rad=0:0.0001:2"}, "20001 runs, more than 10000"},
      {{"--set", "controller.kp_v_s_per_rad=-1,2"}, "-1 is out of its range (>= 0 and <= 1000)"},
      {{"--set", "scenario.segments[7].velocity_rad_s=1"}, "scenario.segments has 2 items, no [7]"},
      {{"--set", "plant.noise.seed=1,2", "--seeds", "2"}, "--seeds sets it"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{config, "--domain", "218", "--out", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const LaunchResult run = sweep(args, std::chrono::seconds(30));
    EXPECT_EQ(run.exit_code, 2) << run.text();
    EXPECT_TRUE(run.has_line(c.said)) << c.said << " not in:\n" << run.text();
    EXPECT_FALSE(fs::exists(out)) << "a refused sweep left " << out;
  }
  // Values in range that the config as a whole refuses: nothing runs, and
  // the refused run's config stays where the message's position says.
  {
    const LaunchResult run =
        sweep({config, "--set", "plant.true_motors.left.gain_rad_per_v_s=2", "--domain", "218", "--out", out},
              std::chrono::seconds(30));
    EXPECT_EQ(run.exit_code, 2) << run.text();
    const std::string kept = out + "/runs/0001/config.yaml";
    EXPECT_TRUE(run.has_line(kept + ":")) << run.text();
    EXPECT_TRUE(run.has_line("missing required key 'right'")) << run.text();
    EXPECT_TRUE(fs::exists(kept));
    EXPECT_FALSE(fs::exists(out + "/runs/0001/summary.json"));  // never launched
    fs::remove_all(out);
  }
  // A realtime config is not a sweep's.
  const std::string realtime = write_graph(dir, "plant: { clock: realtime }\n" + default_services("never", 0.2));
  const LaunchResult run = sweep({realtime, "--set", "controller.kp_v_s_per_rad=1", "--out", out},
                                 std::chrono::seconds(30));
  EXPECT_EQ(run.exit_code, 2) << run.text();
  EXPECT_TRUE(run.has_line("a sweep runs lockstep simulations")) << run.text();
  // Nor is a folder that holds something.
  fs::create_directories(out);
  write_file(out + "/mine.txt", "keep me");
  const LaunchResult full = sweep({config, "--set", "controller.kp_v_s_per_rad=1", "--out", out},
                                  std::chrono::seconds(30));
  EXPECT_EQ(full.exit_code, 2) << full.text();
  EXPECT_EQ(read_file(out + "/mine.txt"), "keep me");
}

TEST(Sweep, ARunKilledMidSweepIsAFailedRowAndTheOthersStand) {
  const std::string dir = make_test_dir("sweep_killed");
  const std::string out = dir + "/sweep";
  // Run 2 simulates 2000 s; it is killed once run 1 has ended.
  bool killed = false;
  const LaunchResult run = sweep(
      {step_config(dir), "--set", "run.duration_s=2.5,2000", "--jobs", "2", "--no-figures",
       "--domain", "219", "--out", out},
      std::chrono::seconds(180), [&](const std::string& line, pid_t, const auto&) {
        // Once run 1 has written its summary (the sweep then says so),
        // run 2 is running.
        (void)line;
        if (killed || !fs::exists(out + "/runs/0001/summary.json")) return;
        const pid_t pid = find_process({std::string("launch") + '\0', out + "/runs/0002/config.yaml"});
        ASSERT_NE(pid, 0) << "run 2 is not running";
        ASSERT_EQ(kill(pid, SIGKILL), 0);
        killed = true;
      });
  ASSERT_TRUE(killed) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  const nlohmann::json runs = read_json(out + "/sweep.json")["runs"];
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0]["status"], "ok");
  EXPECT_EQ(runs[1]["status"], "failed");
  EXPECT_EQ(runs[1]["exit_code"], 128 + SIGKILL);
  EXPECT_FALSE(runs[1].contains("metrics"));
  EXPECT_TRUE(runs[1]["predicted"].is_object());  // what it would have done
}

TEST(Sweep, AnInterruptedSweepStopsItsRunsAndWritesWhatEnded) {
  const std::string dir = make_test_dir("sweep_interrupted");
  const std::string out = dir + "/sweep";
  bool interrupted = false;
  const LaunchResult run = sweep(
      {step_config(dir), "--set", "run.duration_s=2000,2000,2000", "--jobs", "1", "--no-figures",
       "--domain", "221", "--out", out},
      std::chrono::seconds(180), [&](const std::string&, pid_t sweep_pid, const auto&) {
        if (interrupted) return;
        // Once run 1's graph is up (its plant has opened its trace): Ctrl-C,
        // as a user would.
        for (int i = 0; i < 400; ++i) {
          if (fs::exists(out + "/runs/0001/traces/plant.csv")) {
            ASSERT_EQ(kill(sweep_pid, SIGINT), 0);
            interrupted = true;
            return;
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(50));  // /proc has no event
        }
      });
  ASSERT_TRUE(interrupted) << run.text();
  EXPECT_EQ(run.exit_code, 128 + SIGINT) << run.text();
  const nlohmann::json runs = read_json(out + "/sweep.json")["runs"];
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0]["status"], "stopped") << runs[0].dump();
  EXPECT_EQ(runs[0]["exit_code"], 128 + SIGTERM);  // the launch stopped cleanly on its SIGTERM
  for (std::size_t i = 1; i < 3; ++i) {
    EXPECT_EQ(runs[i]["status"], "not-run");
    EXPECT_FALSE(fs::exists(out + "/runs/000" + std::to_string(i + 1) + "/summary.json"));
  }
  // The stopped run's launch still wrote its summary.
  EXPECT_EQ(read_json(out + "/runs/0001/summary.json")["verdict"], "stopped");
}

}  // namespace
}  // namespace ddsbot::testing
