// The study file reader: the forms it accepts and errors that name the key and the line.
#include <gtest/gtest.h>

#include "study/study_file.hpp"

using namespace girdle::study;

namespace {

std::string errorOf(const std::string& text) {
  try {
    parseStudy(text, "s.yaml", "/base");
  } catch (const StudyError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(StudyFile, SampledFormWithComments) {
  const StudySpec s = parseStudy(R"(# seed 002's population
name: pop
model: quental2012
motion: abduction
settings:
  body_mass_kg: 79        # every subject
  --disable: [SUPR, INFR]
sampling: {method: monte-carlo, count: 12, seed: 7}
inputs:
  height_m: {uniform: [1.4, 2.0]}
  rhythm_scale: {normal: {mean: 1, sd: 0.2}}
  ahi_mm: {truncated_normal: {mean: 10, sd: 5, min: 0, max: 25}}
outputs:
  curves: [reactions_N.GH_f, forces.*]
  at_elevation_deg: [30, 50]
timeout_s: 60
)",
                                 "s.yaml", "/base");
  EXPECT_EQ(s.name, "pop");
  EXPECT_EQ(s.model, "quental2012");
  ASSERT_EQ(s.motions.size(), 1u);
  EXPECT_EQ(s.motions[0], "abduction");
  ASSERT_EQ(s.settings.size(), 2u);
  EXPECT_EQ(s.settings[1], (Setting{"--disable", "SUPR,INFR"}));
  EXPECT_EQ(s.method, SamplingMethod::kMonteCarlo);
  EXPECT_EQ(s.count, 12);
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.inputs.size(), 3u);
  EXPECT_EQ(s.inputs[0].distribution.kind, Distribution::Kind::kUniform);
  EXPECT_EQ(s.inputs[0].distribution.max, 2.0);
  EXPECT_EQ(s.inputs[2].distribution.kind, Distribution::Kind::kTruncatedNormal);
  EXPECT_EQ(s.inputs[2].distribution.max, 25.0);
  EXPECT_EQ(s.inputs[1].line, 11);  // rhythm_scale's line
  EXPECT_EQ(s.curves.size(), 2u);
  EXPECT_EQ(s.at_elevation_deg, (std::vector<double>{30, 50}));
  EXPECT_EQ(s.timeout_s, 60.0);
}

TEST(StudyFile, ListFormAndRelativePaths) {
  const StudySpec s = parseStudy(R"(model: models/my.yaml
motion: [abduction, motions/abd.sto]
subjects:
  - {id: intact}
  - {id: no_cuff, --disable: SUPR}
  - rsa: grammont
)",
                                 "s.yaml", "/base");
  EXPECT_EQ(s.model, "/base/models/my.yaml");
  EXPECT_EQ(s.motions[1], "/base/motions/abd.sto");
  ASSERT_EQ(s.variants.size(), 3u);
  EXPECT_TRUE(s.variants[0].settings.empty());
  EXPECT_EQ(s.variants[1].id, "no_cuff");
  EXPECT_EQ(s.variants[1].settings, (std::vector<Setting>{{"--disable", "SUPR"}}));
  EXPECT_EQ(s.variants[2].id, "");
  EXPECT_EQ(s.variants[2].settings, (std::vector<Setting>{{"rsa", "grammont"}}));
}

TEST(StudyFile, ErrorsNameKeyAndLine) {
  EXPECT_NE(errorOf("subjects: [{}]\nmotoin: abduction\n").find("s.yaml line 2: key 'motoin': unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("sampling: {count: 3, seed: 1}\ninputs:\n  h: {uniform: [2, 1]}\n")
                .find("line 3: key 'inputs.h.uniform': MIN must be below MAX"),
            std::string::npos)
      << errorOf("sampling: {count: 3, seed: 1}\ninputs:\n  h: {uniform: [2, 1]}\n");
  EXPECT_NE(errorOf("sampling: {count: 3, seed: 1}\ninputs:\n  h: {gamma: [2, 1]}\n")
                .find("key 'inputs.h.gamma': unknown distribution"),
            std::string::npos);
  EXPECT_NE(
      errorOf("sampling: {count: 2.5, seed: 1}\ninputs: {h: {uniform: [0, 1]}}\n").find("line 1: key 'sampling.count'"),
      std::string::npos);
  EXPECT_NE(errorOf("sampling: {count: 2000000, seed: 1}\ninputs: {h: {uniform: [0, 1]}}\n").find("from 1 to 10^6"),
            std::string::npos);
  EXPECT_NE(
      errorOf("sampling:\n  count: 3\n  seed: x\ninputs: {h: {uniform: [0, 1]}}\n").find("line 3: key 'sampling.seed'"),
      std::string::npos);
  EXPECT_NE(errorOf("sampling: {count: 3, seed: 1}\ninputs:\n  h: {normal: {mean: 1, sd: -2}}\n")
                .find("line 3: key 'inputs.h.normal.sd': must be > 0"),
            std::string::npos);
  EXPECT_NE(errorOf("subjects:\n  - {id: a}\n  - {id: a}\n").find("line 3: key 'subjects[1].id': 'a' is used twice"),
            std::string::npos);
  EXPECT_NE(errorOf("subjects: [{}]\nsampling: {count: 3, seed: 1}\n").find("either a subjects list or sampling"),
            std::string::npos);
  EXPECT_NE(errorOf("name: x\n").find("has no subjects"), std::string::npos);
  EXPECT_NE(
      errorOf("subjects: [{}]\noutputs: {curves: [GH]}\n").find("key 'outputs.curves': 'GH': expected TABLE.COLUMN"),
      std::string::npos);
  // A misspelt table (issue 18: its curve was silently empty for every subject).
  EXPECT_NE(errorOf("subjects: [{}]\noutputs:\n  curves: [reaction_N.GH_f]\n")
                .find("line 3: key 'outputs.curves': 'reaction_N.GH_f': no table 'reaction_N'"),
            std::string::npos)
      << errorOf("subjects: [{}]\noutputs:\n  curves: [reaction_N.GH_f]\n");
  EXPECT_NE(errorOf("subjects: [{}]\nname: [a\n").find("not valid YAML"), std::string::npos);
  EXPECT_NE(errorOf("subjects:\n  - {\"bad key\": 1}\n").find("line 2: key 'bad key'"), std::string::npos);
}
