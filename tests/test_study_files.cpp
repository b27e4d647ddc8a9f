// The plumbing of a study run: SHA-256, CSV quoting, shards and the solve arguments of a subject.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "study/sha256.hpp"
#include "study/study_plan.hpp"
#include "study/study_run.hpp"
#include "study/subject_result.hpp"
#include "study/text_table.hpp"

using namespace girdle::study;

TEST(StudyFiles, Sha256KnownVectors) {
  // FIPS 180-4 examples, and a message that needs a second padding block (56 bytes).
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(StudyFiles, CsvQuotesFieldsWithCommasAndRoundTrips) {
  TextTable t;
  t.header = {"subject", "--disable", "note"};
  t.rows = {{"s1", "SUPR,INFR", "say \"hi\""}, {"s2", "", "two\nlines"}};
  const std::string csv = toCsv(t);
  EXPECT_NE(csv.find("\"SUPR,INFR\""), std::string::npos);
  const TextTable back = parseCsv(csv, "x.csv");
  EXPECT_EQ(back.header, t.header);
  EXPECT_EQ(back.rows, t.rows);
  EXPECT_THROW(parseCsv("a,b\n1,2,3\n", "x.csv"), StudyError);
  EXPECT_EQ(formatValue(-0.0), "0");
  EXPECT_EQ(formatValue(1.0 / 3.0), "0.3333333333");
}

TEST(StudyFiles, ShardsCoverEverySubjectOnce) {
  for (int n : {1, 4, 7, 1000, 1003})
    for (int shards : {1, 2, 3, 4, 1001}) {
      if (shards > n) continue;
      int next = 0;
      for (int k = 0; k < shards; ++k) {
        const auto [first, last] = shardRange(n, k, shards);
        EXPECT_EQ(first, next);
        EXPECT_GE(last - first, n / shards);
        EXPECT_LE(last - first, n / shards + 1);
        next = last;
      }
      EXPECT_EQ(next, n);
    }
}

TEST(StudyFiles, SettingsBecomeSolveArguments) {
  const std::vector<std::string> args = solveArguments({{"height_m", "1.75"},
                                                        {"--body-mass-kg", "70"},
                                                        {"--no-stability", "true"},
                                                        {"--no-passive", "false"},
                                                        {"weaken.SUPR", "0.5"}});
  EXPECT_EQ(args, (std::vector<std::string>{"--set", "height_m=1.75", "--body-mass-kg", "70", "--no-stability", "--set",
                                            "weaken.SUPR=0.5"}));
}

TEST(StudyFiles, SubjectTableRoundTrips) {
  StudySpec spec;
  spec.motions = {"abduction", "/m/abd.sto"};
  spec.settings = {{"--body-mass-kg", "79"}};
  spec.variants = {{"intact", {}}, {"", {{"--disable", "SUPR,INFR"}, {"--body-mass-kg", "60"}}}};
  const auto subjects = planSubjects(spec);
  ASSERT_EQ(subjects.size(), 4u);
  EXPECT_EQ(subjects[0].id, "intact-m1");
  EXPECT_EQ(subjects[3].id, "v0002-m2");
  EXPECT_EQ(subjects[3].motion, "/m/abd.sto");
  // The subject's own value replaces the common one.
  EXPECT_EQ(subjects[2].settings, (std::vector<Setting>{{"--body-mass-kg", "60"}, {"--disable", "SUPR,INFR"}}));
  const TextTable t = subjectTable(subjects);
  const auto back = subjectsFromTable(parseCsv(toCsv(t), "s.csv"), "s.csv");
  ASSERT_EQ(back.size(), subjects.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].id, subjects[i].id);
    EXPECT_EQ(back[i].motion, subjects[i].motion);
    EXPECT_EQ(back[i].settings, subjects[i].settings);
  }
}

// A subject's status follows what girdle verifies (study/subject_result.hpp): exit 0 with a
// summary saying "acceptable" is a result with a note; exit 3 reads the summary's status.
TEST(StudyFiles, SolveOutcomesAreClassifiedByWhatGirdleChecks) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "girdle_classify_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto withStatus = [&](const std::string& status) {
    std::ofstream(dir / "summary.json") << "{\"status\": \"" << status << "\"}\n";
  };
  withStatus("optimal");
  EXPECT_EQ(girdle::study::classifySolve(0, false, 60.0, dir, dir / "log").status, "ok");
  withStatus("acceptable");
  const girdle::study::SubjectOutcome a = girdle::study::classifySolve(0, false, 60.0, dir, dir / "log");
  EXPECT_EQ(a.status, "acceptable");
  EXPECT_NE(a.message.find("girdle's checks pass"), std::string::npos) << a.message;
  EXPECT_EQ(girdle::study::classifySolve(3, false, 60.0, dir, dir / "log").status, "failed");  // a failed frame
  withStatus("infeasible");
  EXPECT_EQ(girdle::study::classifySolve(3, false, 60.0, dir, dir / "log").status, "infeasible");
  // The physical reason the solve found goes into the subject's message.
  std::ofstream(dir / "summary.json") << R"({"status": "infeasible", "infeasibility": [{"cause": "gh_stability",
    "explanation": "no muscle forces keep the GH force inside", "frames": 22, "first_time_s": 5.9, "last_time_s": 7}]})";
  const girdle::study::SubjectOutcome inf = girdle::study::classifySolve(3, false, 60.0, dir, dir / "log");
  EXPECT_EQ(inf.status, "infeasible");
  EXPECT_NE(inf.message.find("22 frames infeasible (t = 5.9 to 7 s): no muscle forces keep the GH force inside"),
            std::string::npos)
      << inf.message;
  EXPECT_EQ(girdle::study::classifySolve(0, true, 60.0, dir, dir / "log").status, "timeout");
  fs::remove_all(dir);
}
