// Checkpoint files: a flipped bit or a cut is refused with the byte offset, never resumed.
#include "components/kernel/checkpoint.h"

#include <gtest/gtest.h>

#include "components/kernel/executor.h"
#include "tests/support/record_files.h"
#include "tests/support/run_helpers.h"

namespace tactus {
namespace {

// The checkpoint of the demo at 1 s: its bytes.
std::string demo_checkpoint() {
  System sys =
      elaborate(load_schedule(test::source_path("schedules/demo.yaml")), test::test_registry());
  Executor ex(sys, {"", "test", nullptr});
  ex.initialize();
  ex.run_until(Time{1'000'000'000});
  const std::string path = test::temp_path("demo.ckpt");
  OutputFile out(path, OutputFile::Mode::kWhole, "checkpoint");
  write_checkpoint(out, ex.checkpoint());
  return test::file_text(path);
}

std::string read_error(const std::string& bytes) {
  const std::string path = test::temp_path("read.ckpt");
  test::write_bytes(path, bytes);
  try {
    read_checkpoint(path);
  } catch (const SpecError& e) {
    return std::string(e.what()).substr(path.size() + 2);
  }
  return "";
}

TEST(Checkpoint, ReadsBackWhole) {
  EXPECT_EQ(read_error(demo_checkpoint()), "");
}

TEST(Checkpoint, AFlippedBitInAnInstanceIsRefusedWithItsOffset) {
  const std::string bytes = demo_checkpoint();
  const auto at = test::record_offsets(bytes);
  ASSERT_EQ(at.size(), 1u + 8u + 2u);  // the run, the demo's eight instances, events, checker
  EXPECT_EQ(read_error(test::flip_bit(bytes, at[3] + 9)),
            "damaged checkpoint: the record at byte offset " + std::to_string(at[3]) +
                " fails its checksum: the file was changed after tactus wrote it");
}

TEST(Checkpoint, ACutCheckpointIsRefused) {
  const std::string bytes = demo_checkpoint();
  const auto at = test::record_offsets(bytes);
  EXPECT_EQ(read_error(bytes.substr(0, at.back())),
            "damaged checkpoint: the record at byte offset " + std::to_string(at.back()) +
                " is missing: the file ends before the expectations");
  EXPECT_EQ(read_error(bytes.substr(0, at[5])),
            "damaged checkpoint: the record at byte offset " + std::to_string(at[5]) +
                " is missing: the file ends before instance 5 of 8");
}

}  // namespace
}  // namespace tactus
