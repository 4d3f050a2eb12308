// One wheel's state sequence as it reaches the recorder, framework-free. A
// reliable reader gets each writer's samples in order, so what it can see is:
// the next sample; the same or an older one again (a lockstep re-send of an
// unanswered tick, or a writer's history replayed after rediscovery: a
// duplicate, dropped); a jump (samples lost for good: a gap); and another
// writer whose numbers start lower (a restarted plant: a writer restart).
// A board reset is none of these: the gateway continues the run's numbers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "ddsbot_core/side.hpp"

namespace ddsbot::recorder {

class SequenceTracker {
 public:
  enum class Arrival { next, duplicate, gap, writer_restart };

  // `writer` identifies the sample's DDS writer (any number that differs
  // between writers). The caller records the sample unless it is a duplicate.
  Arrival on_seq(std::uint64_t seq, std::uint64_t writer);

  std::size_t received() const { return received_; }
  std::size_t duplicates() const { return duplicates_; }
  std::size_t lost() const { return lost_; }  // numbers skipped, over every gap
  std::size_t writer_restarts() const { return writer_restarts_; }
  std::optional<std::uint64_t> first() const { return first_; }
  std::optional<std::uint64_t> last() const { return last_; }
  // The last gap's missing numbers, [from, to].
  std::uint64_t gap_from() const { return gap_from_; }
  std::uint64_t gap_to() const { return gap_to_; }

 private:
  std::size_t received_ = 0;
  std::size_t duplicates_ = 0;
  std::size_t lost_ = 0;
  std::size_t writer_restarts_ = 0;
  std::optional<std::uint64_t> first_;
  std::optional<std::uint64_t> last_;
  std::uint64_t writer_ = 0;
  std::uint64_t gap_from_ = 0;
  std::uint64_t gap_to_ = 0;
};

// Both wheels' state sequences of one run: what is lost (gaps, and a head
// that never came to a recorder there from the first tick), and how far
// both have got.
class StateSequences {
 public:
  // The recorder is part of the graph, so it was there before tick 0: states
  // before the first it got are lost (a restarted recorder). False for one
  // that joins a running graph (`ddsbot record`), which starts where it joins.
  explicit StateSequences(bool from_the_first_tick) : from_the_first_tick_(from_the_first_tick) {}

  SequenceTracker::Arrival on_state(core::Side side, std::uint64_t seq, std::uint64_t writer) {
    return wheels_[side].on_seq(seq, writer);
  }
  std::size_t states_lost() const;
  std::size_t duplicates() const;
  std::size_t writer_restarts() const;
  std::optional<std::uint64_t> first_seq() const;
  // The highest seq both wheels' states reached (what the lockstep clock may
  // run ahead of); nullopt until both have one.
  std::optional<std::uint64_t> recorded_through() const;
  const SequenceTracker& wheel(core::Side side) const { return wheels_[side]; }

 private:
  bool from_the_first_tick_;
  core::PerWheel<SequenceTracker> wheels_;
};

}  // namespace ddsbot::recorder
