// OutputFile: write errors name the file; records mode keeps whole records; whole mode is
// whole or absent.
#include "components/kernel/output_file.h"

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "components/kernel/error.h"
#include "tests/support/run_helpers.h"

namespace tactus {
namespace {

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A process-wide file size limit (a disk that fills at `bytes`), undone at the end of scope.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG
    rlimit r = saved_;
    r.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  void (*old_handler_)(int);
};

// The test's own temporary folder.
std::string temp_dir() {
  return std::filesystem::path(test::temp_path("x")).parent_path().string();
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFile, AFullDeviceIsAnErrorNamingTheFileInBothModes) {
  EXPECT_EQ(message_of([] {
              OutputFile f("/dev/full", OutputFile::Mode::kRecords, "trace");
              f.append("record");
              f.end_record(true);
            }),
            "cannot write the trace /dev/full: No space left on device");
  EXPECT_EQ(message_of([] {
              OutputFile f("/dev/full", OutputFile::Mode::kWhole, "summary");
              f.append("{}\n");
              f.close();
            }),
            "cannot write the summary /dev/full: No space left on device");
}

TEST(OutputFile, AFullDiskCutsARecordsFileBackToItsLastWholeRecord) {
  const std::string path = test::temp_path("cut.trace");
  const std::string record(30, 'r');
  std::string message;
  {
    OutputFile f(path, OutputFile::Mode::kRecords, "trace");
    FileSizeLimit limit(100);
    for (int i = 0; i < 4; ++i) {
      f.append(record);
      f.end_record();  // buffered: all four are written out at once, and the write fails
    }
    message = message_of([&] { f.close(); });
  }
  EXPECT_EQ(message, "cannot write the trace " + path + ": File too large");
  EXPECT_EQ(std::filesystem::file_size(path), 90u);  // three whole records of 30 bytes
}

TEST(OutputFile, AWholeFileReplacesTheOldOneOnlyWhenClosed) {
  const std::string path = test::temp_path("summary.json");
  write_file(path, "old\n");
  {
    OutputFile f(path, OutputFile::Mode::kWhole, "summary");
    f.append("new\n");
    f.end_record(true);
    EXPECT_EQ(test::file_text(path), "old\n");
    f.close();
  }
  EXPECT_EQ(test::file_text(path), "new\n");
  {
    OutputFile f(path, OutputFile::Mode::kWhole, "summary");
    f.append("never closed\n");
  }
  EXPECT_EQ(test::file_text(path), "new\n");
  for (const auto& e : std::filesystem::directory_iterator(temp_dir()))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "left behind: " << e.path();
}

TEST(OutputFile, AWholeFileThroughASymbolicLinkReplacesTheFileItLinksTo) {
  const std::string file = test::temp_path("real.json"), link = test::temp_path("link.json");
  write_file(file, "old\n");
  std::filesystem::create_symlink(file, link);
  OutputFile f(link, OutputFile::Mode::kWhole, "summary");
  f.append("new\n");
  f.close();
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(test::file_text(file), "new\n");
}

TEST(OutputFile, ADirectoryCannotBeCreatedAsAFile) {
  const std::string dir = temp_dir();
  for (const auto mode : {OutputFile::Mode::kRecords, OutputFile::Mode::kWhole})
    EXPECT_EQ(message_of([&] { OutputFile f(dir, mode, "trace"); }),
              dir + ": cannot create trace file: Is a directory");
}

TEST(OutputFile, MissingFoldersAreCreated) {
  const std::string path = test::temp_path("a/b/c.trace");
  OutputFile f(path, OutputFile::Mode::kRecords, "trace");
  f.close();
  EXPECT_TRUE(std::filesystem::is_regular_file(path));
}

}  // namespace
}  // namespace tactus
