#include "ddsbot_core/address.hpp"

namespace ddsbot::core {

namespace {

// A decimal number of 1 to `digits` digits, at most `high`; -1 if not.
int decimal(const std::string& text, std::size_t digits, int high) {
  if (text.empty() || text.size() > digits) return -1;
  int value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return -1;
    value = value * 10 + (c - '0');
  }
  return value <= high ? value : -1;
}

}  // namespace

bool is_ipv4(const std::string& text) {
  std::size_t start = 0;
  for (int part = 0; part < 4; ++part) {
    const std::size_t dot = part < 3 ? text.find('.', start) : text.size();
    if (dot == std::string::npos) return false;
    if (decimal(text.substr(start, dot - start), 3, 255) < 0) return false;
    start = dot + 1;
  }
  return true;
}

Ipv4Port parse_ipv4_port(const std::string& text) {
  Ipv4Port out;
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || !is_ipv4(text.substr(0, colon))) {
    out.problem = "expected IPv4:PORT such as 192.168.1.20:11811 (got '" + text + "')";
    return out;
  }
  const int port = decimal(text.substr(colon + 1), 5, 65535);
  if (port < 1) {
    out.problem = "the port must be 1-65535 (got '" + text.substr(colon + 1) + "')";
    return out;
  }
  out.address = text.substr(0, colon);
  out.port = port;
  return out;
}

}  // namespace ddsbot::core
