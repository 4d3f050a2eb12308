// Which voltages go to the firmware, and when. Each wheel's controller
// answers each sample on its own; the firmware takes both PWMs in one frame.
// A command frame goes out as soon as both wheels have a command not sent
// yet, or, at the latest, `timeout` after the oldest sample still waiting
// for one, with what there is then.
//
// A wheel's command is used while the sample it answers is at most `timeout`
// older (message time) than the newest sample; after that the wheel gets
// 0 V, never its last voltage. At a long sample period that is the plain
// rule "answer this sample in time or 0 V"; at a short one, a command one or
// two samples late still counts, instead of zeroing a wheel that is merely
// slower than the period.
//
// No I/O and no clock: times are nanoseconds of any monotonic clock.
#pragma once

#include <cstdint>
#include <optional>

#include "ddsbot_core/side.hpp"

namespace ddsbot::gateway {

struct AssembledCommand {
  core::PerWheel<double> voltage_v;
  core::PerWheel<bool> zeroed;       // no usable command: 0 V
  std::uint32_t answers_fw_seq = 0;  // the oldest sample the voltages answer
  std::int64_t waited_since_ns = 0;  // the oldest waiting sample's publishing
  bool on_time() const { return !zeroed[core::Side::left] && !zeroed[core::Side::right]; }
};

class CommandAssembler {
 public:
  explicit CommandAssembler(std::int64_t timeout_ns) : timeout_ns_(timeout_ns) {}

  // A sample was published at `now_ns`, to be answered by its run seq.
  void on_sample(std::uint64_t seq, std::int64_t stamp_ns, std::uint32_t fw_seq,
                 std::int64_t now_ns);
  // A wheel's command, answering the sample `state_seq` stamped `stamp_ns`.
  void on_command(core::Side side, std::uint64_t state_seq, std::int64_t stamp_ns,
                  double voltage_v);
  // When take() will send at the latest, if anything waits.
  std::optional<std::int64_t> deadline_ns() const;
  // The command to send now, if one is due.
  std::optional<AssembledCommand> take(std::int64_t now_ns);

 private:
  struct Answer {
    std::uint64_t state_seq = 0;
    std::int64_t stamp_ns = 0;
    double voltage_v = 0.0;
    bool sent = true;  // nothing new to send
  };
  struct Sample {
    std::uint64_t seq = 0;
    std::int64_t stamp_ns = 0;
    std::uint32_t fw_seq = 0;
  };
  // The firmware numbers of the last few samples, to tell it which one a
  // command answers (run seqs and firmware seqs differ after a board reset).
  static constexpr std::size_t kHistory = 16;

  std::int64_t timeout_ns_;
  std::optional<Sample> newest_;
  std::optional<std::int64_t> waiting_since_ns_;  // a sample published since the last send
  core::PerWheel<std::optional<Answer>> answer_;
  Sample history_[kHistory]{};
};

}  // namespace ddsbot::gateway
