// The record layer: every damage is reported with its byte offset; a file that ends after a
// whole record reads as ending there; only regular files are read.
#include "components/kernel/records.h"

#include <sys/stat.h>

#include <filesystem>
#include <functional>

#include <gtest/gtest.h>

#include "components/kernel/error.h"
#include "tests/support/record_files.h"
#include "tests/support/run_helpers.h"

namespace tactus {
namespace {

constexpr Magic kMagic = {'T', 'E', 'S', 'T', 'F', 'I', 'L', 'E'};

// A file of three records: 'a' "first", 'b' "second", 'c' "third".
std::string three_records() {
  const std::string path = test::temp_path("three.rec");
  OutputFile f(path, OutputFile::Mode::kWhole, "sample");
  RecordWriter w(f, kMagic, 7);
  for (const auto& [tag, text] : {std::pair{'a', "first"}, {'b', "second"}, {'c', "third"}}) {
    Bytes b;
    ByteWriter(b).bytes(text, std::char_traits<char>::length(text));
    w.write(static_cast<uint8_t>(tag), b);
  }
  f.close();
  return test::file_text(path);
}

RecordReader open_reader(const std::string& path) {
  return RecordReader(path, "sample", kMagic, 7, "write it again");
}

// Reads every record of `bytes`: the tags read, or the SpecError's message.
std::string read_all(const std::string& bytes) {
  const std::string path = test::temp_path("damaged.rec");
  test::write_bytes(path, bytes);
  try {
    RecordReader r(path, "sample", kMagic, 7, "write it again");
    std::string tags;
    uint8_t tag = 0;
    std::vector<uint8_t> body;
    while (r.next(tag, body)) tags += static_cast<char>(tag);
    return tags + " end at " + std::to_string(r.offset());
  } catch (const SpecError& e) {
    std::string m = e.what();
    return m.substr(m.find(": ") + 2);  // without the path
  }
}

TEST(Records, ReadBackWhole) {
  const std::string bytes = three_records();
  EXPECT_EQ(read_all(bytes), "abc end at " + std::to_string(bytes.size()));
}

TEST(Records, AFlippedBitAnywhereInARecordIsReportedAtThatRecordsOffset) {
  const std::string bytes = three_records();
  const auto at = test::record_offsets(bytes);
  ASSERT_EQ(at.size(), 3u);
  const std::string fails = "damaged sample: the record at byte offset " + std::to_string(at[1]);
  // The tag, the body, the check: each fails the check of the second record.
  for (const uint64_t offset : {at[1], at[1] + 5, at[1] + 7, at[2] - 1})
    EXPECT_EQ(read_all(test::flip_bit(bytes, offset)),
              fails + " fails its checksum: the file was changed after tactus wrote it")
        << "flipped at " << offset;
  // The length: the record claims more than the file holds.
  EXPECT_EQ(read_all(test::flip_bit(bytes, at[1] + 4, 7)),
            fails + " claims 2147483654 bytes, but the file ends " +
                std::to_string(bytes.size() - at[1] - 5) + " bytes after its head");
}

TEST(Records, ARemovedOrRepeatedRecordBreaksTheChain) {
  const std::string bytes = three_records();
  const auto at = test::record_offsets(bytes);
  const std::string removed = bytes.substr(0, at[1]) + bytes.substr(at[2]);
  EXPECT_EQ(read_all(removed), "damaged sample: the record at byte offset " +
                                   std::to_string(at[1]) +
                                   " fails its checksum: the file was changed after tactus "
                                   "wrote it");
  const std::string repeated = bytes.substr(0, at[2]) + bytes.substr(at[1]);
  EXPECT_EQ(read_all(repeated), "damaged sample: the record at byte offset " +
                                    std::to_string(at[2]) +
                                    " fails its checksum: the file was changed after tactus "
                                    "wrote it");
}

TEST(Records, AFileCutAfterARecordEndsThereOneCutInsideARecordIsDamaged) {
  const std::string bytes = three_records();
  const auto at = test::record_offsets(bytes);
  EXPECT_EQ(read_all(bytes.substr(0, at[2])), "ab end at " + std::to_string(at[2]));
  EXPECT_EQ(read_all(bytes.substr(0, at[2] + 3)), "damaged sample: the record at byte offset " +
                                                      std::to_string(at[2]) +
                                                      " is cut short: the file ends inside it");
  EXPECT_EQ(read_all(bytes.substr(0, bytes.size() - 1)),
            "damaged sample: the record at byte offset " + std::to_string(at[2]) +
                " claims 5 bytes, but the file ends 12 bytes after its head");
}

TEST(Records, OnlyARegularFileOfTheRightMagicAndVersionIsRead) {
  const std::string bytes = three_records();
  EXPECT_EQ(read_all(""), "is empty, not a tactus sample");
  EXPECT_EQ(read_all("TESTFIL"), "not a tactus sample (it does not start with \"TESTFILE\")");
  EXPECT_EQ(read_all("NOTATEST\x07\0\0\0"),
            "not a tactus sample (it does not start with \"TESTFILE\")");
  EXPECT_EQ(read_all(test::flip_bit(bytes, 8, 1)),
            "sample format version 5; this build reads version 7 only: write it again");
}

std::string open_message(const std::string& path) {
  try {
    open_reader(path);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(Records, ADeviceAFifoOrADirectoryIsRefusedWithoutReadingIt) {
  EXPECT_EQ(open_message("/dev/zero"),
            "/dev/zero: cannot open the sample: it is a character device, not a regular file");
  const std::string fifo = test::temp_path("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(open_message(fifo),
            fifo + ": cannot open the sample: it is a FIFO, not a regular file");
  const std::string dir = std::filesystem::path(fifo).parent_path().string();
  EXPECT_EQ(open_message(dir), dir + ": cannot open the sample: Is a directory");
  EXPECT_EQ(open_message(dir + "/missing"),
            dir + "/missing: cannot open the sample: No such file or directory");
}

}  // namespace
}  // namespace tactus
