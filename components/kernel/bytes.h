// Canonical little-endian byte streams: the one encoding used by trace, digest, journal,
// checkpoint and replay. Integers are little endian, floating point values their IEEE-754 bit
// patterns, lengths u32; nothing depends on struct layout or padding.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace tactus {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<uint8_t>& out) : out_(out) {}
  template <class U>
  void le(U v) {
    static_assert(std::is_unsigned_v<U>);
    const size_t n = out_.size();
    out_.resize(n + sizeof(U));
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(out_.data() + n, &v, sizeof(U));  // the same bytes, written at once
    } else {
      for (size_t i = 0; i < sizeof(U); ++i) out_[n + i] = static_cast<uint8_t>(v >> (8 * i));
    }
  }
  void u8(uint8_t v) { out_.push_back(v); }
  void u32(uint32_t v) { le(v); }
  void u64(uint64_t v) { le(v); }
  void i64(int64_t v) { le(static_cast<uint64_t>(v)); }
  void f64(double v) { le(std::bit_cast<uint64_t>(v)); }
  void bytes(const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    out_.insert(out_.end(), b, b + n);
  }
  void str(std::string_view s) {
    u32(static_cast<uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  size_t size() const { return out_.size(); }

 private:
  std::vector<uint8_t>& out_;
};

// Thrown when a byte stream ends early or holds an impossible value.
struct DecodeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ByteReader {
 public:
  ByteReader(const uint8_t* p, size_t n) : p_(p), n_(n) {}
  explicit ByteReader(const std::vector<uint8_t>& v) : ByteReader(v.data(), v.size()) {}
  // A reader does not own its bytes: reading a temporary would dangle.
  explicit ByteReader(std::vector<uint8_t>&&) = delete;
  template <class U>
  U le() {
    static_assert(std::is_unsigned_v<U>);
    need(sizeof(U));
    U v = 0;
    for (size_t i = 0; i < sizeof(U); ++i) v |= static_cast<U>(p_[pos_ + i]) << (8 * i);
    pos_ += sizeof(U);
    return v;
  }
  uint8_t u8() { return le<uint8_t>(); }
  uint32_t u32() { return le<uint32_t>(); }
  uint64_t u64() { return le<uint64_t>(); }
  int64_t i64() { return static_cast<int64_t>(le<uint64_t>()); }
  double f64() { return std::bit_cast<double>(le<uint64_t>()); }
  const uint8_t* bytes(size_t n) {
    need(n);
    const uint8_t* p = p_ + pos_;
    pos_ += n;
    return p;
  }
  std::string str() {
    const uint32_t n = u32();
    const auto* p = bytes(n);
    return std::string(reinterpret_cast<const char*>(p), n);
  }
  size_t remaining() const { return n_ - pos_; }
  bool at_end() const { return pos_ == n_; }

 private:
  void need(size_t k) const {
    if (n_ - pos_ < k)
      throw DecodeError("truncated data: needed " + std::to_string(k) + " more bytes, " +
                        std::to_string(n_ - pos_) + " left");
  }
  const uint8_t* p_;
  size_t n_, pos_ = 0;
};

}  // namespace tactus
