// `ddsbot teleop` in a real terminal: tmux runs the launcher in one window
// and teleop in another; keys go in with send-keys, the screen comes back
// with capture-pane, and the run's summary says where the robot went.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

namespace fs = std::filesystem;

std::string shell_output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  pclose(pipe);
  return out;
}

// Polls `condition` until it holds or `timeout` passes: an event with a timeout.
bool eventually(const std::function<bool()>& condition, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return condition();
}

class Tmux {
 public:
  explicit Tmux(std::string session) : session_(std::move(session)) {}
  ~Tmux() { std::system(("tmux kill-session -t " + session_ + " 2>/dev/null").c_str()); }
  void start(const std::string& window, const std::string& command) {
    const std::string verb = started_ ? "new-window -t " + session_ + " -n " + window
                                      : "new-session -d -s " + session_ + " -x 200 -y 30 -n " + window;
    started_ = true;
    ASSERT_EQ(std::system(("tmux " + verb + " '" + command + "; sleep 600'").c_str()), 0);
  }
  void keys(const std::string& window, const std::string& keys) {
    std::system(("tmux send-keys -t " + session_ + ":" + window + " " + keys).c_str());
  }
  std::string screen(const std::string& window) {
    return shell_output("tmux capture-pane -p -t " + session_ + ":" + window);
  }

 private:
  std::string session_;
  bool started_ = false;
};

TEST(Teleop, KeysInATerminalDriveTheRobotAndQuitStopsIt) {
  if (std::system("command -v tmux >/dev/null") != 0) GTEST_SKIP() << "tmux is not installed";
  const std::string dir = make_test_dir("teleop");
  const std::string config = write_graph(
      dir, "plant: { clock: realtime }\nrun: { duration_s: 0 }\n"
           "services:\n"
           "  - { name: plant, executable: ddsbot-plant, clock: true }\n"
           "  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left] }\n"
           "  - { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right] }\n"
           "  - { name: odometry, executable: ddsbot-odometry }\n");
  const std::string run_id = "teleop-test-" + std::to_string(getpid());
  Tmux tmux("ddsbot-teleop-" + std::to_string(getpid()));
  // The run registry in the test's own folder: teleop, told nothing, joins
  // the newest run there (this one), with its config and domain.
  const std::string env = "XDG_RUNTIME_DIR=" + dir + " ";
  tmux.start("run", env + bin_path("ddsbot") + " launch " + config + " --domain 151 --run-id " +
                        run_id + " --summary-json " + dir + "/summary.json");
  ASSERT_TRUE(eventually([&] { return fs::exists(dir + "/ddsbot-runs/" + run_id); }, std::chrono::seconds(30)))
      << tmux.screen("run");
  tmux.start("teleop", env + bin_path("ddsbot") + " teleop");
  ASSERT_TRUE(eventually([&] { return tmux.screen("teleop").find("| t ") != std::string::npos; },
                         std::chrono::seconds(60)))
      << tmux.screen("teleop") << tmux.screen("run");
  // Three steps of 0.05 m/s: 0.15 m/s asked; the P loop gives K*Kp/(1+K*Kp)
  // of it, 0.8148 * 0.15 = 0.122 m/s, on the odometry's line.
  tmux.keys("teleop", "w w w");
  EXPECT_TRUE(eventually([&] { return tmux.screen("teleop").find("command v +0.15 m/s") != std::string::npos; },
                         std::chrono::seconds(20)))
      << tmux.screen("teleop");
  EXPECT_TRUE(eventually([&] { return tmux.screen("teleop").find("odometry v +0.12 m/s") != std::string::npos; },
                         std::chrono::seconds(30)))
      << tmux.screen("teleop");
  // A second of message time at that speed (the run time teleop shows).
  const auto shown_time = [&] {
    const std::string screen = tmux.screen("teleop");
    const std::size_t at = screen.rfind("| t ");
    return at == std::string::npos ? -1.0 : std::atof(screen.c_str() + at + 4);
  };
  const double t0 = shown_time();
  EXPECT_TRUE(eventually([&] { return shown_time() >= t0 + 1.0; }, std::chrono::seconds(30)));
  // Space stops; q quits, sending 0.
  tmux.keys("teleop", "Space");
  EXPECT_TRUE(eventually([&] { return tmux.screen("teleop").find("command v +0.00 m/s") != std::string::npos; },
                         std::chrono::seconds(20)));
  tmux.keys("teleop", "q");
  tmux.keys("run", "C-c");
  ASSERT_TRUE(eventually([&] { return fs::exists(dir + "/summary.json") && fs::file_size(dir + "/summary.json") > 0; },
                         std::chrono::seconds(30)))
      << tmux.screen("run");
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_NE(tmux.screen("teleop").find("the newest run, " + run_id), std::string::npos) << tmux.screen("teleop");
  // The run's entry went with it.
  EXPECT_TRUE(eventually([&] { return !fs::exists(dir + "/ddsbot-runs/" + run_id); }, std::chrono::seconds(30)));
  // It went forward, and straight: some 0.122 m/s for about a second (less
  // the speed-up, and the status line it was timed by lags), heading about 0.
  EXPECT_GT(summary["pose"]["odometry"]["x_m"].get<double>(), 0.05)
      << summary.dump() << "\n" << tmux.screen("teleop") << "\n" << tmux.screen("run");
  // Straight: the wheels' travels differ by less than a tenth of the
  // distance, |phi| * b < 0.1 * x with b = 0.20 m (config/robot.yaml), so
  // |phi| < 0.5 * x: some 0.07 rad here. In real time on a loaded machine a
  // wheel's command now and then goes stale for a tick or two (0 V), which
  // turns the robot a little; a fixed 0.05 rad once failed at 0.055.
  const double x_m = summary["pose"]["odometry"]["x_m"].get<double>();
  EXPECT_LT(std::fabs(summary["pose"]["odometry"]["phi_rad"].get<double>()) * 0.20, 0.1 * x_m)
      << summary.dump();
}

}  // namespace
}  // namespace ddsbot::testing
