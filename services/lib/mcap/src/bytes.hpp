// Little-endian fields as MCAP lays them out: integers, strings and byte
// arrays with a u32 length, maps with a u32 byte length.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "ddsbot_mcap/records.hpp"

namespace ddsbot::mcap::detail {

class Out {
 public:
  explicit Out(Bytes& into) : b_(into) {}
  void u8(std::uint8_t v) { b_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void raw(const std::uint8_t* p, std::size_t n) { b_.insert(b_.end(), p, p + n); }
  void string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  }
  void bytes32(const Bytes& v) {
    u32(static_cast<std::uint32_t>(v.size()));
    raw(v.data(), v.size());
  }
  void string_map(const StringMap& m) {
    Bytes body;
    Out o(body);
    for (const auto& [k, v] : m) {
      o.string(k);
      o.string(v);
    }
    bytes32(body);
  }
  std::size_t size() const { return b_.size(); }

 private:
  void le(std::uint64_t v, unsigned n) {
    for (unsigned i = 0; i < n; ++i) b_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  Bytes& b_;
};

// Reads one record's fields; running past its end throws, naming the field.
class In {
 public:
  In(const std::uint8_t* p, std::size_t n) : p_(p), n_(n) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1, "u8")); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2, "u16")); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4, "u32")); }
  std::uint64_t u64() { return le(8, "u64"); }
  std::string string() {
    const std::uint32_t n = u32();
    need(n, "string");
    std::string s(reinterpret_cast<const char*>(p_ + at_), n);
    at_ += n;
    return s;
  }
  Bytes bytes(std::uint64_t n) {
    need(n, "bytes");
    Bytes v(p_ + at_, p_ + at_ + n);
    at_ += n;
    return v;
  }
  Bytes bytes32() { return bytes(u32()); }
  StringMap string_map() {
    const std::uint32_t n = u32();
    need(n, "map");
    In inner(p_ + at_, n);
    at_ += n;
    StringMap m;
    while (!inner.done()) {
      std::string k = inner.string();
      m[k] = inner.string();
    }
    return m;
  }
  In sub(std::uint64_t n, const char* what) {
    need(n, what);
    In inner(p_ + at_, n);
    at_ += n;
    return inner;
  }
  const std::uint8_t* here() const { return p_ + at_; }
  std::size_t left() const { return n_ - at_; }
  bool done() const { return at_ >= n_; }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > n_ - at_) throw std::runtime_error(std::string("a ") + what + " runs past its record");
  }
  std::uint64_t le(std::size_t n, const char* what) {
    need(n, what);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p_[at_ + i]) << (8 * i);
    at_ += n;
    return v;
  }
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t at_ = 0;
};

}  // namespace ddsbot::mcap::detail
