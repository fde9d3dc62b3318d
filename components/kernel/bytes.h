// Canonical little-endian byte streams: the one encoding used by trace, digest, journal,
// checkpoint and replay. Integers are little endian, floating point values their IEEE-754 bit
// patterns, lengths u32; nothing depends on struct layout or padding.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace tactus {

// A growable byte buffer for the hot path: appends are one capacity check and a memcpy, and
// growing never initialises bytes that are about to be written (std::vector would).
class Bytes {
 public:
  Bytes() = default;
  Bytes(const Bytes& o) { append(o.data(), o.size()); }
  Bytes& operator=(const Bytes& o) {
    if (this != &o) {
      clear();
      append(o.data(), o.size());
    }
    return *this;
  }
  Bytes(Bytes&&) noexcept = default;
  Bytes& operator=(Bytes&&) noexcept = default;

  void append(const void* p, size_t n) {
    if (n > cap_ - size_) grow(size_ + n);
    std::memcpy(buf_.get() + size_, p, n);
    size_ += n;
  }
  const uint8_t* data() const { return buf_.get(); }
  uint8_t* data() { return buf_.get(); }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { size_ = 0; }
  std::vector<uint8_t> to_vector() const { return {data(), data() + size_}; }
  friend bool operator==(const Bytes& a, const Bytes& b) {
    return a.size_ == b.size_ && (a.size_ == 0 || std::memcmp(a.data(), b.data(), a.size_) == 0);
  }

 private:
  void grow(size_t need) {
    size_t cap = cap_ < 64 ? 64 : cap_;
    while (cap < need) cap *= 2;
    auto fresh = std::make_unique_for_overwrite<uint8_t[]>(cap);
    if (size_ > 0) std::memcpy(fresh.get(), buf_.get(), size_);
    buf_ = std::move(fresh);
    cap_ = cap;
  }
  std::unique_ptr<uint8_t[]> buf_;
  size_t size_ = 0, cap_ = 0;
};

class ByteWriter {
 public:
  explicit ByteWriter(Bytes& out) : out_(out) {}
  template <class U>
  void le(U v) {
    static_assert(std::is_unsigned_v<U>);
    if constexpr (std::endian::native == std::endian::little) {
      out_.append(&v, sizeof(U));  // the same bytes, written at once
    } else {
      uint8_t b[sizeof(U)];
      for (size_t i = 0; i < sizeof(U); ++i) b[i] = static_cast<uint8_t>(v >> (8 * i));
      out_.append(b, sizeof(U));
    }
  }
  void u8(uint8_t v) { out_.append(&v, 1); }
  void u32(uint32_t v) { le(v); }
  void u64(uint64_t v) { le(v); }
  void i64(int64_t v) { le(static_cast<uint64_t>(v)); }
  void f64(double v) { le(std::bit_cast<uint64_t>(v)); }
  void bytes(const void* p, size_t n) { out_.append(p, n); }
  void str(std::string_view s) {
    u32(static_cast<uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  size_t size() const { return out_.size(); }

 private:
  Bytes& out_;
};

// Thrown when a byte stream ends early or holds an impossible value.
struct DecodeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ByteReader {
 public:
  ByteReader(const uint8_t* p, size_t n) : p_(p), n_(n) {}
  explicit ByteReader(const std::vector<uint8_t>& v) : ByteReader(v.data(), v.size()) {}
  explicit ByteReader(const Bytes& b) : ByteReader(b.data(), b.size()) {}
  explicit ByteReader(Bytes&&) = delete;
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
