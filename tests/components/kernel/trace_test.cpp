// Trace files: read back what was written; a damaged one is refused with the offset; one that
// was cut off after a record reads up to there; another version is refused with what to do.
#include "components/kernel/trace.h"

#include <gtest/gtest.h>

#include "components/kernel/error.h"
#include "tests/support/record_files.h"
#include "tests/support/run_helpers.h"

namespace tactus {
namespace {

// A trace of one f64 port with `n` instants at 1, 2, ... ms, ended by 'E'.
std::string small_trace(int n) {
  const std::string path = test::temp_path("small.trace");
  TraceHeader h;
  h.schedule_file = "s.yaml";
  h.ports.push_back({"a.y", "f64", "f64", "V", ""});
  TraceWriter w(path, h);
  for (int i = 1; i <= n; ++i) {
    w.begin(Time{i * 1'000'000});
    const double v = i;
    Bytes b;
    ByteWriter(b).f64(v);
    w.value(0, b.data(), static_cast<uint32_t>(b.size()));
    w.end();
  }
  w.finish(42, static_cast<uint64_t>(n));
  return test::file_text(path);
}

struct Read {
  int instants = 0;
  std::optional<uint64_t> cut_off;
  bool footer = false;
  std::string error;
};

Read read_trace(const std::string& bytes) {
  const std::string path = test::temp_path("read.trace");
  test::write_bytes(path, bytes);
  Read out;
  try {
    TraceReader r(path);
    TraceInstant in;
    while (r.next(in)) ++out.instants;
    out.cut_off = r.cut_off();
    out.footer = r.footer().has_value();
  } catch (const SpecError& e) {
    out.error = std::string(e.what()).substr(path.size() + 2);
  }
  return out;
}

TEST(Trace, ReadsBackEveryInstantAndTheFooter) {
  const Read r = read_trace(small_trace(3));
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.instants, 3);
  EXPECT_TRUE(r.footer);
  EXPECT_FALSE(r.cut_off);
}

TEST(Trace, TheHeaderCarriesTheOverridesAndReadsWithoutThem) {
  const std::string path = test::temp_path("overrides.trace");
  for (const std::vector<std::string>& overrides :
       {std::vector<std::string>{}, {"a.gain=2", "world.scene.materials[skin].mu=0.8"}}) {
    TraceHeader h;
    h.ports.push_back({"a.y", "f64", "f64", "V", ""});
    h.overrides = overrides;
    TraceWriter(path, h).finish(1, 0);
    EXPECT_EQ(TraceReader(path).header().overrides, overrides);
  }
}

TEST(Trace, AFileCutAfterARecordIsCompleteUpToThatOffset) {
  const std::string bytes = small_trace(3);
  const auto at = test::record_offsets(bytes);
  ASSERT_EQ(at.size(), 5u);  // header, three instants, footer
  const Read r = read_trace(bytes.substr(0, at[3]));
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.instants, 2);
  EXPECT_FALSE(r.footer);
  EXPECT_EQ(r.cut_off, at[3]);
}

TEST(Trace, AFlippedBitIsReportedWithTheOffsetOfItsRecord) {
  const std::string bytes = small_trace(3);
  const auto at = test::record_offsets(bytes);
  EXPECT_EQ(read_trace(test::flip_bit(bytes, at[2] + 14, 3)).error,
            "damaged trace or journal: the record at byte offset " + std::to_string(at[2]) +
                " fails its checksum: the file was changed after tactus wrote it");
  EXPECT_EQ(read_trace(test::flip_bit(bytes, at[0] + 20)).error,
            "damaged trace or journal: the record at byte offset 12 fails its checksum: the file "
            "was changed after tactus wrote it");
}

TEST(Trace, NothingMayFollowTheEndRecord) {
  const std::string bytes = small_trace(2);
  const auto at = test::record_offsets(bytes);
  // The footer, then the header again: each record's own check holds, the chain does not.
  const std::string doubled = bytes + bytes.substr(at[0], at[1] - at[0]);
  EXPECT_EQ(read_trace(doubled).error,
            "damaged trace or journal: the record at byte offset " + std::to_string(bytes.size()) +
                " fails its checksum: the file was changed after tactus wrote it");
}

TEST(Trace, AVersionOneTraceIsRefusedWithHowToMakeItAgain) {
  std::string v1 = small_trace(1);
  v1[8] = 1;
  EXPECT_EQ(read_trace(v1).error,
            "trace or journal format version 1; this build reads version 2 only: record it again "
            "with this build (`tactus run ... --trace FILE` or --journal)");
}

}  // namespace
}  // namespace tactus
