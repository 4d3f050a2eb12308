// The launcher's cleaner of what killed runs leave in /dev/shm, on a
// directory of its own laid out as Fast DDS 2.x lays /dev/shm out: a lock
// file some descriptor holds is a living process's; one nobody holds is a
// dead one's, and goes with its segment (and a port's semaphore).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "launch/shm_cleanup.hpp"

namespace {

namespace fs = std::filesystem;
using ddsbot::launcher::clean_fastdds_shm;

class ShmCleanup : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ddsbot_shm_cleanup_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    for (int fd : held_) close(fd);
    if (mapping_ != nullptr) munmap(mapping_, 1);
    fs::remove_all(dir_);
  }

  // A file made `age` ago.
  void make(const std::string& name, std::chrono::seconds age = std::chrono::seconds(10)) {
    std::ofstream(dir_ / name) << "x";
    fs::last_write_time(dir_ / name, fs::file_time_type::clock::now() - age);
  }
  // A living process's lock on `name`: its own open file, as Fast DDS's is.
  void hold(const std::string& name, int how) {
    const int fd = open((dir_ / name).c_str(), O_RDONLY);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(flock(fd, how | LOCK_NB), 0);
    held_.push_back(fd);
  }
  // A living process's mapping of `name`, as a writer to a port maps it.
  void map(const std::string& name) {
    const int fd = open((dir_ / name).c_str(), O_RDONLY);
    ASSERT_GE(fd, 0);
    mapping_ = mmap(nullptr, 1, PROT_READ, MAP_SHARED, fd, 0);
    close(fd);
    ASSERT_NE(mapping_, MAP_FAILED);
  }
  std::set<std::string> left() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.insert(entry.path().filename());
    return names;
  }

  fs::path dir_;
  std::vector<int> held_;
  void* mapping_ = nullptr;
};

TEST_F(ShmCleanup, RemovesWhatNobodyHoldsAndLeavesWhatALivingProcessHolds) {
  // A dead segment, a live one (its owner's exclusive lock).
  make("fastrtps_0123456789abcdef");
  make("fastrtps_0123456789abcdef_el");
  make("fastrtps_fedcba9876543210");
  make("fastrtps_fedcba9876543210_el");
  hold("fastrtps_fedcba9876543210_el", LOCK_EX);
  // A dead port with its semaphore, a live one.
  make("fastrtps_port7411");
  make("fastrtps_port7411_el");
  make("sem.fastrtps_port7411_mutex");
  make("fastrtps_port7413");
  make("fastrtps_port7413_el");
  make("sem.fastrtps_port7413_mutex");
  hold("fastrtps_port7413_el", LOCK_EX);
  // A shared port (shm's discovery port) that two readers hold, shared, and
  // a dead one: `fastdds shm clean` 2.9.1 would leave the dead one.
  make("fastrtps_port7650");
  make("fastrtps_port7650_sl");
  make("sem.fastrtps_port7650_mutex");
  hold("fastrtps_port7650_sl", LOCK_SH);
  hold("fastrtps_port7650_sl", LOCK_SH);
  make("fastrtps_port7900");
  make("fastrtps_port7900_sl");
  make("sem.fastrtps_port7900_mutex");
  // A dead listener's port whose lock a writer's test deleted: no lock left.
  // One nobody maps goes; one a living writer still maps stays.
  make("fastrtps_port8161");
  make("sem.fastrtps_port8161_mutex");
  make("fastrtps_port8163");
  make("sem.fastrtps_port8163_mutex");
  map("fastrtps_port8163");
  // What a segment or port already gone left: a free lock, a semaphore.
  make("fastrtps_port8165_el");
  make("sem.fastrtps_port8167_mutex");
  // Not Fast DDS's: left.
  make("someone_elses_el");

  const auto cleaned = clean_fastdds_shm(dir_.string());

  EXPECT_EQ(cleaned.problem, "");
  EXPECT_EQ(cleaned.zombie_segments, 1);     // 0123456789abcdef
  EXPECT_EQ(cleaned.zombie_ports, 3);        // 7411, 7900, 8161
  EXPECT_EQ(cleaned.stray_files, 2);         // 8165's lock, 8167's semaphore
  EXPECT_EQ(cleaned.in_use, 4);              // fedcba9876543210, 7413, 7650, 8163
  EXPECT_EQ(left(), (std::set<std::string>{
                        "fastrtps_fedcba9876543210", "fastrtps_fedcba9876543210_el",
                        "fastrtps_port7413", "fastrtps_port7413_el", "sem.fastrtps_port7413_mutex",
                        "fastrtps_port7650", "fastrtps_port7650_sl", "sem.fastrtps_port7650_mutex",
                        "fastrtps_port8163", "sem.fastrtps_port8163_mutex", "someone_elses_el"}));
  // What it found held it did not keep: the holders still hold alone, and a
  // second pass finds nothing more.
  const auto again = clean_fastdds_shm(dir_.string());
  EXPECT_EQ(again.zombie_segments + again.zombie_ports + again.stray_files, 0);
  EXPECT_EQ(again.in_use, 4);
}

TEST_F(ShmCleanup, LeavesFilesMadeWithinASecondThatTheirMakerMayNotHaveLockedYet) {
  make("fastrtps_0123456789abcdef", std::chrono::seconds(0));
  make("fastrtps_0123456789abcdef_el", std::chrono::seconds(0));
  make("fastrtps_port7411", std::chrono::seconds(0));
  const auto cleaned = clean_fastdds_shm(dir_.string());
  EXPECT_EQ(cleaned.zombie_segments + cleaned.zombie_ports + cleaned.stray_files, 0);
  EXPECT_EQ(left().size(), 3u);
}

// A killed port's file was written up to the kill; its lock was made with
// it, before the graph started: the lock's time is the one that counts.
TEST_F(ShmCleanup, AFileWrittenJustNowIsAsOldAsItsLock) {
  make("fastrtps_port7411", std::chrono::seconds(0));
  make("fastrtps_port7411_el");
  make("sem.fastrtps_port7411_mutex");
  const auto cleaned = clean_fastdds_shm(dir_.string());
  EXPECT_EQ(cleaned.zombie_ports, 1);
  EXPECT_TRUE(left().empty());
}

// A port a killed service had open is never removed by Fast DDS (it keeps a
// user for ever), and the run's end comes right after its last write. The
// cleaner says how long it must wait; at a run's end it waits that and
// cleans again. The port below was written 0.2 s ago, so at most 800 ms are
// left (ceil'd to whole ms; the time taken since counts against it).
TEST_F(ShmCleanup, AtARunsEndWhatWasLeftForItsAgeIsWaitedForAndRemoved) {
  make("fastrtps_port7411", std::chrono::seconds(0));
  fs::last_write_time(dir_ / "fastrtps_port7411",
                      fs::file_time_type::clock::now() - std::chrono::milliseconds(200));
  make("sem.fastrtps_port7411_mutex");
  make("fastrtps_0123456789abcdef");  // a dead segment with no lock: gone at once
  const auto first = clean_fastdds_shm(dir_.string());
  EXPECT_EQ(first.in_use, 1);
  EXPECT_EQ(first.young, 1);
  EXPECT_GT(first.young_for.count(), 0);
  EXPECT_LE(first.young_for.count(), 800);
  EXPECT_EQ(first.zombie_segments, 1);
  EXPECT_EQ(left(), (std::set<std::string>{"fastrtps_port7411", "sem.fastrtps_port7411_mutex"}));

  make("fastrtps_fedcba9876543210");
  const auto at_end = ddsbot::launcher::clean_fastdds_shm_at_end(dir_.string());
  EXPECT_EQ(at_end.zombie_ports, 1);
  EXPECT_EQ(at_end.zombie_segments, 1);  // of both passes
  EXPECT_EQ(at_end.in_use, 0);
  EXPECT_EQ(at_end.young, 0);
  EXPECT_TRUE(left().empty());
}

// What a living process maps is not waited for, young or not: at the end of
// one run, another's files are in use, and the run's end does not wait on them.
TEST_F(ShmCleanup, AtARunsEndWhatALivingProcessMapsIsNotWaitedFor) {
  make("fastrtps_port7411", std::chrono::seconds(0));
  map("fastrtps_port7411");
  const auto at_end = ddsbot::launcher::clean_fastdds_shm_at_end(dir_.string());
  EXPECT_EQ(at_end.in_use, 1);
  EXPECT_EQ(at_end.young, 0);
  EXPECT_EQ(at_end.young_for.count(), 0);
  EXPECT_EQ(left().size(), 1u);
}

TEST_F(ShmCleanup, SaysWhyWhenItCannotReadTheDirectory) {
  const auto cleaned = clean_fastdds_shm((dir_ / "absent").string());
  EXPECT_NE(cleaned.problem.find("absent"), std::string::npos) << cleaned.problem;
  EXPECT_EQ(cleaned.zombie_segments + cleaned.zombie_ports, 0);
}

}  // namespace
