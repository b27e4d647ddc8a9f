// MovingPathPoints (geometry/moving_points.hpp) and the ForceSet import of the thoracoscapular
// subject models.
//
// A small model computed by hand: an arm on a pin about z at the ground origin, a path from a
// ground point A over a ground MovingPathPoint B (a function of the pin angle q) to an arm
// point C. Its length is |B(q) − A| + |C(q) − B(q)|. OpenSim's generalised force of a unit
// tension skips the segment A–B (both points on the ground) and, on B–C, adds the moving
// point's mobility force, so its moment arm is −∂|C − B|/∂q, while −dL/dq also holds
// −u_AB·B'(q): both statements are checked against central differences of the lengths. A
// second path, arm → ground moving point → arm, crosses bodies on both sides: its moment arm
// is −dL/dq. The lengthening velocity is dL/dq q̇ in both (OpenSim differentiates every
// segment). Beyond the coordinate's range the point stays at the range end (OpenSim's clamp)
// while the mobility force keeps the unclamped derivative, as OpenSim's getdPointdQ.
//
// The subject models: 33 muscles and 17 CoordinateActuators come in; the five LatissimusDorsi
// points sit at OpenSim's location for the IK file's shoulder_elv at every frame; the
// LatissimusDorsi lengths are continuous along ABD01, FLX01 and SHRUG01 and their lengthening
// velocities agree with the lengths' differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "geometry/moving_points.hpp"
#include "geometry/path_evaluation.hpp"
#include "io/osim_muscle_reader.hpp"
#include "io/storage.hpp"
#include "motion/opensim_motion.hpp"
#include "multibody/assembly.hpp"
#include "multibody/joint_coordinate_set.hpp"
#include "multibody/workspace.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/thoracoscapular-forces/";  // the 100 Hz motions
const std::string kModels = std::string(GIRDLE_TEST_DATA) + "/thoracoscapular/";      // the subject models

// Spline of B's x location: four knots, so the spline is their cubic.
const std::vector<double> kKnots = {-1.0, 0.0, 1.0, 2.0};
const std::vector<double> kValues = {-0.05, 0.0, 0.02, 0.01};

std::string path(const std::string& name, const std::string& points) {
  return R"(
      <Thelen2003Muscle name=")" +
         name + R"(">
        <max_isometric_force>100</max_isometric_force>
        <optimal_fiber_length>0.1</optimal_fiber_length>
        <tendon_slack_length>0.2</tendon_slack_length>
        <GeometryPath name="geometrypath"><PathPointSet><objects>)" +
         points + R"(</objects></PathPointSet></GeometryPath>
      </Thelen2003Muscle>)";
}

std::string movingPoint(const std::string& name) {
  std::ostringstream k, v;
  for (double x : kKnots) k << x << ' ';
  for (double y : kValues) v << y << ' ';
  return R"(
          <MovingPathPoint name=")" +
         name + R"(">
            <socket_parent_frame>/ground</socket_parent_frame>
            <socket_x_coordinate>/jointset/shoulder/q</socket_x_coordinate>
            <socket_y_coordinate>/jointset/shoulder/q</socket_y_coordinate>
            <x_location><SimmSpline><x>)" +
         k.str() + "</x><y>" + v.str() + R"(</y></SimmSpline></x_location>
            <y_location><MultiplierFunction><function><LinearFunction><coefficients>0.02 0.15</coefficients></LinearFunction></function><scale>2</scale></MultiplierFunction></y_location>
            <z_location><Constant><value>0.01</value></Constant></z_location>
          </MovingPathPoint>)";
}

std::string fixedPoint(const std::string& name, const std::string& frame, const std::string& at) {
  return "<PathPoint name=\"" + name + "\"><socket_parent_frame>" + frame + "</socket_parent_frame><location>" + at +
         "</location></PathPoint>";
}

const std::string kModel = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="moving">
    <gravity>0 -9.81 0</gravity>
    <Ground name="ground"/>
    <BodySet name="bodyset"><objects>
      <Body name="arm"><mass>1</mass><mass_center>0.1 0 0</mass_center><inertia>0.01 0.01 0.01 0 0 0</inertia></Body>
    </objects></BodySet>
    <JointSet name="jointset"><objects>
      <PinJoint name="shoulder">
        <socket_parent_frame>ground_offset</socket_parent_frame>
        <socket_child_frame>arm_offset</socket_child_frame>
        <coordinates><Coordinate name="q"><default_value>0.3</default_value><range>-0.5 1.5</range></Coordinate></coordinates>
        <frames>
          <PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="arm_offset"><socket_parent>/bodyset/arm</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
        </frames>
      </PinJoint>
    </objects></JointSet>
    <ForceSet name="forceset"><objects>)" +
                           path("ground_moving_arm", fixedPoint("A", "/ground", "-0.1 0.2 0") + movingPoint("B") +
                                                         fixedPoint("C", "/bodyset/arm", "0.3 0 0")) +
                           path("arm_moving_arm", fixedPoint("D", "/bodyset/arm", "0.2 0.05 0") + movingPoint("E") +
                                                      fixedPoint("F", "/bodyset/arm", "0.35 -0.02 0")) +
                           R"(
    </objects></ForceSet>
  </Model>
</OpenSimDocument>
)";

struct Small {
  OsimModel osim;
  std::vector<MuscleSegment> muscles;
};

const Small& small() {
  static const Small s = [] {
    Small out{readOsimString(kModel, "moving.osim"), {}};
    std::vector<std::string> warnings;
    out.muscles = readOsimForceSet(kModel, "moving.osim", out.osim, {}, warnings).muscles;
    return out;
  }();
  return s;
}

/// B(q) by hand: the cubic through the knots (FMM: four knots give their cubic; outside, the
/// end tangent), 2 (0.02 q + 0.15), 0.01; the location is taken at q clamped to [−0.5, 1.5].
Vec3 handB(double q) {
  const SimmSpline s(kKnots, kValues);
  const double c = std::clamp(q, -0.5, 1.5);
  return {s.value(c), 2.0 * (0.02 * c + 0.15), 0.01};
}
Vec3 handBDerivative(double q) {
  const SimmSpline s(kKnots, kValues);
  return {s.derivative(q), 0.04, 0.0};  // unclamped, as OpenSim's getdPointdQ
}
Vec3 armPoint(const Vec3& p, double q) { return Eigen::AngleAxisd(q, Vec3::UnitZ()).toRotationMatrix() * p; }

struct Evaluated {
  PathState state;
  double moment_arm = 0.0;   // Q · T_q: OpenSim's moment arm
  double lengthening = 0.0;  // L̇ at q̇ = 0.7
};

Evaluated evaluate(int muscle, double q) {
  const Small& s = small();
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, q), xd = Eigen::VectorXd::Constant(1, 0.7);
  const CartesianState st = composeState(s.osim.model, s.osim.joints, x, xd, Eigen::VectorXd::Zero(1));
  Workspace ws(s.osim.model);
  setPositions(s.osim.model, ws, st.q);
  setVelocities(s.osim.model, ws, st.v);
  Evaluated e;
  e.state = evaluatePath(s.muscles[static_cast<std::size_t>(muscle)].path, ws.frames);
  const JointCoordinateSet set(s.osim.model, s.osim.joints);
  const Eigen::VectorXd Q = -lengthGradient(e.state, s.osim.model.bodyCount());
  e.moment_arm = Q.dot(set.tangentsAt(x).col(0));
  e.lengthening = lengtheningVelocity(e.state, ws.twists);
  return e;
}

double length(int muscle, double q) { return evaluate(muscle, q).state.length; }
double dLdq(int muscle, double q, double h = 1e-6) {
  return (length(muscle, q + h) - length(muscle, q - h)) / (2.0 * h);
}

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(MovingPathPoint, LengthIsTheHandComputedOne) {
  const Vec3 A(-0.1, 0.2, 0.0), C0(0.3, 0.0, 0.0), D0(0.2, 0.05, 0.0), F0(0.35, -0.02, 0.0);
  for (const double q : {-0.8, -0.5, 0.0, 0.3, 0.9, 1.5, 1.7}) {
    const Vec3 B = handB(q);
    EXPECT_NEAR(length(0, q), (B - A).norm() + (armPoint(C0, q) - B).norm(), 1e-14) << q;
    EXPECT_NEAR(length(1, q), (B - armPoint(D0, q)).norm() + (armPoint(F0, q) - B).norm(), 1e-14) << q;
  }
}

// OpenSim's convention: the segment within the ground (A–B) adds nothing, not even B's own
// motion; −dL/dq differs from the moment arm by exactly that segment's −u_AB·B'(q).
TEST(MovingPathPoint, MomentArmIsOpenSimsGeneralisedForceAndDiffersFromMinusDLdq) {
  const Vec3 A(-0.1, 0.2, 0.0), C0(0.3, 0.0, 0.0);
  for (const double q : {-0.3, 0.0, 0.3, 0.9, 1.4}) {
    const Evaluated e = evaluate(0, q);
    const double h = 1e-6;
    const double dBC =
        ((armPoint(C0, q + h) - handB(q + h)).norm() - (armPoint(C0, q - h) - handB(q - h)).norm()) / (2 * h);
    EXPECT_NEAR(e.moment_arm, -dBC, 1e-8) << q;
    const Vec3 u_AB = (handB(q) - A).normalized();
    const double skipped = u_AB.dot(handBDerivative(q));
    EXPECT_GT(std::abs(skipped), 1e-3) << q;  // the difference is not negligible here
    EXPECT_NEAR(e.moment_arm - (-dLdq(0, q)), skipped, 1e-8) << q;
    EXPECT_NEAR(e.lengthening, 0.7 * dLdq(0, q), 1e-8) << q;
  }
}

// Both segments of the moving point cross bodies: OpenSim's moment arm is −dL/dq.
TEST(MovingPathPoint, BetweenTwoBodiesTheMomentArmIsMinusDLdq) {
  for (const double q : {-0.3, 0.2, 1.1}) {
    const Evaluated e = evaluate(1, q);
    EXPECT_NEAR(e.moment_arm, -dLdq(1, q), 1e-8) << q;
    EXPECT_NEAR(e.lengthening, 0.7 * dLdq(1, q), 1e-8) << q;
    ASSERT_EQ(e.state.coordinate_terms.size(), 1u);
    EXPECT_NEAR(e.state.coordinate_terms[0].force_derivative, e.state.coordinate_terms[0].length_derivative, 1e-15);
  }
}

// Beyond the range the location stays at the range end (the length follows C only), while the
// generalised force keeps B'(q) at the unclamped q (OpenSim's getdPointdQ).
TEST(MovingPathPoint, LocationClampedToTheRangeDerivativeNot) {
  const Vec3 C0(0.3, 0.0, 0.0), F0(0.35, -0.02, 0.0), D0(0.2, 0.05, 0.0);
  const double q = 1.7, h = 1e-6;
  const Evaluated e = evaluate(1, q);
  const Vec3 B = handB(q);
  EXPECT_EQ(B, handB(1.5));
  // −dL/dq with B held: only D and F move.
  const auto arms = [&](double a) { return (B - armPoint(D0, a)).norm() + (armPoint(F0, a) - B).norm(); };
  const double dL = (arms(q + h) - arms(q - h)) / (2 * h);
  EXPECT_NEAR(-dLdq(1, q), -dL, 1e-8);
  const Vec3 u_in = (B - armPoint(D0, q)).normalized(), u_out = (armPoint(F0, q) - B).normalized();
  const double moving = (u_in - u_out).dot(handBDerivative(q));
  EXPECT_NEAR(e.moment_arm, -dL - moving, 1e-8);
  (void)C0;
}

// Every unsupported element of a ForceSet in one error, with its line.
TEST(OsimForceSet, UnsupportedElementsAreListedTogether) {
  std::string xml = kModel;
  const std::string extra = R"(
      <PathActuator name="pa"><GeometryPath><PathPointSet><objects/></PathPointSet></GeometryPath></PathActuator>
      <Thelen2003Muscle name="cond">
        <max_isometric_force>100</max_isometric_force><optimal_fiber_length>0.1</optimal_fiber_length><tendon_slack_length>0.2</tendon_slack_length>
        <GeometryPath><PathPointSet><objects>
          <PathPoint name="c1"><socket_parent_frame>/ground</socket_parent_frame><location>0 0 0</location></PathPoint>
          <ConditionalPathPoint name="c2"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.1 0</location></ConditionalPathPoint>
          <MovingPathPoint name="c3"><socket_parent_frame>/ground</socket_parent_frame>
            <socket_x_coordinate>/jointset/shoulder/q</socket_x_coordinate>
            <x_location><NaturalCubicSpline><x>0 1</x><y>0 1</y></NaturalCubicSpline></x_location>
            <y_location><Constant><value>0</value></Constant></y_location><z_location><Constant><value>0</value></Constant></z_location>
          </MovingPathPoint>
          <PathPoint name="c4"><socket_parent_frame>/bodyset/arm</socket_parent_frame><location>0.1 0 0</location></PathPoint>
        </objects></PathPointSet></GeometryPath>
      </Thelen2003Muscle>
      <ExpressionBasedCoordinateForce name="spring"><coordinate>q</coordinate></ExpressionBasedCoordinateForce>)";
  xml.insert(xml.find("    </objects></ForceSet>"), extra);
  const OsimModel osim = readOsimString(xml, "broken.osim");
  std::vector<std::string> warnings;
  try {
    readOsimForceSet(xml, "broken.osim", osim, {}, warnings);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("4 element(s) girdle does not import"), std::string::npos) << m;
    for (const char* part :
         {"PathActuator pa", "ConditionalPathPoint c2", "NaturalCubicSpline", "ExpressionBasedCoordinateForce spring"})
      EXPECT_NE(m.find(part), std::string::npos) << part << "\n" << m;
    // Lines: the PathActuator is on the line after the inserted newline's first line.
    std::istringstream in(xml);
    int line = 0, pa_line = 0;
    for (std::string l; std::getline(in, l);) {
      ++line;
      if (l.find("<PathActuator") != std::string::npos) pa_line = line;
    }
    EXPECT_NE(m.find("line " + std::to_string(pa_line) + ": PathActuator pa"), std::string::npos) << m;
  }
}

// The subject models' force sets: 33 muscles, 17 actuators, five moving points.
TEST(OsimForceSet, ThoracoscapularSubjectModelsImport) {
  for (const char* file : {"TSM_subject_noWeight.osim", "TSM_subject_2kgWeight.osim"}) {
    const OsimModel osim = readOsimFile(kModels + file);
    std::vector<std::string> warnings;
    const OsimForceSet f = readOsimForceSetFile(kModels + file, osim, {}, warnings);
    EXPECT_EQ(f.muscles.size(), 33u) << file;
    ASSERT_EQ(f.actuators.size(), 17u) << file;
    int moving = 0;
    for (const MuscleSegment& m : f.muscles) moving += static_cast<int>(m.path.moving_points.size());
    EXPECT_EQ(moving, 5) << file;
    const CoordinateActuator& ty = f.actuators[4];
    EXPECT_EQ(ty.name, "ground_thorax_ty_actuator");
    EXPECT_EQ(ty.coordinate_name, "ground_thorax_ty");
    EXPECT_EQ(ty.optimal_force, 500.0);
    EXPECT_TRUE(std::isinf(ty.min_control) && ty.min_control < 0.0);
    EXPECT_TRUE(std::isinf(ty.max_control) && ty.max_control > 0.0);
  }
}

// At every frame of ABD01 the LatissimusDorsi moving points are where OpenSim puts them for
// the file's shoulder_elv: scale · (y0 + (y1 − y0) (q − x0)/(x1 − x0)) per axis, from the
// file's two-knot splines, recovered from the poses alone.
TEST(OsimForceSet, LatissimusPointsFollowShoulderElevation) {
  const std::string file = kModels + "TSM_subject_noWeight.osim";
  const OsimModel osim = readOsimFile(file);
  std::vector<std::string> warnings;
  const OsimForceSet f = readOsimForceSetFile(file, osim, {}, warnings);
  const std::string xml = fileText(file);
  // The file's own numbers of LatissimusDorsi1-P3 (x: 0 3.14159 / -0.122564 -0.123775 ×
  // 1.0612312317773778; y: -0.098615 -0.106769 × 1.0205298305643478; z: 0.101016 0.114972 ×
  // 1.0652527801472091), checked to be in the file.
  for (const char* s : {"<y> -0.122564 -0.123775</y>", "<y> -0.098615 -0.106769</y>", "<y> 0.101016 0.114972</y>"})
    ASSERT_NE(xml.find(s), std::string::npos) << s;
  auto hand = [](double q) {
    const double t = q / 3.14159;
    return Vec3(1.0612312317773778 * (-0.122564 + t * (-0.123775 + 0.122564)),
                1.0205298305643478 * (-0.098615 + t * (-0.106769 + 0.098615)),
                1.0652527801472091 * (0.101016 + t * (0.114972 - 0.101016)));
  };
  const MuscleSegment* lat = nullptr;
  for (const MuscleSegment& m : f.muscles)
    if (m.name == "LatissimusDorsi_S") lat = &m;
  ASSERT_NE(lat, nullptr);
  const int thorax = *osim.model.findBody("thorax");
  const Table t = readStorage(kDir + "ABD01.mot");
  const motion::Motion mot = motion::openSimCoordinateMotion(osim, t, {}, "ABD01.mot");
  const int elv = t.column("shoulder_elv");
  Workspace ws(osim.model);
  double worst = 0.0;
  for (int k = 0; k < mot.frames(); ++k) {
    setPositions(osim.model, ws, mot.q.col(k));
    const PathState s = evaluatePath(lat->path, ws.frames);
    const auto p3 = std::find_if(s.points.begin(), s.points.end(), [](const PathPoint& p) {
      return p.kind == PathPointKind::kFixed && p.element == 2;  // LatissimusDorsi1-P3
    });
    ASSERT_NE(p3, s.points.end());
    const Vec3 opensim = p3->p_BP_B + osim.mass_center[static_cast<std::size_t>(thorax)];
    worst = std::max(worst, (opensim - hand(t.data(k, elv) * std::numbers::pi / 180.0)).norm());
  }
  EXPECT_LT(worst, 1e-12);
}

// Continuity: along ABD01, FLX01 and SHRUG01 (low-passed at 6 Hz as OpenSim's tools would, so
// that the IK noise does not hide a jump) no length of a path with moving points jumps: each
// frame-to-frame change is what the lengthening velocities at its two ends integrate to
// (trapezoid rule), and the lengthening velocity agrees with the lengths' central differences.
// The earlier defect these catch, a branch flip of shoulder_elv, moved LatissimusDorsi by 1 cm.
TEST(OsimForceSet, LatissimusLengthsAreContinuousAlongMeasuredMotions) {
  const std::string file = kModels + "TSM_subject_noWeight.osim";
  const OsimModel osim = readOsimFile(file);
  std::vector<std::string> warnings;
  const OsimForceSet f = readOsimForceSetFile(file, osim, {}, warnings);
  motion::OpenSimMotionOptions o;
  o.lowpass_hz = 6.0;
  for (const char* trial : {"ABD01.mot", "FLX01.mot", "SHRUG01.mot"}) {
    const motion::Motion mot = motion::openSimCoordinateMotion(osim, readStorage(kDir + trial), o, trial);
    Workspace ws(osim.model);
    for (const MuscleSegment& m : f.muscles) {
      if (m.path.moving_points.empty()) continue;
      std::vector<double> L, V;
      for (int k = 0; k < mot.frames(); ++k) {
        setPositions(osim.model, ws, mot.q.col(k));
        setVelocities(osim.model, ws, mot.v.col(k));
        const PathState s = evaluatePath(m.path, ws.frames);
        L.push_back(s.length);
        V.push_back(lengtheningVelocity(s, ws.twists));
      }
      double defect = 0.0, mismatch = 0.0, vmax = 0.0, step = 0.0;
      for (std::size_t k = 0; k + 1 < L.size(); ++k) {
        const double dt = mot.time[static_cast<Eigen::Index>(k + 1)] - mot.time[static_cast<Eigen::Index>(k)];
        defect = std::max(defect, std::abs(L[k + 1] - L[k] - 0.5 * (V[k] + V[k + 1]) * dt));
        step = std::max(step, std::abs(L[k + 1] - L[k]));
        vmax = std::max(vmax, std::abs(V[k]));
        if (k == 0) continue;
        const double dt2 = mot.time[static_cast<Eigen::Index>(k + 1)] - mot.time[static_cast<Eigen::Index>(k - 1)];
        mismatch = std::max(mismatch, std::abs((L[k + 1] - L[k - 1]) / dt2 - V[k]));
      }
      EXPECT_LT(defect, 2e-5) << trial << " " << m.name << " (largest step " << step << " m)";
      EXPECT_LT(mismatch, 2e-3) << trial << " " << m.name << " (largest |v| " << vmax << " m/s)";
      RecordProperty(std::string(trial) + "_" + m.name + "_defect_m", std::to_string(defect));
    }
  }
}

// The same two statements on the thoracoscapular model: about shoulder_elv, girdle's moment arm
// of each LatissimusDorsi (OpenSim's generalised force of a unit tension) equals −dL/dq (central
// differences along the coordinate, the others held) plus the moving terms OpenSim leaves out,
// length_derivative − force_derivative; those terms are of the order of millimetres.
TEST(OsimForceSet, LatissimusMomentArmsAboutShoulderElevation) {
  const std::string file = kModels + "TSM_subject_noWeight.osim";
  const OsimModel osim = readOsimFile(file);
  std::vector<std::string> warnings;
  const OsimForceSet f = readOsimForceSetFile(file, osim, {}, warnings);
  const motion::Motion mot = motion::openSimCoordinateMotion(osim, readStorage(kDir + "ABD01.mot"), {}, "ABD01.mot");
  const JointCoordinateSet set(osim.model, osim.joints);
  const int elv = *osim.joints.findCoordinate("shoulder_elv");
  Workspace ws(osim.model);
  double largest_term = 0.0;
  for (const int k : {0, 300, 600, 900}) {
    const Eigen::VectorXd q = mot.q.col(k);
    const Eigen::VectorXd T = set.tangents(q).col(elv);
    for (const MuscleSegment& m : f.muscles) {
      if (m.path.moving_points.empty()) continue;
      setPositions(osim.model, ws, q);
      const PathState s = evaluatePath(m.path, ws.frames);
      const double r = -lengthGradient(s, osim.model.bodyCount()).dot(T);
      const double h = 1e-6;
      auto lengthAt = [&](double d) {
        setPositions(osim.model, ws, set.displaced(q, elv, d));
        return evaluatePath(m.path, ws.frames).length;
      };
      const double minus_dLdq = -(lengthAt(h) - lengthAt(-h)) / (2 * h);
      ASSERT_EQ(s.coordinate_terms.size(), 1u) << m.name;
      const CoordinateLengthTerm& t = s.coordinate_terms[0];
      EXPECT_NEAR(r, minus_dLdq + (t.length_derivative - t.force_derivative), 1e-8) << m.name << " frame " << k;
      largest_term = std::max(largest_term, std::abs(t.length_derivative - t.force_derivative));
      std::ostringstream v;
      v << "r " << r << " -dL/dq " << minus_dLdq << " left out " << t.length_derivative - t.force_derivative;
      RecordProperty(m.name + "_frame" + std::to_string(k), v.str());
    }
  }
  EXPECT_GT(largest_term, 1e-3);  // the difference is there: OpenSim's convention is not −dL/dq
}
