#pragma once

#include <array>
#include <cstddef>

namespace ddsbot::core {

enum class Side { left = 0, right = 1 };

inline constexpr std::array<Side, 2> kSides{Side::left, Side::right};

inline constexpr std::size_t index(Side side) { return static_cast<std::size_t>(side); }
inline constexpr const char* name(Side side) { return side == Side::left ? "left" : "right"; }

// Per-wheel storage indexed by Side.
template <typename T>
struct PerWheel {
  using Element = T;
  std::array<T, 2> values{};
  T& operator[](Side side) { return values[index(side)]; }
  const T& operator[](Side side) const { return values[index(side)]; }
};

}  // namespace ddsbot::core
