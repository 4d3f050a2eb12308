#include "ddsbot_node/run_id.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <random>

namespace ddsbot {

std::string new_run_id() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char when[32];
  std::strftime(when, sizeof when, "%Y%m%d-%H%M%S", &local);
  std::random_device random;
  char id[64];
  std::snprintf(id, sizeof id, "%s-%d-%04x", when, static_cast<int>(getpid()),
                static_cast<unsigned>(random() & 0xffffu));
  return id;
}

std::string check_run_id(const std::string& id) {
  if (id.empty()) return "must not be empty";
  if (id.size() > 64) return "must have at most 64 characters";
  const bool valid = std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
  return valid ? "" : "must contain only letters, digits, '_' and '-' (got '" + id + "')";
}

std::string partition_of(const std::string& run_id) {
  return run_id.empty() ? "" : "ddsbot-run-" + run_id;
}

}  // namespace ddsbot
