// RestartTracker: what the launcher does when a service exits on its own.
#include <gtest/gtest.h>

#include <csignal>
#include <string>

#include "ddsbot_config/config_loader.hpp"
#include "launch/restart_policy.hpp"

namespace {

using ddsbot::config::RestartPolicy;
using ddsbot::config::ServiceSpec;
using ddsbot::launcher::ExitInfo;
using ddsbot::launcher::RestartDecision;
using ddsbot::launcher::RestartTracker;

ServiceSpec spec(RestartPolicy policy, int max_restarts, double backoff_s) {
  ServiceSpec s;
  s.name = "controller_left";
  s.executable = "ddsbot-wheel-controller";
  s.restart = policy;
  s.max_restarts = max_restarts;
  s.backoff_s = backoff_s;
  return s;
}

const ExitInfo kCrash{false, 1};
const ExitInfo kKilled{true, SIGKILL};
const ExitInfo kClean{false, 0};

TEST(RestartTracker, NeverPolicyDoesNotRestart) {
  RestartTracker t(spec(RestartPolicy::never, 3, 0.2));
  const RestartDecision d = t.on_exit(kCrash);
  EXPECT_FALSE(d.restart);
  EXPECT_EQ(d.reason, "restart policy is 'never'");
  EXPECT_EQ(t.restarts(), 0);
}

TEST(RestartTracker, OnFailureBacksOffDoublingThenGivesUp) {
  RestartTracker t(spec(RestartPolicy::on_failure, 3, 0.2));
  // b, 2b, 4b with b = 0.2 s: 0.2, 0.4, 0.8 s.
  const double expected[] = {0.2, 0.4, 0.8};
  for (int i = 0; i < 3; ++i) {
    const RestartDecision d = t.on_exit(i == 1 ? kKilled : kCrash);  // a signal is a failure too
    EXPECT_TRUE(d.restart) << i;
    EXPECT_DOUBLE_EQ(d.delay_s, expected[i]) << i;
    EXPECT_EQ(t.restarts(), i + 1);
  }
  const RestartDecision fourth = t.on_exit(kCrash);
  EXPECT_FALSE(fourth.restart);
  EXPECT_EQ(fourth.reason, "gave up after 3 restarts");
  EXPECT_EQ(t.restarts(), 3);
  EXPECT_FALSE(t.on_exit(kCrash).restart);  // and stays given up
}

TEST(RestartTracker, CleanExitIsNotRestarted) {
  RestartTracker t(spec(RestartPolicy::on_failure, 3, 0.5));
  const RestartDecision d = t.on_exit(kClean);
  EXPECT_FALSE(d.restart);
  EXPECT_EQ(d.reason, "exited on its own");
  EXPECT_EQ(t.restarts(), 0);
  // A clean exit does not use up a restart: the next failure still waits b = 0.5 s.
  const RestartDecision crash = t.on_exit(kCrash);
  EXPECT_TRUE(crash.restart);
  EXPECT_DOUBLE_EQ(crash.delay_s, 0.5);
}

TEST(RestartTracker, ZeroMaxRestartsGivesUpAtOnce) {
  RestartTracker t(spec(RestartPolicy::on_failure, 0, 0.2));
  const RestartDecision d = t.on_exit(kCrash);
  EXPECT_FALSE(d.restart);
  EXPECT_EQ(d.reason, "gave up after 0 restarts");
}

TEST(RestartTracker, SimYamlControllersRestartOnFailure) {
  const ddsbot::config::Config config =
      ddsbot::config::load_config(DDSBOT_SOURCE_DIR "/config/sim.yaml");
  for (const ServiceSpec& s : config.services) {
    if (s.name != "controller_left") continue;
    // sim.yaml: restart on-failure, max_restarts 3, backoff_s 0.2.
    RestartTracker t(s);
    EXPECT_DOUBLE_EQ(t.on_exit(kCrash).delay_s, 0.2);
    EXPECT_DOUBLE_EQ(t.on_exit(kCrash).delay_s, 0.4);
    EXPECT_DOUBLE_EQ(t.on_exit(kCrash).delay_s, 0.8);
    EXPECT_FALSE(t.on_exit(kCrash).restart);
    return;
  }
  FAIL() << "controller_left not in sim.yaml";
}

TEST(ExitInfo, FailedAndDescribe) {
  EXPECT_FALSE(kClean.failed());
  EXPECT_TRUE(kCrash.failed());
  EXPECT_TRUE(kKilled.failed());
  EXPECT_EQ(kClean.describe(), "exited with code 0");
  EXPECT_EQ((ExitInfo{false, 127}).describe(), "exited with code 127");
  // glibc's strsignal texts in the C locale.
  EXPECT_EQ(kKilled.describe(), "killed by signal 9 (Killed)");
  EXPECT_EQ((ExitInfo{true, SIGTERM}).describe(), "killed by signal 15 (Terminated)");
  EXPECT_EQ((ExitInfo{true, SIGSEGV}).describe(), "killed by signal 11 (Segmentation fault)");
}

}  // namespace

namespace {

TEST(RestartTracker, ABadConfigurationIsNotRestarted) {
  // Exit code 2 is a bad configuration: a restart would fail the same way.
  RestartTracker t(spec(RestartPolicy::on_failure, 3, 0.2));
  const RestartDecision d = t.on_exit(ExitInfo{false, 2});
  EXPECT_FALSE(d.restart);
  EXPECT_EQ(d.reason, "bad configuration: it would fail the same way again");
  // A runtime failure (3) is restarted as usual.
  EXPECT_TRUE(t.on_exit(ExitInfo{false, 3}).restart);
}

TEST(ExitInfo, AServiceStoppedBySignalExitsWith128PlusIt) {
  const ExitInfo term{false, 128 + SIGTERM};
  EXPECT_TRUE(term.failed());  // unless the launcher sent it, it is a failure
  EXPECT_TRUE(term.stopped_by(SIGTERM));
  EXPECT_FALSE(term.stopped_by(SIGINT));
  EXPECT_FALSE((ExitInfo{true, SIGTERM}).stopped_by(SIGTERM));  // killed, not stopped
  EXPECT_EQ(term.describe(), "stopped on signal 15 (Terminated), exit code 143");
}

}  // namespace
