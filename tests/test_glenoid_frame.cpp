// optim/glenoid_frame.hpp: the glenoid frame of the scapula from AC, TS, AI, GH and the glenoid's
// version and inclination. Its axes are orthonormal and right-handed (right shoulder); with no
// version and inclination the normal is TS → GH projected into the scapular plane; inclination
// turns it superiorly, retroversion posteriorly, each by the angle given; a left scapula gives the
// mirror image; the head radius places the glenoid centre. On the Quental model: the scapular-plane
// normal points anteriorly and the glenoid normal laterally at the reference pose, the angle to
// the old frame (the scapula's +x axis) is measured, and the gh_stability load components of a
// solve are the GH reaction (its opposite, the head's load on the glenoid) expressed in the frame.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"
#include "optim/glenoid_frame.hpp"
#include "optim/sharing_analysis.hpp"
#include "optim/sharing_results.hpp"

namespace girdle {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double angleDeg(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg; }

const MusculoskeletalModel& quentalModel() {
  static const MusculoskeletalModel m = loadMusculoskeletalModel("quental2012");
  return m;
}

Vec3 scapulaLandmark(const std::string& name) {
  const Model& s = quentalModel().skeleton();
  return s.landmarks()[*s.findLandmark("Scapula", name)].p_BL_B;
}

ScapularGlenoidFrame quentalFrame(double version_deg, double inclination_deg) {
  GlenoidFrameOptions o;
  o.version_deg = version_deg;
  o.inclination_deg = inclination_deg;
  return scapularGlenoidFrame(scapulaLandmark("AC"), scapulaLandmark("TS"), scapulaLandmark("AI"),
                              scapulaLandmark("GH"), o);
}

void expectOrthonormalRightHanded(const ScapularGlenoidFrame& f) {
  const Mat3 R = f.R_BF();  // anterior, superior, normal
  EXPECT_TRUE((R.transpose() * R).isApprox(Mat3::Identity(), 1e-14));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  EXPECT_NEAR(f.plane_normal_B.norm(), 1.0, 1e-14);
  EXPECT_NEAR(f.transverse_axis_B.norm(), 1.0, 1e-14);
  EXPECT_NEAR(f.transverse_axis_B.dot(f.plane_normal_B), 0.0, 1e-14);
  // GlenoidFrame's 90° direction is the anterior axis.
  const GlenoidFrame g = f.inGlobal(Mat3::Identity());
  EXPECT_TRUE(g.ninetyDirection_G().isApprox(f.anterior_B, 1e-14));
  EXPECT_TRUE(g.direction_G(0.0).isApprox(f.superior_B, 1e-14));
}

TEST(GlenoidFrame, AxesAreOrthonormalAndRightHanded) {
  for (double version : {-20.0, 0.0, 1.23, 15.0})
    for (double inclination : {-10.0, 0.0, 4.2, 30.0}) {
      SCOPED_TRACE(std::to_string(version) + " / " + std::to_string(inclination));
      const ScapularGlenoidFrame f = quentalFrame(version, inclination);
      expectOrthonormalRightHanded(f);
      EXPECT_EQ(f.sense, -1);  // n × e0 is posterior for a right shoulder
    }
}

TEST(GlenoidFrame, WithoutVersionAndInclinationTheNormalIsTheTransverseAxis) {
  const Vec3 ac = scapulaLandmark("AC"), ts = scapulaLandmark("TS"), ai = scapulaLandmark("AI"),
             gh = scapulaLandmark("GH");
  const ScapularGlenoidFrame f = quentalFrame(0.0, 0.0);
  const Vec3 p = (ac - ts).cross(ai - ts).normalized();
  const Vec3 d = gh - ts;
  const Vec3 t = (d - d.dot(p) * p).normalized();
  EXPECT_TRUE(f.plane_normal_B.isApprox(p, 1e-14));
  EXPECT_TRUE(f.normal_B.isApprox(t, 1e-14));
  EXPECT_TRUE(f.anterior_B.isApprox(p, 1e-14));
  EXPECT_NEAR(f.superior_B.dot(p), 0.0, 1e-14);  // in the scapular plane
  EXPECT_GT(f.superior_B.dot(ac - ai), 0.0);     // AC is above AI
  EXPECT_GT(f.normal_B.dot(gh - ts), 0.0);       // towards the head, laterally
}

TEST(GlenoidFrame, InclinationTurnsTheNormalSuperiorlyAndVersionPosteriorly) {
  const ScapularGlenoidFrame zero = quentalFrame(0.0, 0.0);
  const ScapularGlenoidFrame up = quentalFrame(0.0, 10.0);
  EXPECT_NEAR(angleDeg(up.normal_B, zero.normal_B), 10.0, 1e-12);
  EXPECT_NEAR(up.normal_B.dot(zero.superior_B), std::sin(10.0 * kDeg), 1e-14);  // superiorly
  EXPECT_NEAR(up.normal_B.dot(zero.plane_normal_B), 0.0, 1e-14);                // still in the scapular plane
  const ScapularGlenoidFrame down = quentalFrame(0.0, -10.0);
  EXPECT_NEAR(down.normal_B.dot(zero.superior_B), -std::sin(10.0 * kDeg), 1e-14);

  const ScapularGlenoidFrame retro = quentalFrame(10.0, 0.0);
  EXPECT_NEAR(angleDeg(retro.normal_B, zero.normal_B), 10.0, 1e-12);
  EXPECT_NEAR(retro.normal_B.dot(zero.plane_normal_B), -std::sin(10.0 * kDeg), 1e-14);  // posteriorly
  EXPECT_NEAR(retro.normal_B.dot(zero.superior_B), 0.0, 1e-14);
  EXPECT_TRUE(retro.superior_B.isApprox(zero.superior_B, 1e-14));  // version turns about the superior axis

  // Both: inclination about the plane normal first, then version about the tilted superior axis.
  const ScapularGlenoidFrame both = quentalFrame(10.0, 20.0);
  EXPECT_NEAR(both.normal_B.dot(zero.plane_normal_B), -std::sin(10.0 * kDeg), 1e-14);
  EXPECT_NEAR(both.normal_B.dot(zero.superior_B), std::cos(10.0 * kDeg) * std::sin(20.0 * kDeg), 1e-14);
}

TEST(GlenoidFrame, QuentalAxesPointAnteriorSuperiorLateralAtTheReferencePose) {
  // Global = ISB thorax frame: X anterior, Y superior, Z right (lateral for this right arm).
  const Model& skel = quentalModel().skeleton();
  const Mat3& R = skel.body(*skel.findBody("Scapula")).reference.R_GB;
  const ScapularGlenoidFrame f = scapularGlenoidFrame(quentalModel(), "Scapula", "GH");
  EXPECT_GT((R * f.plane_normal_B).x(), 0.0);
  EXPECT_GT((R * f.anterior_B).x(), 0.0);
  EXPECT_GT((R * f.superior_B).y(), 0.0);
  EXPECT_GT((R * f.normal_B).z(), 0.0);
  // The old frame: n = the scapula's +x axis (TS → AC). The measured angle between the two
  // normals (docs/sharing-problem.md §4): TS → GH lies 19.6° below TS → AC in the scapular plane,
  // the 4.2° inclination takes back 4.2° of it and the 1.23° retroversion adds a little.
  const double old_new = angleDeg(f.normal_B, Vec3::UnitX());
  RecordProperty("old_new_normal_deg", std::to_string(old_new));
  EXPECT_NEAR(angleDeg(quentalFrame(0.0, 0.0).normal_B, Vec3::UnitX()), 19.60, 0.01);
  EXPECT_NEAR(old_new, 15.45, 0.01);
  // The old frame is version 0, inclination 19.6° of this construction (its normal and 0° axis).
  const double old_inclination = angleDeg(quentalFrame(0.0, 0.0).normal_B, Vec3::UnitX());
  const ScapularGlenoidFrame old = quentalFrame(0.0, old_inclination);
  EXPECT_LT(angleDeg(old.normal_B, Vec3::UnitX()), 0.01);
  EXPECT_LT(angleDeg(old.superior_B, Vec3::UnitY()), 0.01);
}

TEST(GlenoidFrame, HeadRadiusPlacesTheGlenoidCentreAndDefaultsAreChurchills) {
  const ScapularGlenoidFrame f = scapularGlenoidFrame(quentalModel(), "Scapula", "GH");
  EXPECT_DOUBLE_EQ(f.version_deg, 1.23);
  EXPECT_DOUBLE_EQ(f.inclination_deg, 4.2);
  EXPECT_NEAR(f.head_radius_m, 0.02425, 1e-9);  // BICl's sphere about Humerus/GH
  EXPECT_TRUE(f.head_centre_B.isApprox(scapulaLandmark("GH"), 1e-15));
  EXPECT_TRUE((f.head_centre_B - f.centre_B).isApprox(f.head_radius_m * f.normal_B, 1e-15));
  // Without a head sphere the centre is GH.
  const ScapularGlenoidFrame bare =
      scapularGlenoidFrame(scapulaLandmark("AC"), scapulaLandmark("TS"), scapulaLandmark("AI"), scapulaLandmark("GH"));
  EXPECT_TRUE(bare.centre_B.isApprox(bare.head_centre_B, 1e-15));
}

TEST(GlenoidFrame, LeftScapulaIsTheMirrorImage) {
  const Mat3 M = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();  // mirror through the scapula's x-y plane
  GlenoidFrameOptions left;
  left.left_shoulder = true;
  const ScapularGlenoidFrame r = quentalFrame(5.0, 8.0);
  left.version_deg = 5.0;
  left.inclination_deg = 8.0;
  const ScapularGlenoidFrame l = scapularGlenoidFrame(M * scapulaLandmark("AC"), M * scapulaLandmark("TS"),
                                                      M * scapulaLandmark("AI"), M * scapulaLandmark("GH"), left);
  EXPECT_TRUE(l.normal_B.isApprox(M * r.normal_B, 1e-14));
  EXPECT_TRUE(l.superior_B.isApprox(M * r.superior_B, 1e-14));
  EXPECT_TRUE(l.anterior_B.isApprox(M * r.anterior_B, 1e-14));
  EXPECT_NEAR(l.R_BF().determinant(), -1.0, 1e-14);  // X anterior, Y up, Z lateral is left-handed on the left
  EXPECT_TRUE(l.inGlobal(Mat3::Identity()).ninetyDirection_G().isApprox(l.anterior_B, 1e-14));
}

TEST(GlenoidFrame, RejectsDegenerateInput) {
  const Vec3 ts(0, 0, 0), ac(0.1, 0, 0), gh(0.1, -0.02, 0);
  EXPECT_THROW(scapularGlenoidFrame(ac, ts, Vec3(0.2, 0, 0), gh), std::invalid_argument);                 // collinear
  EXPECT_THROW(scapularGlenoidFrame(ac, ts, Vec3(0, -0.1, 0), Vec3(0, 0, 0.05)), std::invalid_argument);  // GH over TS
  GlenoidFrameOptions o;
  o.version_deg = 90.0;
  EXPECT_THROW(scapularGlenoidFrame(ac, ts, Vec3(0, -0.1, 0), gh, o), std::invalid_argument);
  o.version_deg = 0.0;
  o.inclination_deg = std::nan("");
  EXPECT_THROW(scapularGlenoidFrame(ac, ts, Vec3(0, -0.1, 0), gh, o), std::invalid_argument);
  GlenoidFrameOptions missing;
  missing.angulus_inferior = "NOPE";
  try {
    scapularGlenoidFrame(quentalModel(), "Scapula", "GH", missing);
    FAIL() << "no error for a missing landmark";
  } catch (const SharingProblemError& e) {
    EXPECT_NE(std::string(e.what()).find("Scapula/NOPE"), std::string::npos) << e.what();
  }
}

TEST(GlenoidFrame, StateGivesTheHeadsLoadOnTheGlenoidInTheReportingFrame) {
  GlenohumeralStabilitySpec spec;
  spec.multiplier_offset = 0;
  const ScapularGlenoidFrame f = quentalFrame(1.23, 4.2);
  spec.glenoid = f.inGlobal(Mat3::Identity());
  // σ = +1: the glenoid pushes the humerus with R = λ, laterally (compression 120 N) and a
  // little posteriorly and superiorly; the head loads the glenoid with L = −R.
  const Vec3 R = -30.0 * f.anterior_B + 40.0 * f.superior_B + 120.0 * f.normal_B;
  const Eigen::VectorXd lambda = R;
  const GlenohumeralState s = glenohumeralState(spec, lambda);
  EXPECT_NEAR(s.compression_N, 120.0, 1e-12);
  EXPECT_TRUE(s.load_on_glenoid_N.isApprox(Vec3(30.0, -40.0, -120.0), 1e-12));  // Z = −c: into the glenoid
  EXPECT_NEAR(s.load_angle_from_normal_deg, std::atan2(50.0, 120.0) / kDeg, 1e-12);
  EXPECT_NEAR(s.load_angle_from_normal_deg, std::atan(s.shear_N / s.compression_N) / kDeg, 1e-12);
  // A reporting frame other than the stability frame (a reverse prosthesis' cup frame).
  spec.reporting_glenoid = GlenoidFrame{Vec3::UnitZ(), Vec3::UnitY(), -1};
  const GlenohumeralState r = glenohumeralState(spec, lambda);
  EXPECT_TRUE(r.load_on_glenoid_N.isApprox(-R, 1e-12));  // e90 = −(Z × Y) = X
  EXPECT_NEAR(r.compression_N, 120.0, 1e-12);            // the stability frame is unchanged
}

TEST(GlenoidFrame, ReportedForceIsTheGhReactionOfASolveInTheFrame) {
  motion::AbductionOptions mo;
  mo.start_deg = 30.0;
  mo.end_deg = 90.0;
  mo.duration_s = 1.0;
  mo.rate_hz = 10.0;
  const MusculoskeletalModel& model = quentalModel();
  const Model& skel = model.skeleton();
  const motion::Motion mot = motion::generateAbduction(skel, mo);
  AnalysisOptions o;
  o.glenoid.version_deg = 3.0;
  o.glenoid.inclination_deg = 7.0;
  const SharingAnalysis a = analyseSharing(model, mot, o);
  ASSERT_TRUE(a.solution.success());
  ASSERT_TRUE(a.glenoid.has_value());
  EXPECT_DOUBLE_EQ(a.glenoid->version_deg, 3.0);
  const auto states = glenohumeralStates(a.problem, a.solution);
  ASSERT_EQ(static_cast<int>(states.size()), mot.frames());
  const int gh = *skel.findConstraint("GH"), scapula = *skel.findBody("Scapula");
  Workspace ws(skel);
  for (int t = 0; t < mot.frames(); ++t) {
    setPositions(skel, ws, mot.q.col(t));
    // The reaction on body B of GH (the humerus), global, into the glenoid axes of the scapula.
    const Vec3 R_G = a.reaction_force_N.block<3, 1>(3 * gh, t);
    const Vec3 L_F = -(a.glenoid->R_BF().transpose() * ws.frames[scapula].R_GB.transpose() * R_G);
    const GlenohumeralState& s = states[t].front();
    EXPECT_LT((s.load_on_glenoid_N - L_F).norm(), 1e-8 * R_G.norm()) << "frame " << t;
    EXPECT_NEAR(s.load_on_glenoid_N.z(), -s.compression_N, 1e-8 * R_G.norm());
    EXPECT_NEAR(s.load_angle_from_normal_deg, std::atan2(std::hypot(L_F.x(), L_F.y()), -L_F.z()) / kDeg, 1e-8);
    EXPECT_GT(s.compression_N, 0.0);
    EXPECT_LT(L_F.z(), 0.0);  // the head presses medially into the glenoid
  }
  const nlohmann::json j = analysisSummary(a);
  ASSERT_TRUE(j.contains("glenoid_frame"));
  EXPECT_DOUBLE_EQ(j["glenoid_frame"]["inclination_deg"].get<double>(), 7.0);
}

}  // namespace
}  // namespace girdle
