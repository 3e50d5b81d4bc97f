// Byte encoding of job inputs and results for the executor (executor.hpp): numbers are copied
// bit for bit (so a double survives a trip between ranks exactly), strings and vectors carry
// their length. Both ends are the same program, so there is no versioning or byte swapping.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace demcal::ens {

// A job's input or result: raw bytes (a string only for its value semantics).
using Bytes = std::string;

class ByteWriter {
 public:
  template <class T>
  requires std::is_arithmetic_v<T> ByteWriter& put(T v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    out_.append(p, sizeof v);
    return *this;
  }
  ByteWriter& put(const std::string& s) {
    put<std::uint64_t>(s.size());
    out_.append(s);
    return *this;
  }
  template <class T>
  ByteWriter& put(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    for (const auto& x : v) put(x);
    return *this;
  }
  template <class K, class V>
  ByteWriter& put(const std::map<K, V>& m) {
    put<std::uint64_t>(m.size());
    for (const auto& [k, v] : m) put(k).put(v);
    return *this;
  }
  ByteWriter& put(bool b) { return put<std::uint8_t>(b ? 1 : 0); }
  // Without this a literal would convert to bool, not to std::string.
  ByteWriter& put(const char* s) { return put(std::string(s)); }
  const std::string& bytes() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

// Reads what a ByteWriter wrote, in the same order; throws std::runtime_error past the end.
class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : data_(bytes) {}

  template <class T>
  requires std::is_arithmetic_v<T>
  void get(T& v) {
    need(sizeof v);
    std::memcpy(&v, data_.data() + pos_, sizeof v);
    pos_ += sizeof v;
  }
  void get(bool& b) {
    std::uint8_t u = 0;
    get(u);
    b = u != 0;
  }
  void get(std::string& s) {
    const std::size_t n = length();
    need(n);
    s.assign(data_.data() + pos_, n);
    pos_ += n;
  }
  template <class T>
  void get(std::vector<T>& v) {
    v.resize(length());
    for (auto& x : v) {
      if constexpr (std::is_same_v<T, bool>) {
        bool b;
        get(b);
        x = b;
      } else {
        get(x);
      }
    }
  }
  template <class K, class V>
  void get(std::map<K, V>& m) {
    m.clear();
    for (std::size_t n = length(); n > 0; --n) {
      K k;
      V v;
      get(k);
      get(v);
      m.emplace(std::move(k), std::move(v));
    }
  }
  template <class T>
  T get() {
    T v{};
    get(v);
    return v;
  }
  bool done() const { return pos_ == data_.size(); }

 private:
  std::size_t length() {
    std::uint64_t n = 0;
    get(n);
    // Every element takes at least one byte: a larger count is a corrupt message.
    if (n > data_.size() - pos_) throw std::runtime_error("ens::ByteReader: bad length");
    return static_cast<std::size_t>(n);
  }
  void need(std::size_t n) const {
    if (n > data_.size() - pos_) throw std::runtime_error("ens::ByteReader: read past the end");
  }
  const std::string& data_;
  std::size_t pos_ = 0;
};

}  // namespace demcal::ens
