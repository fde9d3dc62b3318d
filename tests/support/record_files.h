// Damaging files in the record format (kernel/records.h) on purpose, for integrity tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tactus::test {

// The byte offset of every record in the file `bytes` (after the 12-byte magic and version).
std::vector<uint64_t> record_offsets(const std::string& bytes);
// `bytes` with bit `bit` of byte `offset` flipped.
std::string flip_bit(std::string bytes, uint64_t offset, int bit = 0);
// Writes `bytes` to `path`.
void write_bytes(const std::string& path, const std::string& bytes);

}  // namespace tactus::test
