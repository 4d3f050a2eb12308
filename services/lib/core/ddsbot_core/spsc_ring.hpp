// A fixed-size queue between one producer thread and one consumer thread
// that takes no lock: a producer at real-time priority (the simulated Uno)
// never waits for a consumer that the scheduler has set aside, which a mutex
// would make it do (priority inversion: a second-long stall was seen).
// Full, it drops the new item and counts it: a slow consumer never blocks the
// producer.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace ddsbot::core {

template <typename T, std::size_t Capacity>
class SpscRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "a power of two");

 public:
  // Producer only. False (and counted) when full.
  bool push(const T& item) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == Capacity) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    items_[head & (Capacity - 1)] = item;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer only.
  std::optional<T> pop() {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return std::nullopt;
    T item = items_[tail & (Capacity - 1)];
    tail_.store(tail + 1, std::memory_order_release);
    return item;
  }

  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  std::array<T, Capacity> items_{};
  std::atomic<std::size_t> head_{0};  // next to write
  std::atomic<std::size_t> tail_{0};  // next to read
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace ddsbot::core
