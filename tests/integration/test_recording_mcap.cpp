// The recording as MCAP, checked by a reader nobody here wrote: Foxglove's
// @mcap/core and OMG IDL decoder (tests/mcap_reader, pinned by its
// lockfile) read the recorder's file knowing only the file, decode every
// message from its schema and compare the wheel states, commands and
// odometry with the services' own CSV traces, sample for sample. Then the
// recorder killed mid-run: what is on disk is readable, holds the wheel
// states without a hole, and `ddsbot recover` makes it whole.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <future>
#include <set>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

namespace fs = std::filesystem;

// `node check_recording.mjs MODE FILE [TRACES]`: its one JSON line.
nlohmann::json independent_reader(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"/usr/bin/env", "node",
                                source_path("tests/mcap_reader/check_recording.mjs")};
  argv.insert(argv.end(), args.begin(), args.end());
  const LaunchResult run = run_program(argv, std::chrono::seconds(120));
  EXPECT_FALSE(run.timed_out);
  for (auto it = run.lines.rbegin(); it != run.lines.rend(); ++it) {
    if (!it->empty() && it->front() == '{') return nlohmann::json::parse(*it);
  }
  ADD_FAILURE() << "no JSON from the independent reader: " << run.text();
  return nlohmann::json::object();
}

TEST(RecordingMcap, AnIndependentReaderDecodesEveryMessageAsTheTracesHaveIt) {
  const std::string dir = make_test_dir("mcap_independent");
  const LaunchResult run =
      run_launch(source_path("config/sim.yaml"), 131,
                 {"--duration", "4", "--out", dir + "/rec", "--trace-dir", dir + "/traces"},
                 std::chrono::seconds(60));
  ASSERT_EQ(run.exit_code, 0) << run.text();
  const nlohmann::json got = independent_reader({"indexed", dir + "/rec/recording.mcap", dir + "/traces"});
  ASSERT_FALSE(got.contains("error")) << got.dump();
  // The summary's statistics agree with what the chunks hold.
  EXPECT_EQ(got["messages"], got["statistics_messages"]);
  EXPECT_EQ(got["chunks"], got["statistics_chunks"]);
  EXPECT_GE(got["chunks"].get<int>(), 1);
  EXPECT_EQ(got["compression"], nlohmann::json::array({"zstd"}));
  // One schema per type, named by its IDL name.
  const std::set<std::string> schemas = got["schemas"];
  EXPECT_EQ(schemas, (std::set<std::string>{
                         "ddsbot::msg::BodyCommand", "ddsbot::msg::LinkHealth",
                         "ddsbot::msg::OdometryEstimate", "ddsbot::msg::ParameterChange",
                         "ddsbot::msg::Pose2D",
                         "ddsbot::msg::ServiceStatus", "ddsbot::msg::TickDigestBatch",
                         "ddsbot::msg::WheelCommand", "ddsbot::msg::WheelSetpoint",
                         "ddsbot::msg::WheelState"}));
  EXPECT_EQ(got["schemas"].size(), schemas.size());
  EXPECT_EQ(got["metadata"], nlohmann::json::array({"ddsbot.config", "ddsbot.recorder", "ddsbot.run"}));
  // 4 s at 10 ms: ticks 0 .. 400, each wheel's state and command, and the
  // estimate of each tick, decoded and equal to the traces.
  for (const char* key : {"left_states", "right_states", "left_commands", "right_commands", "odometry"}) {
    EXPECT_EQ(got["compared"][key], 401) << key << ": " << got.dump();
  }
  // A lockstep re-send is recorded as it came: one state may be there twice.
  EXPECT_GE(got["topics"]["ddsbot/wheel/left/state"].get<int>(), 401);
  EXPECT_TRUE(got["topics"].contains("ddsbot/status"));
  EXPECT_TRUE(got["mismatches"].empty()) << got["mismatches"].dump();
}

TEST(RecordingMcap, ARecorderKilledMidRunLeavesAReadableFileThatRecoverMakesWhole) {
  const std::string dir = make_test_dir("mcap_killed");
  const std::string out = dir + "/rec";
  const std::string mcap = out + "/recording.mcap";
  auto launched = std::async(std::launch::async, [&] {
    return run_launch(source_path("config/sim.yaml"), 132, {"--duration", "3000", "--out", out},
                      std::chrono::seconds(120));
  });
  // Once a chunk or more is on disk (the file grows past its schemas),
  // SIGKILL the recorder mid-run.
  pid_t pid = 0;
  std::error_code ec;
  for (int i = 0; i < 1200 && launched.wait_for(std::chrono::milliseconds(50)) ==
                                  std::future_status::timeout;
       ++i) {
    if (fs::exists(mcap, ec) && fs::file_size(mcap, ec) > 200'000) {
      pid = find_process({"ddsbot-recorder", out});
      if (pid != 0) break;
    }
  }
  ASSERT_NE(pid, 0) << "the recording never grew";
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  const LaunchResult run = launched.get();
  // The recorder may not restart: the run fails, naming it, and still
  // derives the tables from what is whole.
  EXPECT_EQ(run.exit_code, 1) << run.text();
  const nlohmann::json cut = independent_reader({"stream", mcap});
  EXPECT_TRUE(cut["error"].is_null()) << cut.dump();
  EXPECT_FALSE(cut["complete"].get<bool>());
  const int states = cut["topics"]["ddsbot/wheel/left/state"];
  const int right_states = cut["topics"]["ddsbot/wheel/right/state"];
  EXPECT_GT(states, 100);
  // The states on disk are the run's first ones without a hole: the tables
  // derived from the cut file have a row for each distinct one (lockstep
  // re-sends are recorded as they came, and counted as duplicates), none lost.
  const nlohmann::json& recording = run.summary["recording"];
  EXPECT_EQ(recording["states_lost"], 0) << run.summary.dump();
  EXPECT_EQ(recording["first_seq"], 0) << run.summary.dump();
  EXPECT_GE(recording["rows"].get<int>() + recording["duplicates"].get<int>(), states)
      << run.summary.dump();
  // A row is a tick with either wheel's state: the cut may fall between them.
  EXPECT_LE(recording["rows"].get<int>(), std::max(states, right_states)) << run.summary.dump();

  const LaunchResult recovered = run_program({bin_path("ddsbot"), "recover", mcap}, std::chrono::seconds(60));
  ASSERT_EQ(recovered.exit_code, 0) << recovered.text();
  const nlohmann::json whole = independent_reader({"indexed", mcap});
  ASSERT_FALSE(whole.contains("error")) << whole.dump();
  EXPECT_EQ(whole["messages"], cut["messages"]);
  EXPECT_EQ(whole["messages"], whole["statistics_messages"]);
  EXPECT_EQ(whole["topics"]["ddsbot/wheel/left/state"], states);
}

TEST(RecordingMcap, WhatIsNotARecordingIsRefusedNamingTheFileAndTheOffset) {
  const std::string dir = make_test_dir("mcap_bad");
  const auto write_bytes = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
    return dir + "/" + name;
  };
  const std::string empty = write_bytes("empty.mcap", "");
  const std::string png = write_bytes("picture.mcap", std::string("\x89PNG\r\n\x1a\n", 8) + "IHDR");
  const std::string garbage = write_bytes("garbage.mcap", std::string(5000, '\x5a'));
  // A real recording cut inside its header record.
  const LaunchResult made = run_launch(source_path("config/sim.yaml"), 133,
                                       {"--duration", "1", "--out", dir + "/rec"}, std::chrono::seconds(60));
  ASSERT_EQ(made.exit_code, 0) << made.text();
  const std::string bytes = read_file(dir + "/rec/recording.mcap");
  const std::string truncated = write_bytes("truncated.mcap", bytes.substr(0, 20));
  for (const auto& [file, expected] : std::vector<std::pair<std::string, std::string>>{
           {empty, "at byte 0: the file is empty"},
           {png, "at byte 0: no MCAP magic"},
           {garbage, "at byte 0: no MCAP magic"},
           {truncated, "at byte 8: "}}) {
    for (const char* command : {"export", "sysid", "plot"}) {
      const LaunchResult run = run_program({bin_path("ddsbot"), command, file}, std::chrono::seconds(30));
      EXPECT_FALSE(run.timed_out);
      EXPECT_EQ(run.exit_code, 2) << command << " " << file << ": " << run.text();
      EXPECT_NE(run.text().find(file + ": " + expected), std::string::npos)
          << command << ": " << run.text();
    }
  }
}


TEST(RecordingMcap, ReplayedWheelStatesGiveTheRecordedOdometryBitForBit) {
  const std::string dir = make_test_dir("mcap_replay");
  const LaunchResult recorded =
      run_launch(source_path("config/sim.yaml"), 134,
                 {"--duration", "4", "--out", dir + "/rec", "--trace-dir", dir + "/recorded"},
                 std::chrono::seconds(60));
  ASSERT_EQ(recorded.exit_code, 0) << recorded.text();
  // A fresh odometry on the replayed states (four times real time), reading
  // them one by one where the recorded run's read the tick digests.
  const LaunchResult replayed =
      run_program({bin_path("ddsbot"), "replay", dir + "/rec/recording.mcap", "--rate", "4",
                   "--domain", "135", "--trace-dir", dir + "/replayed"},
                  std::chrono::seconds(60));
  ASSERT_EQ(replayed.exit_code, 0) << replayed.text();
  const std::string original = read_file(dir + "/recorded/odometry.csv");
  ASSERT_FALSE(original.empty());
  EXPECT_EQ(read_file(dir + "/replayed/odometry.csv"), original);
  // In lockstep: each tick once odometry has answered the last, as fast as
  // it goes; the same trace.
  const LaunchResult stepped =
      run_program({bin_path("ddsbot"), "replay", dir + "/rec/recording.mcap", "--lockstep",
                   "--domain", "135", "--trace-dir", dir + "/stepped"},
                  std::chrono::seconds(60));
  ASSERT_EQ(stepped.exit_code, 0) << stepped.text();
  EXPECT_EQ(read_file(dir + "/stepped/odometry.csv"), original);
  // A controller run again on its recorded inputs gives its recorded
  // commands: the trace holds each state's reference, measurement and volts.
  const LaunchResult controller = run_program(
      {bin_path("ddsbot"), "replay", dir + "/rec/recording.mcap", "--lockstep", "--services",
       "controller_left", "--topics",
       "ddsbot/wheel/left/state,ddsbot/wheel/left/setpoint,ddsbot/body/command", "--domain", "135",
       "--trace-dir", dir + "/controller"},
      std::chrono::seconds(60));
  ASSERT_EQ(controller.exit_code, 0) << controller.text();
  const std::string commands = read_file(dir + "/recorded/controller_left.csv");
  ASSERT_FALSE(commands.empty());
  EXPECT_EQ(read_file(dir + "/controller/controller_left.csv"), commands);
  // And what is not in the recording is refused before anything starts.
  const LaunchResult wrong = run_program({bin_path("ddsbot"), "replay", dir + "/rec/recording.mcap",
                                          "--services", "nobody", "--domain", "135"},
                                         std::chrono::seconds(30));
  EXPECT_EQ(wrong.exit_code, 2) << wrong.text();
}

TEST(RecordingMcap, RunRecordKeepsEveryRunAndRemovesTheOldestPastItsBudget) {
  const std::string dir = make_test_dir("mcap_run_record");
  // A 4 s run's folder holds about 0.22 MiB (its MCAP, TSV, MAT and config):
  // with a budget of 0.3 MiB the second run keeps the first, and the third,
  // finding 0.45 MiB, removes the oldest before it starts.
  const std::string config = write_graph(
      dir, "run: { duration_s: 4.0, record: " + dir + "/runs, record_budget_mib: 0.3 }\n" +
               default_services("on-failure", 0.2));
  std::vector<std::string> ids;
  for (int i = 0; i < 3; ++i) {
    const LaunchResult run = run_launch(config, 136, {}, std::chrono::seconds(60));
    ASSERT_EQ(run.exit_code, 0) << run.text();
    ids.push_back(run.summary["run_id"]);
    EXPECT_EQ(run.summary["recording"]["rows"], 401) << run.summary.dump();
  }
  std::set<std::string> kept;
  for (const auto& entry : fs::directory_iterator(dir + "/runs")) {
    kept.insert(entry.path().filename().string());
  }
  EXPECT_EQ(kept, (std::set<std::string>{ids[1], ids[2]}));
}

TEST(RecordingMcap, AWriteThatFailsMidRunStopsTheRecorderSayingWhyAndLeavesAReadableFile) {
  const std::string dir = make_test_dir("mcap_full");
  const std::string mcap = dir + "/rec/recording.mcap";
  // A file-size limit of 1 MiB on the whole graph (prlimit --fsize): the
  // recording reaches it a few simulated seconds in, and its next write
  // fails as on a full disk (EFBIG for ENOSPC).
  const LaunchResult run = run_launch_argv(
      {"/usr/bin/prlimit", "--fsize=1048576", bin_path("ddsbot"), "launch", source_path("config/sim.yaml"),
       "--domain", "137", "--duration", "600", "--out", dir + "/rec"},
      std::chrono::seconds(120));
  EXPECT_EQ(run.exit_code, 1) << run.text();
  const nlohmann::json recorder = run.service("recorder");
  ASSERT_TRUE(recorder.is_object()) << run.text();
  ASSERT_FALSE(recorder["exits"].empty()) << run.summary.dump();
  EXPECT_EQ(recorder["exits"][0]["code"], 3) << run.summary.dump();
  bool said = false;
  for (const auto& failure : run.summary["failures"]) {
    said = said || failure.get<std::string>().find("File too large") != std::string::npos;
  }
  EXPECT_TRUE(said) << run.summary["failures"].dump();
  const nlohmann::json cut = independent_reader({"stream", mcap});
  EXPECT_TRUE(cut["error"].is_null()) << cut.dump();
  EXPECT_GT(cut["topics"]["ddsbot/wheel/left/state"].get<int>(), 100) << cut.dump();
}

}  // namespace
}  // namespace ddsbot::testing
