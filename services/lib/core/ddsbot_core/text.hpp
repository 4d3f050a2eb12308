// Joining names for messages: the one join of the project.
#pragma once

#include <string>
#include <vector>

namespace ddsbot::core {

inline std::string join(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

}  // namespace ddsbot::core
