// CoordinateActuators in the static optimisation (optim/model_sharing_problem.hpp,
// muscles/coordinate_actuator.hpp) on a problem with a closed-form answer
// (tests/data/coordinate-actuator/README.md): an arm on a pin, one muscle of moment arm 0.24 m
// at its optimal fibre length (24 a N·m), one actuator of optimal force 2 N·m (2 u), the weight
// 4.905 N·m. OpenSim's SO minimises a² + u² (or a^p + |u|^p) subject to 24 a + 2 u = 4.905;
// the actuator's bounds are its controls'. Per frame and global alike. Then the thoracoscapular
// model's actuators: their directions are OpenSim's generalised speeds, and a unit generalised
// force on each does the power of that speed.
#include <gtest/gtest.h>

#include <cmath>

#include "io/builtin_models.hpp"
#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "motion/opensim_motion.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"
#include "optim/sharing_analysis.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/coordinate-actuator/";
const std::string kModel = kDir + "pin_muscle_actuator.osim";
constexpr double kWeightTorque = 2.0 * 9.81 * 0.25;  // N·m

SharingAnalysis solve(const MusculoskeletalModel& model, SharingMode mode, double exponent = 2.0) {
  const motion::Motion mot =
      motion::openSimCoordinateMotion(readOsimFile(kModel), readStorage(kDir + "static.mot"), {}, "static.mot");
  AnalysisOptions o;
  o.mode = mode;
  o.objective = ObjectiveKind::kActivationPower;
  o.objective_exponent = exponent;
  o.coupling = o.stability = o.reserves = o.passive = false;  // OpenSim's SO, as `girdle solve` sets it for .osim
  return analyseSharing(model, mot, o);
}

}  // namespace

TEST(CoordinateActuators, ClosedFormStaticOptimisation) {
  const MusculoskeletalModel model = loadMusculoskeletalModel(kModel);
  ASSERT_EQ(model.actuatorCount(), 1);
  const double a = 24.0 * kWeightTorque / 580.0, u = 2.0 * kWeightTorque / 580.0;  // 0.20296552, 0.01691379
  for (const SharingMode mode : {SharingMode::kPerFrame, SharingMode::kGlobal}) {
    const SharingAnalysis r = solve(model, mode);
    ASSERT_EQ(r.reserve_names, std::vector<std::string>{"q_actuator"});
    ASSERT_EQ(r.frames(), 5);
    for (int t = 0; t < r.frames(); ++t) {
      EXPECT_EQ(r.solution.frames[t].status, SolveStatus::kOptimal);
      EXPECT_NEAR(r.solution.activations(0, t), a, 1e-7) << t;
      EXPECT_NEAR(r.solution.reserves(0, t), u, 1e-7) << t;
      EXPECT_NEAR(r.reserves(0, t), 2.0 * u, 2e-7) << t;  // the actuator's force, N·m
      EXPECT_NEAR(r.forces.tendon(0, t), 100.0 * a, 1e-5) << t;
      EXPECT_LT(r.solution.frames[t].max_equation_residual, 1e-8) << t;
    }
  }
}

// OpenSim's exponent counts the actuator too: 3a² = 24λ, 3u² = 2λ, so u = a/√12.
TEST(CoordinateActuators, ActivationExponentAppliesToActuators) {
  const MusculoskeletalModel model = loadMusculoskeletalModel(kModel);
  const SharingAnalysis r = solve(model, SharingMode::kPerFrame, 3.0);
  const double a = kWeightTorque / (24.0 + 2.0 / std::sqrt(12.0));
  EXPECT_NEAR(r.solution.activations(0, 2), a, 1e-6);
  EXPECT_NEAR(r.solution.reserves(0, 2), a / std::sqrt(12.0), 1e-6);
}

// max_control bounds the actuator's control: u = 0.01, the muscle takes the rest.
TEST(CoordinateActuators, ControlBoundsAreTheActuatorsBounds) {
  const MusculoskeletalModel base = loadMusculoskeletalModel(kModel);
  std::vector<CoordinateActuator> actuators = base.actuators();
  actuators[0].max_control = 0.01;
  const MusculoskeletalModel model(base.skeleton(), base.segments(), actuators);
  const SharingAnalysis r = solve(model, SharingMode::kPerFrame);
  EXPECT_NEAR(r.solution.reserves(0, 1), 0.01, 1e-7);
  EXPECT_NEAR(r.solution.activations(0, 1), (kWeightTorque - 0.02) / 24.0, 1e-7);
  // And a negative-only actuator cannot help lift: the muscle lifts alone.
  actuators[0].max_control = 0.0;
  actuators[0].min_control = -1.0;
  const SharingAnalysis neg =
      solve(MusculoskeletalModel(base.skeleton(), base.segments(), actuators), SharingMode::kPerFrame);
  EXPECT_NEAR(neg.solution.reserves(0, 1), 0.0, 1e-6);
  EXPECT_NEAR(neg.solution.activations(0, 1), kWeightTorque / 24.0, 1e-6);
}

// The thoracoscapular actuators: Sᵀ of each does, per unit generalised force, the power of
// OpenSim's speed of its coordinate: d·v = q̇ for the CustomJoint coordinates and winging,
// ω_FM·e_k in F for the scapula's abduction, elevation and upward rotation.
TEST(CoordinateActuators, ThoracoscapularDirectionsAreOpenSimsSpeeds) {
  const std::string file = std::string(GIRDLE_TEST_DATA) + "/thoracoscapular/TSM_subject_noWeight.osim";
  const OsimModel osim = readOsimFile(file);
  const MusculoskeletalModel model = loadMusculoskeletalModel(file);
  ASSERT_EQ(model.actuatorCount(), 17);
  const Eigen::Index nc = static_cast<Eigen::Index>(osim.joints.coordinates.size());
  Eigen::VectorXd x = osim.joints.defaultValues(), xd(nc);
  for (Eigen::Index c = 0; c < nc; ++c) xd[c] = 0.2 - 0.03 * static_cast<double>(c);
  x[*osim.joints.findCoordinate("shoulder_elv")] = 1.1;
  x[*osim.joints.findCoordinate("plane_elv")] = 0.6;
  const CartesianState s = composeState(osim.model, osim.joints, x, xd, Eigen::VectorXd::Zero(nc));
  Workspace ws(osim.model);
  setPositions(osim.model, ws, s.q);
  const int abd = *osim.joints.findCoordinate("scapula_abduction");
  const Mat3 Rx = Eigen::AngleAxisd(x[abd], Vec3::UnitX()).toRotationMatrix();
  const Mat3 Ry = Eigen::AngleAxisd(x[abd + 1], Vec3::UnitY()).toRotationMatrix();
  const Vec3 w_F =
      xd[abd] * Vec3::UnitX() + xd[abd + 1] * (Rx * Vec3::UnitY()) + xd[abd + 2] * (Rx * Ry * Vec3::UnitZ());
  for (const CoordinateActuator& a : model.actuators()) {
    const ActuatorDirection d = actuatorDirection(a, ws.frames);
    double power = d.force.head<6>().dot(s.v.segment<6>(6 * d.child));
    if (d.parent != kGround) power += d.force.tail<6>().dot(s.v.segment<6>(6 * d.parent));
    const int c = a.coordinate;
    const double expected = c >= abd && c < abd + 3 ? w_F[c - abd] : xd[c];
    EXPECT_NEAR(power, expected, 1e-9) << a.name;
  }
}
