// The bone-pin rhythm (motion/bonepin_rhythm.hpp) and the built-in motions that follow it: the
// embedded means are the data files, the fitted curves pass near them and stay C² where they
// leave the data, and the delivered girdle of every plane follows the bone pins in ISB angles.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "motion/abduction.hpp"
#include "motion/bonepin_rhythm.hpp"
#include "motion/euler_angles.hpp"
#include "motion/isb_angles.hpp"

#include "quental_fixtures.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

const char* kPlaneFiles[] = {"Frontal", "Scapular", "Sagittal"};
const char* kAngleFiles[] = {"SC_protraction", "SC_elevation",   "SC_rotation",
                             "ST_protraction", "ST_medRotation", "ST_tilt"};

/// (elevation, angle) rows of one data file of models/quental2012/source/bonepin-ludewig2009/.
std::vector<std::pair<double, double>> readData(const std::string& angle, const std::string& plane) {
  const std::string path = std::string(GIRDLE_SOURCE_DIR) + "/models/quental2012/source/bonepin-ludewig2009/" + angle +
                           "_elevation" + plane + ".csv";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<std::pair<double, double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    double e = 0.0, a = 0.0;
    char comma = 0;
    if (ss >> e >> comma >> a) rows.emplace_back(e, a);
  }
  return rows;
}

double component(const IsbGirdleAngles& g, int angle) { return angle < 3 ? g.sc[angle] : g.st[angle - 3]; }

}  // namespace

TEST(BonePinRhythm, EmbeddedMeansAreTheDataFiles) {
  for (int p = 0; p < 3; ++p)
    for (int a = 0; a < 6; ++a) {
      const auto rows = readData(kAngleFiles[a], kPlaneFiles[p]);
      ASSERT_EQ(rows.size(), static_cast<std::size_t>(Ludewig2009Rhythm::kSamples)) << kAngleFiles[a] << kPlaneFiles[p];
      for (int k = 0; k < Ludewig2009Rhythm::kSamples; ++k) {
        EXPECT_DOUBLE_EQ(rows[static_cast<std::size_t>(k)].first, 30.0 + 5.0 * k);
        EXPECT_DOUBLE_EQ(rows[static_cast<std::size_t>(k)].second, Ludewig2009Rhythm::publishedDeg(p, a, k))
            << kAngleFiles[a] << " " << kPlaneFiles[p] << " sample " << k;
      }
    }
}

// The cubics pass within 0.7° of every mean (the data's own scatter about a smooth curve).
TEST(BonePinRhythm, CurvesPassNearTheMeansInEachPlane) {
  const Ludewig2009Rhythm rhythm;
  const double planes_deg[] = {0.0, Ludewig2009Rhythm::kScapularPlaneDeg, 90.0};
  double worst = 0.0;
  for (int p = 0; p < 3; ++p)
    for (int k = 0; k < Ludewig2009Rhythm::kSamples; ++k) {
      const IsbGirdleAngles g = rhythm.at(radians(planes_deg[p]), radians(30.0 + 5.0 * k));
      for (int a = 0; a < 6; ++a)
        worst = std::max(worst, std::abs(degrees(component(g, a)) - Ludewig2009Rhythm::publishedDeg(p, a, k)));
    }
  std::cout << "[bone-pin rhythm] largest distance of the curves from the means: " << worst << " deg\n";
  EXPECT_LT(worst, 0.7);
  // Between the planes: linear in the plane of elevation (halfway between frontal and scapular).
  const IsbGirdleAngles f = rhythm.at(0.0, radians(60.0)), s = rhythm.at(radians(40.0), radians(60.0));
  const IsbGirdleAngles h = rhythm.at(radians(20.0), radians(60.0));
  EXPECT_LT((h.st - 0.5 * (f.st + s.st)).norm(), 1e-12);
  // Held beyond the sagittal plane.
  EXPECT_LT((rhythm.at(radians(120.0), radians(60.0)).sc - rhythm.at(radians(90.0), radians(60.0)).sc).norm(), 1e-15);
}

// Where the curves leave the data (30° and 120°) value, slope and curvature are continuous, so
// that the motion's accelerations have no jump.
TEST(BonePinRhythm, CurvesAreTwiceDifferentiableWhereTheyLeaveTheData) {
  const Ludewig2009Rhythm rhythm;
  const double h = 1e-4;
  for (double end_deg : {30.0, 120.0})
    for (double plane_deg : {0.0, 40.0, 90.0}) {
      const double e = radians(end_deg), pl = radians(plane_deg);
      const auto f = [&](double x, int a) { return component(rhythm.at(pl, x), a); };
      for (int a = 0; a < 6; ++a) {
        const double left_slope = (f(e, a) - f(e - h, a)) / h, right_slope = (f(e + h, a) - f(e, a)) / h;
        const double left_curv = (f(e, a) - 2 * f(e - h, a) + f(e - 2 * h, a)) / (h * h);
        const double right_curv = (f(e + 2 * h, a) - 2 * f(e + h, a) + f(e, a)) / (h * h);
        EXPECT_NEAR(left_slope, right_slope, 1e-3) << end_deg << " " << plane_deg << " " << a;
        EXPECT_NEAR(left_curv, right_curv, 2e-2) << end_deg << " " << plane_deg << " " << a;
      }
    }
}

// The delivered poses (after projection onto the constraints: the fitted rib cage carries the
// scapula) follow the bone pins: every SC and ST angle within 5°, the clavicle's axial rotation
// within 10°, at 30, 60, 90 and 110° of elevation in all three planes (issue 15's criterion;
// validation/reports/girdle-vs-bonepin.md has the table).
TEST(BonePinRhythm, BuiltInMotionsFollowTheBonePinsInEveryPlane) {
  const Model& model = test::quental();
  const IsbKinematics isb(model);
  const double planes_deg[] = {0.0, Ludewig2009Rhythm::kScapularPlaneDeg, 90.0};
  for (int p = 0; p < 3; ++p) {
    AbductionOptions o;
    o.plane_deg = planes_deg[p];
    o.end_deg = 120.0;
    const Motion m = generateAbduction(model, o);
    ASSERT_EQ(m.count(FrameStatus::kOk), m.frames());
    double worst[6] = {0, 0, 0, 0, 0, 0};
    for (double e : {30.0, 60.0, 90.0, 110.0}) {
      // The frame nearest to elevation e, and the published mean there.
      int best = 0;
      for (int k = 0; k < m.frames(); ++k)
        if (std::abs(degrees(m.angles(kHumerusElevation, k)) - e) <
            std::abs(degrees(m.angles(kHumerusElevation, best)) - e))
          best = k;
      const double e_k = degrees(m.angles(kHumerusElevation, best));
      ASSERT_NEAR(e_k, e, 1.0);  // 20 Hz: frames up to 1.4° apart at peak speed
      const IsbAngles a = isb.angles(m.q.col(best));
      const int k = static_cast<int>(std::lround((e - 30.0) / 5.0));
      for (int i = 0; i < 6; ++i) {
        // The mean at e_k (linear between the samples around it).
        const int k2 = e_k >= e ? std::min(k + 1, 18) : std::max(k - 1, 0);
        const double w = (e_k - e) / (5.0 * (k2 - k));
        const double ref =
            (1 - w) * Ludewig2009Rhythm::publishedDeg(p, i, k) + w * Ludewig2009Rhythm::publishedDeg(p, i, k2);
        const double ours = degrees(i < 3 ? a.sc[i] : a.st[i - 3]);
        worst[i] = std::max(worst[i], std::abs(ours - ref));
        EXPECT_LT(std::abs(ours - ref), i == 2 ? 10.0 : 5.0)
            << "plane " << planes_deg[p] << " deg, elevation " << e << ", " << kAngleFiles[i];
      }
    }
    std::cout << "[bone-pin motion, plane " << planes_deg[p] << " deg] largest deviation (deg): SC " << worst[0] << " "
              << worst[1] << " " << worst[2] << ", ST " << worst[3] << " " << worst[4] << " " << worst[5] << "\n";
  }
}

// rhythm_scale scales the girdle's change from the arm-hanging reference elevation: 0 keeps
// the girdle still (all elevation at GH), 1 is the rhythm.
TEST(BonePinRhythm, RhythmScaleScalesTheChangeFromTheReferenceElevation) {
  const Model& model = test::quental();
  const ShoulderKinematics sk(model);
  AbductionOptions still;
  still.rhythm_scale = 0.0;
  const AbductionPath path0(sk, still);
  const AngleVector start = path0.girdleAngles(radians(20.0)), end = path0.girdleAngles(radians(100.0));
  EXPECT_LT((start - end).cwiseAbs().maxCoeff(), 1e-12);
  AbductionOptions half;
  half.rhythm_scale = 0.5;
  const AbductionPath path_half(sk, half), path1(sk, AbductionOptions{});
  const double hz_ref = sk.referenceAngles()[kHumerusElevation];
  // The scapula's upward rotation (its DSEM lateral rotation) changes half as much.
  const double full =
      path1.girdleAngles(radians(100.0))[kScapulaLateralRotation] - path1.girdleAngles(hz_ref)[kScapulaLateralRotation];
  const double halved = path_half.girdleAngles(radians(100.0))[kScapulaLateralRotation] -
                        path_half.girdleAngles(hz_ref)[kScapulaLateralRotation];
  EXPECT_GT(full, radians(20.0));
  EXPECT_NEAR(halved, 0.5 * full, radians(1.0));
}

TEST(BonePinRhythm, NamesAreParsed) {
  EXPECT_EQ(parseShoulderRhythm("ludewig2009"), ShoulderRhythm::kLudewig2009);
  EXPECT_EQ(parseShoulderRhythm("degroot2001"), ShoulderRhythm::kDegroot2001);
  EXPECT_EQ(rhythmName(ShoulderRhythm::kLudewig2009), "ludewig2009");
  EXPECT_THROW(parseShoulderRhythm("ludewig"), MotionError);
}

// The humerus's axial rotation from the bone pins: R_TH = R_ST R_GH of the data (GH as X-Z-Y)
// reproduces the tabulated elevation, and the motion with HumerusAxial::kBonepin carries that
// axial rotation (ISB HT Y-X-Y, third angle) while the plane and elevation stay prescribed.
TEST(BonePinRhythm, HumerusAxialRotationFollowsTheBonePinsWhenAskedFor) {
  const Ludewig2009Rhythm rhythm;
  // Composed from the frontal-plane means at 90° (ST -30.8... GH -53.1/-17.9/-58.1): about -56°.
  EXPECT_NEAR(degrees(rhythm.humerusAxial(0.0, radians(90.0))), -56.4, 1.0);
  EXPECT_NEAR(degrees(rhythm.humerusAxial(0.0, radians(30.0))), -27.9, 1.0);
  const Model& model = test::quental();
  const IsbKinematics isb(model);
  AbductionOptions o;
  o.humerus_axial = AbductionOptions::HumerusAxial::kBonepin;
  const Motion m = generateAbduction(model, o);
  ASSERT_EQ(m.count(FrameStatus::kOk), m.frames());
  for (int k = 10; k < m.frames(); k += 20) {
    const IsbAngles a = isb.angles(m.q.col(k));
    // The ISB humerus frame (GH − HUC) is within 3e-5 rad of the body frame the DSEM angles use.
    const double e = -a.ht[1];
    EXPECT_NEAR(degrees(e), degrees(m.angles(kHumerusElevation, k)), 0.01) << "frame " << k;
    EXPECT_NEAR(degrees(a.ht[0]), 0.0, 1e-6) << "frame " << k;  // coronal plane held
    EXPECT_NEAR(a.ht[2], rhythm.humerusAxial(0.0, e), 1e-8) << "frame " << k;
  }
  // The default keeps the reference pose's axial rotation (−12.5° in ISB HT terms).
  const IsbAngles a0 = isb.angles(test::defaultAbduction().q.col(140));
  EXPECT_NEAR(degrees(a0.ht[2]), -12.5, 0.1);
}
