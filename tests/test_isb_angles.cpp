// ISB joint angles (motion/isb_angles.hpp) and the Y-X-Z / Y-X-Y sequences
// (motion/euler_angles.hpp): poses built from chosen angles give them back, round trips away
// from and at the singularities, the model's reference pose against the independently measured
// values, composition (AC = SCᵀ ST, HT = ST GH), the data's signs along the abduction, and the
// AA option.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "io/builtin_models.hpp"
#include "io/model_reader.hpp"
#include "motion/euler_angles.hpp"
#include "motion/isb_angles.hpp"
#include "multibody/euler_parameters.hpp"

#include "quental_fixtures.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

using test::quental;

constexpr double kDeg = std::numbers::pi / 180.0;

const IsbKinematics& isb() {
  static const IsbKinematics k(quental());
  return k;
}

const ShoulderKinematics& shoulder() {
  static const ShoulderKinematics sk(quental());
  return sk;
}

void setOrientation(Eigen::VectorXd& q, int body, const Mat3& R_GB) {
  q.segment<4>(kPositionCoordinatesPerBody * body + 3) = eulerParametersFromMatrix(R_GB);
}

/// Puts a bone's ISB frame at R_GF: R_GB = R_GF (frame in body)ᵀ.
void placeFrame(Eigen::VectorXd& q, IsbBone bone, int body, const Mat3& R_GF) {
  setOrientation(q, body, R_GF * isb().frameInBody(bone).transpose());
}

void expectVecNear(const Vec3& a, const Vec3& b, double tol, const std::string& what) {
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), tol) << what << ": " << a.transpose() << " vs " << b.transpose();
}

void expectRotationNear(const Mat3& A, const Mat3& B, double tol, const std::string& what) {
  EXPECT_LT((A - B).cwiseAbs().maxCoeff(), tol) << what << "\n" << A << "\nvs\n" << B;
}

Vec3 deg(double a, double b, double c) { return Vec3(a, b, c) * kDeg; }

}  // namespace

TEST(EulerYXZ, MatrixIsTheProductAboutMovingAxes) {
  const Vec3 a = deg(30, -20, 50);
  expectRotationNear(rotationYXZ(a), axisRotation(1, a[0]) * axisRotation(0, a[1]) * axisRotation(2, a[2]), 1e-15,
                     "Y-X-Z");
  expectRotationNear(rotationYXY(a), axisRotation(1, a[0]) * axisRotation(0, a[1]) * axisRotation(1, a[2]), 1e-15,
                     "Y-X-Y");
}

TEST(EulerYXZ, RandomRoundTripsAwayFromSingularities) {
  std::mt19937 rng(20050401);
  std::uniform_real_distribution<double> any(-179.0, 179.0), tilt(-85.0, 85.0), elev(-175.0, -5.0);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 yxz = deg(any(rng), tilt(rng), any(rng));
    expectVecNear(anglesYXZ(rotationYXZ(yxz)), yxz, 1e-10, "Y-X-Z round trip");
    const Vec3 yxy = deg(any(rng), elev(rng), any(rng));
    expectVecNear(anglesYXY(rotationYXY(yxy)), yxy, 1e-10, "Y-X-Y round trip");
    // And rotation → angles → rotation for any rotation.
    const Mat3 R = rotationAbout(Vec3(any(rng), any(rng), any(rng)), any(rng) * kDeg);
    expectRotationNear(rotationYXZ(anglesYXZ(R)), R, 1e-12, "R -> Y-X-Z -> R");
    expectRotationNear(rotationYXY(anglesYXY(R)), R, 1e-12, "R -> Y-X-Y -> R");
    const Vec3 b = anglesYXY(R);
    EXPECT_LE(b[1], 0.0);
    EXPECT_GE(b[1], -std::numbers::pi);
  }
}

TEST(EulerYXZ, SingularitiesAreDeterministic) {
  // Y-X-Y at b = 0: only a + c is defined; it is kept in a, c = 0.
  expectVecNear(anglesYXY(rotationYXY(deg(20, 0, 50))), deg(70, 0, 0), 1e-12, "Y-X-Y b = 0");
  expectVecNear(anglesYXY(Mat3::Identity()), Vec3::Zero(), 1e-300, "identity");
  // b = −180°: only a − c; kept in a.
  const Mat3 R180 = rotationYXY(deg(20, -180, 50));
  expectVecNear(anglesYXY(R180), deg(-30, -180, 0), 1e-12, "Y-X-Y b = -180");
  expectRotationNear(rotationYXY(anglesYXY(R180)), R180, 1e-12, "Y-X-Y b = -180 rotation");
  // Y-X-Z at b = ±90°: a − c (b = +90°) or a + c (b = −90°) in a, c = 0.
  for (double b : {90.0, -90.0}) {
    const Mat3 R = rotationYXZ(deg(20, b, 50));
    const Vec3 a = anglesYXZ(R);
    EXPECT_NEAR(a[1], b * kDeg, 1e-7);
    EXPECT_EQ(a[2], 0.0);
    EXPECT_NEAR(a[0], (b > 0 ? -30.0 : 70.0) * kDeg, 1e-12);
    expectRotationNear(rotationYXZ(a), R, 1e-12, "Y-X-Z gimbal lock rotation");
  }
}

TEST(IsbAngles, NamesAndOrder) {
  const auto& n = isbAngleNames();
  EXPECT_EQ(n.front(), "isb_sc_y");
  EXPECT_EQ(n[7], "isb_st_x");
  EXPECT_EQ(n[9], "isb_ht_y1");
  EXPECT_EQ(n.back(), "isb_gh_y2");
  IsbAngles a;
  a.st = Vec3(1, 2, 3);
  a.gh = Vec3(4, 5, 6);
  const IsbAngleVector v = toVector(a);
  EXPECT_EQ(v[6], 1.0);
  EXPECT_EQ(v[8], 3.0);
  EXPECT_EQ(v[14], 6.0);
}

TEST(IsbAngles, FramesAreRightHandedAndAsDefined) {
  const Model& model = quental();
  const Eigen::VectorXd& q = shoulder().referencePose();
  for (IsbBone b : {IsbBone::kThorax, IsbBone::kClavicle, IsbBone::kScapula, IsbBone::kHumerus}) {
    const Mat3& R = isb().frameInBody(b);
    EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  }
  const auto lm = [&](const char* body, const char* name) {
    return model.landmarks()[*model.findLandmark(body, name)].p_BL_B;
  };
  // Clavicle at the reference: Z along SC → AC, X horizontal (⟂ thorax Y) and forward.
  const Mat3 C = isb().frame(q, IsbBone::kClavicle);
  const int c = shoulder().bodies().clavicle;
  const Mat3 R_C = rotationMatrix(q.segment<4>(7 * c + 3));
  expectVecNear(C.col(2), (R_C * (lm("Clavicle", "AC") - lm("Clavicle", "SC"))).normalized(), 1e-14, "clavicle Z");
  EXPECT_NEAR(C.col(0).dot(Vec3::UnitY()), 0.0, 1e-14);
  EXPECT_GT(C.col(0).x(), 0.5);
  // Scapula: Z from TS to AC, X forward, in the body frame.
  const Mat3& S = isb().frameInBody(IsbBone::kScapula);
  expectVecNear(S.col(2), (lm("Scapula", "AC") - lm("Scapula", "TS")).normalized(), 1e-14, "scapula Z");
  EXPECT_NEAR(S.col(0).dot(lm("Scapula", "AI") - lm("Scapula", "TS")), 0.0, 1e-14);
  const int s = shoulder().bodies().scapula;
  EXPECT_GT((rotationMatrix(q.segment<4>(7 * s + 3)) * S.col(0)).x(), 0.5);  // forward at the reference
  // Humerus: Y from HUC to GH, X the body's x made orthogonal.
  const Mat3& H = isb().frameInBody(IsbBone::kHumerus);
  expectVecNear(H.col(1), (lm("Humerus", "GH") - lm("Humerus", "HUC")).normalized(), 1e-14, "humerus Y");
  EXPECT_GT(H(0, 0), 0.9999);
}

TEST(IsbAngles, PosesBuiltFromAnglesGiveThemBack) {
  const ShoulderBodies& b = shoulder().bodies();
  std::mt19937 rng(981);
  std::uniform_real_distribution<double> any(-150.0, 150.0), tilt(-70.0, 70.0), elev(-170.0, -10.0);
  for (int i = 0; i < 50; ++i) {
    Eigen::VectorXd q = shoulder().referencePose();
    const Mat3 T = isb().frame(q, IsbBone::kThorax);
    // Chain: SC, then AC, then GH.
    const Vec3 sc = deg(any(rng), tilt(rng), any(rng)), ac = deg(any(rng), tilt(rng), any(rng));
    const Vec3 gh = deg(any(rng), elev(rng), any(rng));
    const Mat3 C = T * rotationYXZ(sc), S = C * rotationYXZ(ac), H = S * rotationYXY(gh);
    placeFrame(q, IsbBone::kClavicle, b.clavicle, C);
    placeFrame(q, IsbBone::kScapula, b.scapula, S);
    placeFrame(q, IsbBone::kHumerus, b.humerus, H);
    const IsbAngles a = isb().angles(q);
    expectVecNear(a.sc, sc, 1e-10, "SC");
    expectVecNear(a.ac, ac, 1e-10, "AC");
    expectVecNear(a.gh, gh, 1e-10, "GH");
    // From the thorax: ST and HT.
    const Vec3 st = deg(any(rng), tilt(rng), any(rng)), ht = deg(any(rng), elev(rng), any(rng));
    placeFrame(q, IsbBone::kScapula, b.scapula, T * rotationYXZ(st));
    placeFrame(q, IsbBone::kHumerus, b.humerus, T * rotationYXY(ht));
    const IsbAngles a2 = isb().angles(q);
    expectVecNear(a2.st, st, 1e-10, "ST");
    expectVecNear(a2.ht, ht, 1e-10, "HT");
    expectVecNear(a2.sc, sc, 1e-10, "SC (unchanged)");
  }
}

TEST(IsbAngles, ReferencePoseMatchesTheIndependentPrototype) {
  // Measured independently (numpy, Table 3 axes as the columns of R_GB), degrees: the paper's
  // pose (quental2012-paper; the default model seats the scapula on its fitted rib cage).
  const Model paper = loadModel("quental2012-paper");
  const IsbKinematics paper_isb(paper);
  const ShoulderKinematics paper_sk(paper);
  const IsbAngles a = paper_isb.angles(paper_sk.referencePose());
  expectVecNear(a.sc / kDeg, Vec3(-19.08, -27.37, 0.00), 0.05, "SC at the reference");
  expectVecNear(a.st / kDeg, Vec3(46.18, -13.96, -16.53), 0.05, "ST at the reference");
  // The model's scapula axes are van der Helm's frame of the same landmarks: ST is the DSEM
  // scapula (protraction, −lateral rotation, tilt); SC is the DSEM clavicle likewise.
  const AngleVector d = paper_sk.referenceAngles();
  expectVecNear(a.st, Vec3(d[kScapulaProtraction], -d[kScapulaLateralRotation], d[kScapulaTilt]), 0.05 * kDeg,
                "ST vs DSEM");
  expectVecNear(a.sc, Vec3(d[kClavicleProtraction], -d[kClavicleElevation], d[kClavicleAxial]), 0.05 * kDeg,
                "SC vs DSEM");
  // The arm hangs: HT elevation is −(the DSEM humeral elevation), 4.75°.
  EXPECT_NEAR(a.ht[1], -d[kHumerusElevation], 0.01 * kDeg);
}

TEST(IsbAngles, CompositionAcIsScTransposeSt) {
  const motion::Motion& m = test::defaultAbduction();
  for (int k = 0; k < m.frames(); k += 10) {
    const IsbAngles a = isb().angles(m.q.col(k));
    expectRotationNear(rotationYXZ(a.sc).transpose() * rotationYXZ(a.st), rotationYXZ(a.ac), 1e-12,
                       "R_SC^T R_ST = R_AC, frame " + std::to_string(k));
    expectRotationNear(rotationYXZ(a.st) * rotationYXY(a.gh), rotationYXY(a.ht), 1e-12,
                       "R_ST R_GH = R_HT, frame " + std::to_string(k));
  }
}

TEST(IsbAngles, AbductionHasTheSignsOfTheBonePinData) {
  // Coronal abduction (Ludewig 2009 signs): the scapula rotates upward (ST x falls), the clavicle
  // elevates (SC x falls) and retracts (SC y falls); HT stays in the plane 0 with a negative
  // elevation equal to −(DSEM elevation).
  const motion::Motion& m = test::defaultAbduction();
  const Eigen::MatrixXd a = isbAngleMatrix(isb(), m.q);
  ASSERT_EQ(a.rows(), kIsbAngleCount);
  ASSERT_EQ(a.cols(), m.frames());
  const int last = m.frames() - 1;
  EXPECT_LT(a(7, last), a(7, 0) - 20 * kDeg);  // isb_st_x
  EXPECT_LT(a(1, last), a(1, 0) - 2 * kDeg);   // isb_sc_x
  EXPECT_LT(a(0, last), a(0, 0) - 2 * kDeg);   // isb_sc_y
  for (int k = 0; k <= last; ++k) {
    EXPECT_NEAR(a(10, k), -m.angles(kHumerusElevation, k), 0.01 * kDeg) << k;
    EXPECT_NEAR(a(9, k), 0.0, 0.5 * kDeg) << k;
  }
}

TEST(IsbAngles, AaFrameNeedsAnAaLandmark) {
  // The built-in model without its (estimated) AA landmark, and with AA elsewhere.
  std::ifstream in(std::string(GIRDLE_SOURCE_DIR) + "/models/quental2012.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto aa_at = yaml.find("      AA: [");
  ASSERT_NE(aa_at, std::string::npos);
  yaml.erase(aa_at, yaml.find('\n', aa_at) + 1 - aa_at);
  const Model no_aa = readModelString(yaml, "quental2012-AA");
  try {
    const IsbKinematics k(no_aa, ScapulaFrame::kAA);
    FAIL() << "expected a MotionError";
  } catch (const MotionError& e) {
    EXPECT_NE(std::string(e.what()).find("Scapula/AA"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ScapulaFrame::kAC"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(isbAngleMatrixIfShoulder(no_aa, test::defaultAbduction().q, ScapulaFrame::kAA).size() == 0);
  EXPECT_EQ(parseScapulaFrame("aa"), ScapulaFrame::kAA);
  EXPECT_THROW(parseScapulaFrame("AI"), MotionError);

  // A model with AA at AC's place gives the AC frame's angles; with AA elsewhere, other ones.
  const std::string marker = "(Scapula frame)\n";
  const auto at = yaml.find(marker);
  ASSERT_NE(at, std::string::npos);
  const auto line = at + marker.size();
  const auto ac_line = yaml.substr(line, yaml.find('\n', line) - line);
  const std::string indent = ac_line.substr(0, ac_line.find_first_not_of(' '));
  const Model& q_model = quental();
  const Vec3 ac = q_model.landmarks()[*q_model.findLandmark("Scapula", "AC")].p_BL_B;
  const auto withAa = [&](const Vec3& p) {
    std::ostringstream l;
    l.precision(17);
    l << indent << "AA: [" << p.x() << ", " << p.y() << ", " << p.z() << "]\n";
    return readModelString(yaml.substr(0, line) + l.str() + yaml.substr(line), "quental2012+AA");
  };
  const Eigen::VectorXd& q = shoulder().referencePose();
  const Model same = withAa(ac);
  expectVecNear(IsbKinematics(same, ScapulaFrame::kAA).angles(q).st, isb().angles(q).st, 1e-14, "AA = AC");
  const Model other = withAa(ac + Vec3(-0.01, 0.0, 0.01));
  const IsbAngles o = IsbKinematics(other, ScapulaFrame::kAA).angles(q);
  EXPECT_GT((o.st - isb().angles(q).st).norm(), 1 * kDeg);
  expectVecNear(o.sc, isb().angles(q).sc, 1e-14, "AA leaves SC alone");
}
