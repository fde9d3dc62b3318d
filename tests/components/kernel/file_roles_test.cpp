// No output onto an input or another output: by file identity, so ./x, x, links all count.
#include "components/kernel/file_roles.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "components/kernel/error.h"
#include "tests/support/run_helpers.h"

namespace tactus {
namespace {

std::string clash(const std::vector<FileRole>& inputs, const std::vector<FileRole>& outputs) {
  try {
    refuse_clobbering(inputs, outputs);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

class FileRoles : public testing::Test {
 protected:
  void SetUp() override {
    schedule_ = test::temp_path("run.yaml");
    std::ofstream(schedule_) << "run: {duration: 1 s}\n";
    dir_ = std::filesystem::path(schedule_).parent_path().string();
  }
  std::string schedule_, dir_;
};

TEST_F(FileRoles, AnOutputOntoAnInputIsRefusedWhateverThePathLooksLike) {
  const std::string link = test::temp_path("link.yaml"), hard = test::temp_path("hard.yaml");
  std::filesystem::create_symlink(schedule_, link);
  std::filesystem::create_hard_link(schedule_, hard);
  const std::string dotted = dir_ + "/./sub/../run.yaml";
  std::filesystem::create_directories(dir_ + "/sub");
  for (const std::string& out : {schedule_, link, hard, dotted})
    EXPECT_EQ(clash({{schedule_, "the schedule"}}, {{out, "the trace (--trace)"}}),
              out +
                  ": the trace (--trace) is the same file as the schedule; write it to another "
                  "path");
}

TEST_F(FileRoles, TwoOutputsOnOneFileAreRefusedEvenBeforeItExists) {
  const std::string a = test::temp_path("out.json");
  EXPECT_EQ(clash({}, {{a, "the summary (--summary)"}, {dir_ + "/sub/../out.json", "the trace"}}),
            dir_ +
                "/sub/../out.json: the trace and the summary (--summary) are the same file; "
                "give each its own path");
}

TEST_F(FileRoles, DifferentFilesAndCharacterDevicesAreFine) {
  EXPECT_EQ(clash({{schedule_, "the schedule"}}, {{test::temp_path("a.trace"), "the trace"},
                                                  {test::temp_path("b.json"), "the summary"},
                                                  {"/dev/null", "the checkpoint"},
                                                  {"/dev/null", "the video"}}),
            "");
}

}  // namespace
}  // namespace tactus
