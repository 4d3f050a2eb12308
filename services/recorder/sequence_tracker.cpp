#include "sequence_tracker.hpp"

#include <algorithm>

namespace ddsbot::recorder {

SequenceTracker::Arrival SequenceTracker::on_seq(std::uint64_t seq, std::uint64_t writer) {
  if (!last_) {
    first_ = last_ = seq;
    writer_ = writer;
    ++received_;
    return Arrival::next;
  }
  if (seq <= *last_) {
    if (writer != writer_ && seq < *last_) {
      // Another writer counting from lower down: the source started again.
      writer_ = writer;
      last_ = seq;
      ++writer_restarts_;
      ++received_;
      return Arrival::writer_restart;
    }
    ++duplicates_;
    return Arrival::duplicate;
  }
  writer_ = writer;
  ++received_;
  const std::uint64_t expected = *last_ + 1;
  last_ = seq;
  if (seq == expected) return Arrival::next;
  gap_from_ = expected;
  gap_to_ = seq - 1;
  lost_ += static_cast<std::size_t>(seq - expected);
  return Arrival::gap;
}

std::size_t StateSequences::states_lost() const {
  std::size_t lost = 0;
  for (core::Side side : core::kSides) {
    lost += wheels_[side].lost();
    // Both wheels' numbers start at 0 in a run: a recorder there from the
    // first tick that first hears seq N has lost N states of each wheel.
    if (from_the_first_tick_ && wheels_[side].first()) {
      lost += static_cast<std::size_t>(*wheels_[side].first());
    }
  }
  return lost;
}

std::size_t StateSequences::duplicates() const {
  return wheels_[core::Side::left].duplicates() + wheels_[core::Side::right].duplicates();
}

std::size_t StateSequences::writer_restarts() const {
  return wheels_[core::Side::left].writer_restarts() +
         wheels_[core::Side::right].writer_restarts();
}

std::optional<std::uint64_t> StateSequences::first_seq() const {
  std::optional<std::uint64_t> first;
  for (core::Side side : core::kSides) {
    const auto f = wheels_[side].first();
    if (f && (!first || *f < *first)) first = f;
  }
  return first;
}

std::optional<std::uint64_t> StateSequences::recorded_through() const {
  const auto left = wheels_[core::Side::left].last();
  const auto right = wheels_[core::Side::right].last();
  if (!left || !right) return std::nullopt;
  return std::min(*left, *right);
}

}  // namespace ddsbot::recorder
