// variants/: the KEY=VALUE spec (parsing, ranges, combinations, YAML files) and each edit of
// the Quental model doing exactly what docs/variants.md says: scaling by seed 002's Table I,
// muscle L0/LTs keeping their ratio to the path length, weakening, the humeral head, the AHI,
// the reverse prosthesis (moved COR, resized head obstacles, the cone), the rhythm scale, the
// hand load (GH force up, equations still balanced), moment arms and impingement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "motion/euler_angles.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"
#include "optim/sharing_analysis.hpp"
#include "optim/sharing_results.hpp"
#include "quental_fixtures.hpp"
#include "variants/anthropometric_scaling.hpp"
#include "variants/apply_variant.hpp"
#include "variants/impingement.hpp"
#include "variants/model_document.hpp"
#include "variants/variant_compare.hpp"

namespace girdle::variants {
namespace {

VariantSpec specOf(std::initializer_list<const char*> kv) {
  VariantSpec s;
  for (const char* a : kv) setVariantAssignment(s, a);
  return s;
}

std::string errorOf(std::initializer_list<const char*> kv) {
  try {
    VariantSpec s = specOf(kv);
    check(s);
  } catch (const VariantError& e) {
    return e.what();
  }
  return "";
}

const MusculoskeletalModel& base() {
  static const MusculoskeletalModel m = loadMusculoskeletalModel("quental2012");
  return m;
}

Vec3 landmarkOf(const Model& m, const char* body, const char* name) {
  return m.landmarks()[*m.findLandmark(body, name)].p_BL_B;
}

const MuscleParameters& paramsOf(const MusculoskeletalModel& m, const char* seg) {
  return m.segment(*m.findSegment(seg)).parameters;
}

// ------------------------------------------------------------------ spec

TEST(VariantSpec, ParsesEveryKeyAndKeepsTheOrder) {
  const VariantSpec s = specOf({"weaken.SUPR=0.5", "remove=INFR, TMN", "hand_load_kg=2", "height_m=1.8",
                                "body_mass_kg=80", "rhythm_scale=0", "rsa=grammont", "rsa.medialise_mm=25"});
  EXPECT_DOUBLE_EQ(s.weaken.at("SUPR"), 0.5);
  EXPECT_EQ(s.remove, (std::vector<std::string>{"INFR", "TMN"}));
  EXPECT_DOUBLE_EQ(*s.hand_load_kg, 2.0);
  EXPECT_DOUBLE_EQ(*s.rhythm_scale, 0.0);
  ASSERT_TRUE(s.rsa);
  EXPECT_DOUBLE_EQ(s.rsa->medialise_mm, 25.0);
  EXPECT_DOUBLE_EQ(s.rsa->distalise_mm, ReverseArthroplastySpec{}.distalise_mm);
  EXPECT_EQ(s.describe(),
            "weaken.SUPR=0.5 remove=INFR, TMN hand_load_kg=2 height_m=1.8 body_mass_kg=80 rhythm_scale=0 "
            "rsa=grammont rsa.medialise_mm=25");
  // rsa=grammont after an rsa.* key resets the preset; rsa=none removes it.
  EXPECT_DOUBLE_EQ(specOf({"rsa.medialise_mm=30", "rsa=grammont"}).rsa->medialise_mm, 20.0);
  EXPECT_FALSE(specOf({"rsa=grammont", "rsa=none"}).rsa);
  EXPECT_EQ(specOf({"weaken.SUPR=0", "remove=INFR"}).removedSegments(), (std::vector<std::string>{"INFR", "SUPR"}));
}

TEST(VariantSpec, ErrorsNameTheKey) {
  EXPECT_NE(errorOf({"hieght_m=1.8"}).find("variant key 'hieght_m': unknown key"), std::string::npos);
  EXPECT_NE(errorOf({"height_m=tall"}).find("variant key 'height_m': expected a number"), std::string::npos);
  EXPECT_NE(errorOf({"height_m=180"}).find("variant key 'height_m': must be in [1.2, 2.3] m, got 180"),
            std::string::npos);
  EXPECT_NE(errorOf({"rsa.cup_depth_mm=-3"}).find("variant key 'rsa.cup_depth_mm': must be in (0, 26] mm"),
            std::string::npos);
  EXPECT_NE(errorOf({"rsa.cup_depth_mm=0"}).find("rsa.cup_depth_mm"), std::string::npos);
  EXPECT_NE(errorOf({"weaken.SUPR=-1"}).find("variant key 'weaken.SUPR'"), std::string::npos);
  EXPECT_NE(errorOf({"weaken.=0.5"}).find("variant key 'weaken.'"), std::string::npos);
  EXPECT_NE(errorOf({"rsa=delta"}).find("variant key 'rsa': expected 'grammont'"), std::string::npos);
  EXPECT_NE(errorOf({"height_m"}).find("expected KEY=VALUE"), std::string::npos);
  EXPECT_NE(errorOf({"rsa.cup_depth_mm=18"}).find("variant key 'rsa.cup_depth_mm': a cup deeper"), std::string::npos);
  EXPECT_NE(errorOf({"rsa.cup_radius_mm=15"}).find("rsa.cup_radius_mm, rsa.glenosphere_radius_mm"), std::string::npos);
  EXPECT_NE(errorOf({"rsa=grammont", "head_radius_mm=25"}).find("variant key 'head_radius_mm, rsa'"),
            std::string::npos);
  EXPECT_NE(errorOf({"remove=SUPR", "weaken.SUPR=0.5"}).find("remove, weaken.SUPR"), std::string::npos);
  EXPECT_EQ(errorOf({"height_m=1.8", "rhythm_scale=1.2"}), "");
}

TEST(VariantSpec, YamlFileWithNestedKeysListsAndComments) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "girdle_test_variant.yaml";
  {
    std::ofstream f(p);
    f << "# reverse prosthesis, torn supraspinatus\nrsa:\n  preset: grammont  # the preset first\n"
         "  medialise_mm: 25\nremove: [SUPR, INFR]\nweaken:\n  TMN: 0.5\nhand_load_kg: 1\n";
  }
  VariantSpec s;
  readVariantFile(s, p.string());
  ASSERT_TRUE(s.rsa);
  EXPECT_DOUBLE_EQ(s.rsa->medialise_mm, 25.0);
  EXPECT_EQ(s.remove, (std::vector<std::string>{"SUPR", "INFR"}));
  EXPECT_DOUBLE_EQ(s.weaken.at("TMN"), 0.5);
  {
    std::ofstream f(p);
    f << "height_m: 1.8\nrsa:\n  cup_depth_mm: 40\n";
  }
  VariantSpec bad;
  try {
    readVariantFile(bad, p.string());
    FAIL() << "no error";
  } catch (const VariantError& e) {
    EXPECT_EQ(e.key(), "rsa.cup_depth_mm");
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  std::filesystem::remove(p);
}

// ------------------------------------------------------------------ edits

TEST(Variants, EmptyVariantIsTheBaseModel) {
  const VariantModel v = applyVariant("quental2012", VariantSpec{});
  ASSERT_EQ(v.model.segmentCount(), base().segmentCount());
  for (int i = 0; i < base().segmentCount(); ++i)
    EXPECT_EQ(v.model.segment(i).parameters.max_isometric_force, base().segment(i).parameters.max_isometric_force);
  EXPECT_EQ(v.model.skeleton().referencePositions(), base().skeleton().referencePositions());
  EXPECT_FALSE(v.reverse);
}

TEST(Variants, DocumentRoundTripKeepsTheModel) {
  // Edits go through the YAML tree: emitting and reading it back must not change a number.
  const ModelDocument doc = ModelDocument::load("quental2012");
  const MusculoskeletalModel m = doc.build();
  EXPECT_TRUE(m.skeleton().referencePositions().isApprox(base().skeleton().referencePositions(), 1e-15));
  for (int i = 0; i < m.segmentCount(); ++i)
    EXPECT_EQ(m.segment(i).parameters.optimal_fibre_length, base().segment(i).parameters.optimal_fibre_length);
}

TEST(Variants, SkeletonCloneIsADeepCopyOfTheBodiesAndJointsOnly) {
  ModelDocument doc = ModelDocument::load("quental2012");
  const ModelDocument skeleton = doc.cloneSkeleton();
  EXPECT_TRUE(skeleton.root()["bodies"] && skeleton.root()["joints"]);
  EXPECT_FALSE(skeleton.root()["muscles"]);
  const double before = doc.body("Humerus")["mass_kg"].as<double>();
  doc.body("Humerus")["mass_kg"] = before + 0.5;
  EXPECT_EQ(skeleton.body("Humerus")["mass_kg"].as<double>(), before);  // not a shared reference
  // An edited document builds with the scalars set in code (no parse in between).
  const MusculoskeletalModel edited = doc.build();
  EXPECT_DOUBLE_EQ(edited.skeleton().body(*edited.skeleton().findBody("Humerus")).mass_kg, before + 0.5);
}

TEST(Variants, AnthropometricScalingFollowsTableI) {
  const double H = 1.90, M = 90.0, M0 = AnalysisOptions{}.body_mass_kg;
  const VariantModel v = applyVariant("quental2012", specOf({"height_m=1.9", "body_mass_kg=90"}));
  const Model& s = v.model.skeleton();
  const Model& b = base().skeleton();
  EXPECT_DOUBLE_EQ(v.body_mass_kg, M);
  // H0 from the humerus length by the upper-arm rule; the scaled humerus is 0.211 H − 0.0642.
  const double Lh0 = (landmarkOf(b, "Humerus", "GH") - landmarkOf(b, "Humerus", "HUC")).norm();
  const double H0 = (Lh0 + 0.0642) / 0.211;
  EXPECT_NEAR(H0, 1.7466, 1e-3);
  EXPECT_NEAR((landmarkOf(s, "Humerus", "GH") - landmarkOf(s, "Humerus", "HUC")).norm(), 0.211 * H - 0.0642, 1e-12);
  const double s_lower = (0.1203 * H - 0.0646) / (0.1203 * H0 - 0.0646);
  EXPECT_NEAR((landmarkOf(s, "Ulna", "EJC") - landmarkOf(s, "Ulna", "US")).norm(),
              s_lower * (landmarkOf(b, "Ulna", "EJC") - landmarkOf(b, "Ulna", "US")).norm(), 1e-12);
  EXPECT_NEAR((landmarkOf(s, "Scapula", "AC") - landmarkOf(s, "Scapula", "AI")).norm(),
              H / H0 * (landmarkOf(b, "Scapula", "AC") - landmarkOf(b, "Scapula", "AI")).norm(), 1e-12);
  for (int i = 0; i < b.bodyCount(); ++i) {
    EXPECT_NEAR(s.body(i).mass_kg, b.body(i).mass_kg * M / M0, 1e-12) << b.body(i).name;
    const double f = b.body(i).name == "Humerus" ? (0.211 * H - 0.0642) / (0.211 * H0 - 0.0642)
                     : (b.body(i).name == "Ulna" || b.body(i).name == "Radius") ? s_lower
                                                                                : H / H0;
    EXPECT_TRUE(s.body(i).inertia_B.isApprox(b.body(i).inertia_B * (M / M0) * f * f, 1e-12)) << b.body(i).name;
  }
  // L0 and LTs keep their ratio to the reference path length; F0 is not scaled.
  const std::vector<double> Lb = referencePathLengths(base()), Lv = referencePathLengths(v.model);
  for (int i = 0; i < base().segmentCount(); ++i) {
    const MuscleParameters &pb = base().segment(i).parameters, &pv = v.model.segment(i).parameters;
    EXPECT_NEAR(pv.optimal_fibre_length / Lv[i], pb.optimal_fibre_length / Lb[i], 1e-12) << pb.name;
    EXPECT_NEAR(pv.tendon_slack_length / Lv[i], pb.tendon_slack_length / Lb[i], 1e-12) << pb.name;
    EXPECT_EQ(pv.max_isometric_force, pb.max_isometric_force);
    EXPECT_GT(Lv[i], Lb[i]) << pb.name;  // a taller subject: every path longer
  }
}

TEST(Variants, ScaledModelAssemblesAlongTheAbduction) {
  const VariantModel v = applyVariant("quental2012", specOf({"height_m=1.5", "body_mass_kg=55"}));
  motion::AbductionOptions o;
  o.rate_hz = 2.0;
  const motion::Motion m = motion::generateAbduction(v.model.skeleton(), o);
  EXPECT_EQ(m.count(motion::FrameStatus::kUnassembled), 0);
}

TEST(Variants, WeakenAndRemove) {
  const VariantModel v = applyVariant("quental2012", specOf({"weaken.SUPR=0.5", "weaken.INFR=0", "remove=TMN"}));
  EXPECT_DOUBLE_EQ(paramsOf(v.model, "SUPR").max_isometric_force, 0.5 * paramsOf(base(), "SUPR").max_isometric_force);
  EXPECT_DOUBLE_EQ(paramsOf(v.model, "SUPR").pcsa, 0.5 * paramsOf(base(), "SUPR").pcsa);
  EXPECT_DOUBLE_EQ(paramsOf(v.model, "SUPR").optimal_fibre_length, paramsOf(base(), "SUPR").optimal_fibre_length);
  AnalysisOptions o;
  applyToAnalysis(v, o);
  EXPECT_EQ(o.disabled_segments, (std::vector<std::string>{"TMN", "INFR"}));
  try {
    applyVariant("quental2012", specOf({"weaken.SUPRA=0.5"}));
    FAIL();
  } catch (const VariantError& e) {
    EXPECT_EQ(e.key(), "weaken.SUPRA");
  }
  EXPECT_THROW(applyVariant("quental2012", specOf({"remove=NOPE"})), VariantError);
}

TEST(Variants, HeadRadiusResizesTheHeadObstacles) {
  const VariantModel v = applyVariant("quental2012", specOf({"head_radius_mm=28"}));
  const PathDefinition& bicl = v.model.segment(*v.model.findSegment("BICl")).path;
  const PathDefinition& bicl0 = base().segment(*base().findSegment("BICl")).path;
  // The sphere grows by 3.75 mm, less what keeps BICl's scapular origin outside it (the centre
  // moved 3.75 mm laterally towards it; obstacle_clearance.hpp), which the notes list.
  bool found = false;
  for (std::size_t e = 0; e < bicl.elements.size(); ++e)
    if (const auto* sph = std::get_if<SphereObstacle>(&bicl.elements[e])) {
      EXPECT_NEAR(std::get<SphereObstacle>(bicl0.elements[e]).diameter / 2.0, 0.02425, 1e-12);
      EXPECT_GT(sph->diameter / 2.0, 0.02425 + 0.0025);
      EXPECT_LE(sph->diameter / 2.0, 0.028 + 1e-12);
      found = true;
    }
  EXPECT_TRUE(found);
  EXPECT_TRUE(std::any_of(v.notes.begin(), v.notes.end(),
                          [](const std::string& n) { return n.find("BICl sphere radius reduced by") == 0; }));
  EXPECT_TRUE(landmarkOf(v.model.skeleton(), "Scapula", "GH")
                  .isApprox(landmarkOf(base().skeleton(), "Scapula", "GH") + Vec3(0.00375, 0, 0), 1e-12));
  // The head-surface points moved outwards: the cuff paths around the head got longer.
  const std::vector<double> Lb = referencePathLengths(base()), Lv = referencePathLengths(v.model);
  for (const char* seg : {"INFR", "TMN"}) {
    const int i = *base().findSegment(seg);
    EXPECT_GT(Lv[i], Lb[i]) << seg;
  }
}

TEST(Variants, HeadOffsetAndAhiMoveTheCentre) {
  const VariantModel off = applyVariant("quental2012", specOf({"head_offset_mm=5"}));
  EXPECT_TRUE(landmarkOf(off.model.skeleton(), "Humerus", "GH")
                  .isApprox(landmarkOf(base().skeleton(), "Humerus", "GH") - Vec3(0, 0, 0.005), 1e-12));
  const VariantModel ahi = applyVariant("quental2012", specOf({"ahi_mm=10"}));
  const Model& s = ahi.model.skeleton();
  EXPECT_NEAR((landmarkOf(s, "Scapula", "AC") - landmarkOf(s, "Scapula", "GH")).y() - 0.02425, 0.010, 1e-12);
  // The humerus follows the centre (up by 19.35 − 10 mm along the scapula's y axis); its GH
  // point in the humerus frame is unchanged.
  const Model& b = base().skeleton();
  EXPECT_EQ(landmarkOf(s, "Humerus", "GH"), landmarkOf(b, "Humerus", "GH"));
  const double ahi0 = (landmarkOf(b, "Scapula", "AC") - landmarkOf(b, "Scapula", "GH")).y() - 0.02425;
  EXPECT_NEAR(ahi0, 0.01935, 1e-4);
  const int h = *s.findBody("Humerus"), sc = *s.findBody("Scapula");
  const Vec3 up = b.body(sc).reference.R_GB * Vec3(0.0, ahi0 - 0.010, 0.0);
  EXPECT_LT((s.body(h).reference.r_GB_G - (b.body(h).reference.r_GB_G + up)).norm(), 1e-6);
}

TEST(Variants, ReverseArthroplastyMovesTheCentreAndTheHumerus) {
  const VariantModel v = applyVariant("quental2012", specOf({"rsa=grammont"}));
  ASSERT_TRUE(v.reverse);
  const Model &s = v.model.skeleton(), &b = base().skeleton();
  const Vec3 shift(-0.020, -0.010, 0.0);  // scapula frame: medial (−x), inferior (−y)
  EXPECT_TRUE(landmarkOf(s, "Scapula", "GH").isApprox(landmarkOf(b, "Scapula", "GH") + shift, 1e-12));
  EXPECT_EQ(landmarkOf(s, "Humerus", "GH"), landmarkOf(b, "Humerus", "GH"));
  const int sc = *s.findBody("Scapula"), hu = *s.findBody("Humerus"), ul = *s.findBody("Ulna");
  const Mat3 R = b.body(sc).reference.R_GB;
  for (int body : {hu, ul})
    EXPECT_LT((s.body(body).reference.r_GB_G - (b.body(body).reference.r_GB_G + R * shift)).norm(), 1e-6);
  EXPECT_EQ(s.body(sc).reference.r_GB_G, b.body(sc).reference.r_GB_G);
  EXPECT_NEAR(v.reverse->half_angle_rad, std::acos(1.0 - 6.0 / 18.0), 1e-12);
  EXPECT_NEAR(std::tan(v.reverse->half_angle_rad), 1.118, 1e-3);
  EXPECT_NEAR(v.reverse->cup_axis_humerus_B.y(), std::cos(25.0 * std::numbers::pi / 180.0), 1e-12);
  // The deltoid's head stub moved with the COR.
  const auto& dlta = v.model.segment(*v.model.findSegment("DLTa")).path;
  const auto& dlta0 = base().segment(*base().findSegment("DLTa")).path;
  const auto& stub = std::get<StubObstacle>(dlta.elements[1]);
  const auto& stub0 = std::get<StubObstacle>(dlta0.elements[1]);
  EXPECT_TRUE(stub.p_BO_B.isApprox(stub0.p_BO_B + shift, 1e-12));
  EXPECT_NEAR(std::abs(stub.diameter) / 2.0, std::abs(stub0.diameter) / 2.0 + 0.018 - 0.02425, 1e-12);
  AnalysisOptions o;
  applyToAnalysis(v, o);
  ASSERT_TRUE(o.reverse_stability);
  EXPECT_EQ(o.reverse_stability->half_angle_rad, v.reverse->half_angle_rad);
}

TEST(Variants, ReverseConeIsTheInscribedOctagon) {
  const double th = cupRimHalfAngle(0.018, 0.006);
  const StabilityPolygon p = reverseConePolygon(th);
  for (int d = 0; d < 8; ++d) {
    EXPECT_NEAR(p.limitAt(d * std::numbers::pi / 4.0), std::tan(th), 1e-12);
    EXPECT_NEAR(p.limitAt((d + 0.5) * std::numbers::pi / 4.0), std::tan(th) * std::cos(std::numbers::pi / 8.0), 1e-12);
  }
  EXPECT_THROW(cupRimHalfAngle(0.018, 0.020), std::invalid_argument);
}

TEST(Variants, RhythmScaleZeroHoldsTheScapula) {
  auto scapulaTurn = [](double k) {
    motion::AbductionOptions o;
    o.rate_hz = 2.0;
    o.rhythm_scale = k;
    const motion::Motion m = motion::generateAbduction(base().skeleton(), o);
    const int sc = *base().skeleton().findBody("Scapula");
    const Vec4 p0 = m.q.col(0).segment<4>(7 * sc + 3), p1 = m.q.col(m.frames() - 1).segment<4>(7 * sc + 3);
    return 2.0 * std::acos(std::min(1.0, std::abs(p0.dot(p1)))) * 180.0 / std::numbers::pi;
  };
  EXPECT_LT(scapulaTurn(0.0), 0.5);
  EXPECT_GT(scapulaTurn(1.0), 20.0);
  EXPECT_NEAR(scapulaTurn(0.5), 0.5 * scapulaTurn(1.0), 0.1 * scapulaTurn(1.0));
}

TEST(Variants, MomentArmIsMinusTheLengthSlope) {
  Eigen::VectorXd th = Eigen::VectorXd::LinSpaced(7, 0.2, 1.4);
  Eigen::MatrixXd L(2, 7);
  L.row(0) = (0.2 - 0.03 * th.array()).matrix().transpose();               // r = 30 mm, elevates
  L.row(1) = (0.1 + 0.01 * th.array() * th.array()).matrix().transpose();  // r = −0.02 θ
  const Eigen::MatrixXd r = elevationMomentArms(L, th);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(r(0, k), 0.03, 1e-12);
  for (int k = 1; k < 6; ++k) EXPECT_NEAR(r(1, k), -0.02 * th[k], 1e-12);
}

TEST(Variants, PathComparisonOfTheBaseWithItselfIsZeroAndRsaLengthensTheDeltoid) {
  motion::AbductionOptions o;
  o.rate_hz = 2.0;
  const motion::Motion m = motion::generateAbduction(base().skeleton(), o);
  const PathComparison same = comparePaths(base(), base(), "abduction", o, m);
  ASSERT_TRUE(same.has_moment_arms);
  EXPECT_EQ((same.length_variant - same.length_base).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(same.arm_variant.allFinite());
  const VariantModel v = applyVariant("quental2012", specOf({"rsa=grammont"}));
  const PathComparison rsa =
      comparePaths(base(), v.model, "abduction", o, motion::generateAbduction(v.model.skeleton(), o));
  const int dlta = *base().findSegment("DLTa"), trpc = *base().findSegment("TRPc");
  // The humerus is lowered: the deltoid is tensioned; a muscle between trunk and clavicle is untouched.
  EXPECT_GT(rsa.reference_length_variant[dlta], rsa.reference_length_base[dlta] + 0.003);
  EXPECT_NEAR(rsa.reference_length_variant[trpc], rsa.reference_length_base[trpc], 1e-5);
  EXPECT_GT(rsa.arm_variant.row(dlta).mean(), rsa.arm_base.row(dlta).mean());
}

// ------------------------------------------------------------------ solves (6 frames)

double peakGh(const SharingAnalysis& a) {
  const int gh = static_cast<int>(std::find(a.joint_names.begin(), a.joint_names.end(), "GH") - a.joint_names.begin());
  return a.reactionMagnitude(gh).maxCoeff();
}

TEST(VariantSolves, HandLoadRaisesTheGhForceAndStaysBalanced) {
  const motion::AbductionOptions o = test::shortAbductionOptions();
  const SharingAnalysis a0 = analyseSharing(base(), motion::generateAbduction(base().skeleton(), o));
  VariantSpec spec = specOf({"hand_load_kg=2"});
  const VariantModel v = applyVariant("quental2012", spec);
  motion::AbductionOptions o2 = o;
  applyToAbduction(spec, o2);
  ASSERT_EQ(o2.load.mass_kg, 2.0);
  AnalysisOptions ao;
  applyToAnalysis(v, ao);
  const SharingAnalysis a1 = analyseSharing(v.model, motion::generateAbduction(v.model.skeleton(), o2), ao);
  ASSERT_TRUE(a0.solution.success());
  ASSERT_TRUE(a1.solution.success());
  EXPECT_GT(peakGh(a1), peakGh(a0) + 20.0);  // 2 kg at ~0.6 m from the shoulder
  EXPECT_LT(a1.summary.max_equation_residual, 1e-6);
}

TEST(VariantSolves, ReverseProsthesisKeepsTheForceInTheCone) {
  const VariantModel v = applyVariant("quental2012", specOf({"rsa=grammont"}));
  AnalysisOptions ao;
  applyToAnalysis(v, ao);
  const motion::Motion m = motion::generateAbduction(v.model.skeleton(), test::shortAbductionOptions());
  const SharingAnalysis a = analyseSharing(v.model, m, ao);
  ASSERT_TRUE(a.solution.success());
  const auto gh = glenohumeralStates(a.problem, a.solution);
  const int hu = *v.model.skeleton().findBody("Humerus");
  Workspace ws(v.model.skeleton());
  for (int t = 0; t < a.frames(); ++t) {
    const GlenohumeralState& s = gh[t].front();
    EXPECT_LE(s.utilisation, 1.0 + 1e-6);
    // The state's frame is the cup's: the angle between the force on the humerus and the axis
    // into the cup is within the cone's half-angle.
    setPositions(v.model.skeleton(), ws, m.q.col(t));
    const Vec3 into_cup = -(ws.frames[hu].R_GB * v.reverse->cup_axis_humerus_B);
    const double angle = std::acos(s.force_on_humerus_G.normalized().dot(into_cup));
    EXPECT_LE(angle, v.reverse->half_angle_rad + 1e-6);
  }
}

TEST(VariantSolves, ImpingementDistancesAlongTheMotion) {
  const VariantModel v = applyVariant("quental2012", specOf({"rsa=grammont"}));
  motion::AbductionOptions o;
  o.rate_hz = 2.0;
  const motion::Motion m = motion::generateAbduction(v.model.skeleton(), o);
  const ImpingementSeries s = reverseImpingement(v.model, *v.reverse, m);
  ASSERT_EQ(s.min_distance_m.size(), m.frames());
  EXPECT_TRUE(s.distance_m.allFinite());
  EXPECT_GE(s.distance_m.minCoeff(), 0.0);
  // Adduction brings the cup towards the inferior scapula: the distance shrinks as the arm comes down.
  EXPECT_LT(s.distance_m.row(1)[0], s.distance_m.row(1)[m.frames() - 1]);
}

// Implant placement against impingement: more medialisation, more impinged frames; more
// distalisation, fewer (validation/reports/rsa-what-if.md has the full table at 20 Hz).
TEST(VariantSolves, ImpingementGrowsWithMedialisationAndShrinksWithDistalisation) {
  auto impinged = [](const char* medialise, const char* distalise) {
    VariantSpec spec = specOf({"rsa=grammont"});
    setVariantAssignment(spec, medialise);
    setVariantAssignment(spec, distalise);
    const VariantModel v = applyVariant("quental2012", spec);
    motion::AbductionOptions o;
    o.rate_hz = 4.0;
    const ImpingementSeries s =
        reverseImpingement(v.model, *v.reverse, motion::generateAbduction(v.model.skeleton(), o));
    return std::pair{static_cast<int>(s.contact_frames.size()), s.min_distance_m.minCoeff()};
  };
  const auto m10 = impinged("rsa.medialise_mm=10", "rsa.distalise_mm=0");
  const auto m30 = impinged("rsa.medialise_mm=30", "rsa.distalise_mm=0");
  const auto d20 = impinged("rsa.medialise_mm=20", "rsa.distalise_mm=20");
  const auto d0 = impinged("rsa.medialise_mm=20", "rsa.distalise_mm=0");
  EXPECT_GT(m30.first, m10.first);
  EXPECT_GT(m10.first, 0);
  EXPECT_GT(d0.first, 0);
  EXPECT_EQ(d20.first, 0);
  EXPECT_GT(d20.second, 0.002);
}

// The what-if of validation/rsa_what_if.py on the default abduction (141 frames): the reverse
// prosthesis lowers the peak deltoid force and the GH force, the direction the literature
// reports (reference/validation-data.md §8). Not the deltoid's mean over the motion: below
// about 45° of elevation the distalised humerus tensions the deltoid (measured: 20 N intact,
// 126 N with the preset at 30°), which raises the mean by 7 % (validation/reports/rsa-what-if.md).
TEST(VariantSolves, ReverseProsthesisLowersDeltoidAndGhForceInAbduction) {
  auto solve = [](const VariantSpec& spec, bool stability) {
    const VariantModel v = applyVariant("quental2012", spec);
    AnalysisOptions ao;
    ao.stability = stability;
    applyToAnalysis(v, ao);
    const SharingAnalysis a = analyseSharing(v.model, motion::generateAbduction(v.model.skeleton(), {}), ao);
    EXPECT_TRUE(a.solution.success());
    Eigen::VectorXd deltoid = Eigen::VectorXd::Zero(a.frames());
    for (const char* seg : {"DLTc", "DLTa", "DLTs"})
      deltoid += a.forces.tendon.row(*v.model.findSegment(seg)).transpose();
    const int gh =
        static_cast<int>(std::find(a.joint_names.begin(), a.joint_names.end(), "GH") - a.joint_names.begin());
    return std::pair{deltoid.maxCoeff(), a.reactionMagnitude(gh).mean()};
  };
  // With the stability constraints (the default): the reverse cone replaces the glenoid polygon.
  const auto [deltoid0, gh0] = solve(VariantSpec{}, true);
  const auto [deltoid1, gh1] = solve(specOf({"rsa=grammont"}), true);
  EXPECT_LT(deltoid1, 0.9 * deltoid0);
  EXPECT_LT(gh1, 0.9 * gh0);
  // Without them (both models): the geometry alone (moved centre, larger deltoid moment arms)
  // still lowers both (measured: peak deltoid −20 %, mean GH −22 %).
  const auto [deltoid2, gh2] = solve(VariantSpec{}, false);
  const auto [deltoid3, gh3] = solve(specOf({"rsa=grammont"}), false);
  EXPECT_LT(deltoid3, 0.97 * deltoid2);
  EXPECT_LT(gh3, 0.9 * gh2);
}

}  // namespace
}  // namespace girdle::variants
