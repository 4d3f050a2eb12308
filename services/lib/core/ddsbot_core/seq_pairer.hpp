// Pairs left and right samples that carry the same sequence number, in order.
// A sample whose partner never comes is dropped once a newer pair completes.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <utility>

#include "ddsbot_core/side.hpp"

namespace ddsbot::core {

template <typename Sample>
class SeqPairer {
 public:
  struct Pair {
    std::uint64_t seq;
    Sample left;
    Sample right;
  };

  void offer(Side side, std::uint64_t seq, const Sample& sample) {
    if (last_paired_ && seq <= *last_paired_) return;  // late or replayed
    pending_[side][seq] = sample;
    while (pending_[side].size() > kMaxPending) pending_[side].erase(pending_[side].begin());
  }

  // The oldest complete pair; older unmatched samples are discarded.
  std::optional<Pair> next() {
    auto& left = pending_[Side::left];
    auto& right = pending_[Side::right];
    for (auto it = left.begin(); it != left.end(); ++it) {
      auto match = right.find(it->first);
      if (match == right.end()) continue;
      Pair pair{it->first, it->second, match->second};
      last_paired_ = it->first;
      left.erase(left.begin(), std::next(it));
      right.erase(right.begin(), std::next(match));
      return pair;
    }
    return std::nullopt;
  }

  std::optional<std::uint64_t> last_paired() const { return last_paired_; }

  // Continues after `seq`, as if it had been paired: a resumed estimator
  // skips what its predecessor already did.
  void resume_after(std::uint64_t seq) {
    last_paired_ = seq;
    for (Side side : kSides) {
      auto& pending = pending_[side];
      pending.erase(pending.begin(), pending.upper_bound(seq));
    }
  }

 private:
  static constexpr std::size_t kMaxPending = 256;
  PerWheel<std::map<std::uint64_t, Sample>> pending_;
  std::optional<std::uint64_t> last_paired_;
};

}  // namespace ddsbot::core
