// Input files are regular files of bounded size: a FIFO without a writer, /dev/zero or a
// directory is refused at once, with the reason, and never read.
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "components/kernel/error.h"
#include "components/kernel/input_file.h"
#include "components/kernel/schedule.h"
#include "tests/support/run_helpers.h"

namespace tactus::test {
namespace {

std::string read_error(const std::string& path, uint64_t max_bytes = kMaxTextInputBytes) {
  try {
    read_input_file(path, "schedule", max_bytes);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "(no SpecError)";
}

TEST(InputFile, ReadsARegularFileWhole) {
  const std::string p = temp_path("input_ok.yaml");
  std::ofstream(p) << "a: 1\n";
  EXPECT_EQ(read_input_file(p, "schedule", kMaxTextInputBytes), "a: 1\n");
  EXPECT_EQ(check_input_file(p, "schedule", kMaxTextInputBytes), 5u);
}

TEST(InputFile, RefusesAFifoWithoutOpeningIt) {
  const std::string p = temp_path("input_fifo");
  ::unlink(p.c_str());
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  EXPECT_EQ(read_error(p), p + ": cannot open schedule: it is a FIFO, not a regular file");
  ::unlink(p.c_str());
}

TEST(InputFile, RefusesDevicesAndDirectories) {
  EXPECT_EQ(read_error("/dev/zero"),
            "/dev/zero: cannot open schedule: it is a character device, not a regular file");
  EXPECT_EQ(read_error("/tmp"), "/tmp: cannot open schedule: Is a directory");
  EXPECT_EQ(read_error("/nonexistent/x.yaml"),
            "/nonexistent/x.yaml: cannot open schedule: No such file or directory");
}

TEST(InputFile, RefusesAFileAboveTheLimitFromItsSize) {
  const std::string p = temp_path("input_big.yaml");
  std::ofstream(p) << "0123456789";
  EXPECT_EQ(read_error(p, 9),
            p + ": cannot open schedule: it is too large (10 bytes; at most 9 bytes)");
  // A sparse file of 65 MiB: refused without reading it.
  ASSERT_EQ(::truncate(p.c_str(), (65 << 20)), 0);
  EXPECT_EQ(read_error(p),
            p + ": cannot open schedule: it is too large (68157440 bytes; at most 64 MiB)");
}

TEST(InputFile, SchedulesAreReadThroughIt) {
  try {
    load_schedule("/dev/zero");
    ADD_FAILURE() << "no SpecError";
  } catch (const SpecError& e) {
    EXPECT_STREQ(e.what(),
                 "/dev/zero: cannot open schedule: it is a character device, not a regular file");
  }
}

}  // namespace
}  // namespace tactus::test
