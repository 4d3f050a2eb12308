#include "sequence_tracker.hpp"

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

}  // namespace ddsbot::recorder
