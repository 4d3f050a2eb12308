// What waits to be sent to one client: a bounded queue of frames. When it is
// full the oldest frame goes, counted, so that a client that reads slowly
// (or never) costs a fixed amount of memory and never holds back whoever
// fills the queue. Not thread-safe: its owner guards it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

namespace ddsbot::foxglove {

struct Frame {
  bool binary = false;
  std::string bytes;
  std::int64_t source_ns = 0;  // when its sample was written (wall clock, ns); 0: not a sample
};

class ClientQueue {
 public:
  explicit ClientQueue(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

  void push(Frame frame) {
    if (frames_.size() >= capacity_) {
      frames_.pop_front();
      ++dropped_;
    }
    frames_.push_back(std::move(frame));
  }
  bool empty() const { return frames_.empty(); }
  std::size_t size() const { return frames_.size(); }
  Frame pop() {
    Frame f = std::move(frames_.front());
    frames_.pop_front();
    return f;
  }
  std::uint64_t dropped() const { return dropped_; }

 private:
  std::size_t capacity_;
  std::deque<Frame> frames_;
  std::uint64_t dropped_ = 0;
};

}  // namespace ddsbot::foxglove
