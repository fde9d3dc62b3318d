#include "tests/support/record_files.h"

#include <fstream>

namespace tactus::test {

std::vector<uint64_t> record_offsets(const std::string& bytes) {
  std::vector<uint64_t> v;
  for (uint64_t pos = 12; pos + 5 <= bytes.size();) {
    v.push_back(pos);
    uint64_t len = 0;
    for (int i = 0; i < 4; ++i)
      len |= static_cast<uint64_t>(static_cast<uint8_t>(bytes[pos + 1 + i])) << (8 * i);
    pos += 5 + len + 8;
  }
  return v;
}

std::string flip_bit(std::string bytes, uint64_t offset, int bit) {
  bytes[offset] = static_cast<char>(bytes[offset] ^ (1 << bit));
  return bytes;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace tactus::test
