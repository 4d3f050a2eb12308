// A run's results belong to it alone: two graphs on one domain do not touch
// each other, a second plant in the same run is caught, a clock that stops
// early or dies at its end is a failure, and pausing the whole graph is not.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

// A step long enough that the run is cut short first.
const char* const kLongStep = R"(
scenario:
  segments:
    - { type: step, duration_s: 600.0, velocity_rad_s: 1.0 }
)";
const char* const kTraces[] = {"plant", "controller_left", "controller_right", "odometry"};

TEST(TwoGraphs, OnOneDomainAtOnceBothAreExact) {
  const std::string dir = make_test_dir("two_graphs");
  const std::string config = write_graph(dir, kNoisyLockstepPath + default_services("never", 0.2));
  const auto launch = [&](const std::string& name, int domain) {
    return run_launch(config, domain, {"--duration", "3", "--trace-dir", dir + "/" + name},
                      std::chrono::seconds(90));
  };
  const LaunchResult solo = launch("solo", 150);
  ASSERT_EQ(solo.exit_code, 0) << solo.text();
  // Both on domain 151, at the same time: each run is its own DDS partition.
  LaunchResult second;
  std::thread other([&] { second = launch("b", 151); });
  const LaunchResult first = launch("a", 151);
  other.join();
  ASSERT_EQ(first.exit_code, 0) << first.text();
  ASSERT_EQ(second.exit_code, 0) << second.text();
  for (const char* trace : kTraces) {
    const std::string expected = read_file(dir + "/solo/" + trace + ".csv");
    ASSERT_GT(expected.size(), 1000u) << trace;
    EXPECT_EQ(read_file(dir + "/a/" + std::string(trace) + ".csv"), expected) << trace;
    EXPECT_EQ(read_file(dir + "/b/" + std::string(trace) + ".csv"), expected) << trace;
  }
  // The summaries agree with the solo run's step window.
  for (const LaunchResult* run : std::vector<const LaunchResult*>{&first, &second}) {
    EXPECT_EQ(run->verdict(), "complete") << run->text();
    EXPECT_FALSE(run->summary["run_id"].get<std::string>().empty()) << run->text();
  }
  RecordProperty("solo_summary", solo.text().substr(solo.text().find("== ddsbot run summary")));
}

TEST(TwoGraphs, TwoPlantsInOneRunAreCaught) {
  // The same run id twice: one partition, two plants writing the wheel states.
  const std::string dir = make_test_dir("two_plants");
  const std::string config = write_graph(dir, kLongStep + default_services("never", 0.2));
  const auto launch = [&] {
    return run_launch(config, 152, {"--duration", "600", "--run-id", "shared"},
                      std::chrono::seconds(90));
  };
  LaunchResult second;
  std::thread other([&] { second = launch(); });
  const LaunchResult first = launch();
  other.join();
  for (const LaunchResult* run : std::vector<const LaunchResult*>{&first, &second}) {
    EXPECT_EQ(run->exit_code, 1) << run->text();
    EXPECT_TRUE(run->has_problem("two plants or gateways in one graph?")) << run->text();
  }
}

TEST(ClockStopped, BySomeoneElsesSignalIsAFailedRun) {
  const std::string dir = make_test_dir("clock_stopped");
  const std::string config = write_graph(dir, kLongStep + default_services("never", 0.2));
  // SIGTERM from someone other than the launcher.
  const LaunchResult run = run_launch(config, 153, {"--duration", "10"}, std::chrono::seconds(60),
                                      signal_service_at("plant", "[plant] t=2.0 s", SIGTERM));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  const nlohmann::json plant = run.service("plant");
  ASSERT_TRUE(plant.is_object()) << run.text();
  EXPECT_EQ(plant["exits"][0]["code"], 128 + SIGTERM);
  EXPECT_FALSE(plant["exits"][0]["while_stopping"].get<bool>());
  EXPECT_TRUE(run.has_problem("plant was stopped by a signal the launcher did not send"))
      << run.text();
  EXPECT_TRUE(run.has_problem("the run did not reach its end")) << run.text();
  EXPECT_EQ(run.verdict(), "failed") << run.text();
}

TEST(ClockKilled, AtItsEndIsAFailedRun) {
  // The plant writes FINISHED, then its report ("finished at ..."), then
  // waits for FINISHED to be acknowledged. The launcher stops the others on
  // FINISHED and leaves the clock to end on its own: killed then, it has not
  // ended well, and the run must not be called complete.
  const std::string dir = make_test_dir("clock_killed_at_end");
  const std::string config = write_graph(dir, default_services("never", 0.2));
  const LaunchResult run = run_launch(config, 214, {"--duration", "2"}, std::chrono::seconds(60),
                                      kill_service_at("plant", "[plant] finished at t="));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_EQ(run.verdict(), "failed") << run.text();
  const nlohmann::json plant = run.service("plant");
  ASSERT_TRUE(plant.is_object()) << run.text();
  ASSERT_EQ(plant["exits"].size(), 1u) << run.text();
  EXPECT_TRUE(plant["exits"][0]["signaled"].get<bool>()) << run.text();
  EXPECT_EQ(plant["exits"][0]["code"], SIGKILL) << run.text();
  // The launcher did not stop it: whichever it saw first, FINISHED or the
  // death, the clock's exit is its own.
  EXPECT_FALSE(plant["exits"][0]["while_stopping"].get<bool>()) << run.text();
  EXPECT_FALSE(run.summary["problems"].empty()) << run.text();
}

TEST(ClockFinished, TheOthersAreStoppedAndTheClockEndsOnItsOwn) {
  const std::string dir = make_test_dir("clock_finished");
  const std::string config = write_graph(dir, default_services("never", 0.2));
  const LaunchResult run = run_launch(config, 215, {"--duration", "2"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 0) << run.text();
  EXPECT_EQ(run.verdict(), "complete") << run.text();
  for (const auto& service : run.summary["services"]) {
    ASSERT_EQ(service["exits"].size(), 1u) << service.dump();
    const auto& exit = service["exits"][0];
    EXPECT_FALSE(exit["signaled"].get<bool>()) << service.dump();
    if (service["name"] == "plant") {
      EXPECT_EQ(exit["code"], 0) << service.dump();
      EXPECT_FALSE(exit["while_stopping"].get<bool>()) << service.dump();
    } else {
      EXPECT_EQ(exit["code"], 128 + SIGTERM) << service.dump();
      EXPECT_TRUE(exit["while_stopping"].get<bool>()) << service.dump();
    }
  }
  EXPECT_TRUE(run.summary["problems"].empty()) << run.text();
}

TEST(Pause, OfTheWholeGraphLongerThanTheTimeoutChangesNothing) {
  // Ctrl-Z stops every process; fg continues them, in no particular order.
  // Here: all stopped for 6 s against the default 5 s lockstep timeout, then
  // the plant continued 200 ms before the rest. The stop is the stimulus, so
  // it is timed. It outlasts the 2 s discovery lease too: the participants
  // forget and find each other again, and the samples come again from the
  // writers' history; every reader takes a replay for what it is.
  const std::string dir = make_test_dir("pause");
  const std::string config =
      write_graph(dir, std::string("plant: { clock: lockstep, lockstep_timeout_s: 5.0 }\n") +
                           kLongStep + default_services("never", 0.2));
  const LaunchResult reference =
      run_launch(config, 154, {"--duration", "4", "--trace-dir", dir + "/reference"},
                 std::chrono::seconds(60));
  ASSERT_EQ(reference.exit_code, 0) << reference.text();
  const LaunchResult run = run_launch(
      config, 154, {"--duration", "4", "--trace-dir", dir + "/paused"}, std::chrono::seconds(60),
      [done = false](const std::string& line, pid_t launcher,
                     const std::map<std::string, std::vector<pid_t>>& pids) mutable {
        if (done || line.find("[plant] t=2.0 s") == std::string::npos) return;
        done = true;
        kill(launcher, SIGSTOP);
        for (const auto& [service, list] : pids) kill(list.back(), SIGSTOP);
        std::this_thread::sleep_for(std::chrono::seconds(6));
        kill(pids.at("plant").back(), SIGCONT);
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        for (const auto& [service, list] : pids) kill(list.back(), SIGCONT);
        kill(launcher, SIGCONT);
      });
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 0) << run.text();
  EXPECT_EQ(run.verdict(), "complete") << run.text();
  EXPECT_TRUE(run.summary["problems"].empty()) << run.text();
  for (const char* trace : kTraces) {
    EXPECT_EQ(read_file(dir + "/paused/" + std::string(trace) + ".csv"),
              read_file(dir + "/reference/" + std::string(trace) + ".csv"))
        << trace << " differs after the pause";
  }
}

}  // namespace
}  // namespace ddsbot::testing
