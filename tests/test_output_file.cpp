// io/output_file.hpp: result files appear complete or not at all, and a destination that
// cannot take a file is refused up front with a message that names it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "io/output_file.hpp"

namespace girdle {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("girdle_output_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "(no OutputError)";
}

TEST(OutputFile, WritesAtomicallyAndLeavesNoPartialFile) {
  TempDir d;
  const fs::path f = d.path / "summary.json";
  writeFileAtomically(f, "{}\n");
  EXPECT_EQ(slurp(f), "{}\n");
  writeFileAtomically(f, "{\"a\": 1}\n");  // replaces
  EXPECT_EQ(slurp(f), "{\"a\": 1}\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d.path)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(OutputFile, RefusesWhatCannotTakeAFile) {
  TempDir d;
  const fs::path file = d.path / "a_file";
  writeFileAtomically(file, "x");
  EXPECT_NO_THROW(requireWritableFile(d.path / "new.sto"));
  EXPECT_FALSE(fs::exists(d.path / "new.sto"));  // the check writes nothing that stays
  EXPECT_NE(messageOf([&] { requireWritableFile(file / "x.sto"); }).find("(it is a file)"), std::string::npos);
  EXPECT_NE(messageOf([&] { requireWritableFile(d.path / "missing" / "x.sto"); }).find("no folder"), std::string::npos);
  EXPECT_NE(messageOf([&] { requireWritableFile(d.path); }).find("it is a folder"), std::string::npos);
  EXPECT_NE(messageOf([&] { requireWritableFolder(file / "sub"); }).find("cannot write to the output folder"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { writeFileAtomically(d.path / "missing" / "x.csv", "x"); }).find("x.csv"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(d.path / "missing"));
  requireWritableFolder(d.path / "made" / "here");
  EXPECT_TRUE(fs::is_directory(d.path / "made" / "here"));
}

}  // namespace
}  // namespace girdle
