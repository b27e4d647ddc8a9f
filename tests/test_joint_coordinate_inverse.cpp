// Joint coordinates from the poses of a joint's bodies (multibody/joint_coordinate_inverse.hpp):
// every coordinate of the thoracoscapular subject model recovered from the poses its IK
// coordinates compose, along three measured motions; the GlenoHumeral branch chosen by the
// ranges; shoulder_elv at the Y-X-Y singularity; OpenSim's speeds (rates, and the angular
// velocity of the ScapulothoracicJoint's ellipsoid mobilizer in F) against the composed
// velocities.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>

#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "motion/opensim_motion.hpp"
#include "multibody/assembly.hpp"
#include "multibody/joint_coordinate_inverse.hpp"
#include "multibody/workspace.hpp"

using namespace girdle;

namespace {

const std::string kDir = std::string(GIRDLE_TEST_DATA) + "/thoracoscapular-forces/";  // the 100 Hz motions
const std::string kModels = std::string(GIRDLE_TEST_DATA) + "/thoracoscapular/";      // the subject models

const OsimModel& tsm() {
  static const OsimModel m = readOsimFile(kModels + "TSM_subject_noWeight.osim");
  return m;
}

/// The coordinate values of every row of an IK file, in the model's coordinate order (rad, m).
Eigen::MatrixXd fileCoordinates(const OsimModel& osim, const std::string& file) {
  const Table t = readStorage(kDir + file);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(osim.joints.coordinates.size()), t.rows());
  for (std::size_t c = 0; c < osim.joints.coordinates.size(); ++c) {
    const JointCoordinate& jc = osim.joints.coordinates[c];
    const auto col = t.findColumn(jc.name);
    EXPECT_TRUE(col.has_value()) << jc.name;
    const double scale = jc.rotational && t.in_degrees ? std::numbers::pi / 180.0 : 1.0;
    x.row(static_cast<Eigen::Index>(c)) = t.data.col(*col).transpose() * scale;
  }
  return x;
}

/// The GlenoHumeral joint's inverse and the indices of its three coordinates.
struct Glenohumeral {
  JointCoordinateInverse inverse;
  int plane, elv, axial;
  explicit Glenohumeral(const OsimModel& osim)
      : inverse(jointCoordinateInverse(osim.joints, *osim.joints.findJoint("GlenoHumeral"))),
        plane(*osim.joints.findCoordinate("plane_elv")),
        elv(*osim.joints.findCoordinate("shoulder_elv")),
        axial(*osim.joints.findCoordinate("axial_rot")) {}
  /// The default coordinates with the GH angles set.
  Eigen::VectorXd at(const OsimModel& osim, double p, double e, double a) const {
    Eigen::VectorXd x = osim.joints.defaultValues();
    x[plane] = p;
    x[elv] = e;
    x[axial] = a;
    return x;
  }
};

std::vector<BodyFrame> framesAt(const OsimModel& osim, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                Eigen::VectorXd* v = nullptr) {
  const CartesianState s = composeState(osim.model, osim.joints, x, xd, Eigen::VectorXd::Zero(x.size()));
  Workspace ws(osim.model);
  setPositions(osim.model, ws, s.q);
  if (v) *v = s.v;
  return ws.frames;
}

}  // namespace

// Every joint's coordinates come back from the poses of every frame of ABD01, FLX01 and
// SHRUG01: the ScapulothoracicJoint's four (ellipsoid origin and winging), the thorax's six,
// the GlenoHumeral Y-X-Y chain on the branch its ranges allow.
TEST(JointCoordinateInverse, RecoversTheThoracoscapularCoordinatesAlongMeasuredMotions) {
  const OsimModel& osim = tsm();
  std::vector<JointCoordinateInverse> inverses;
  for (std::size_t j = 0; j < osim.joints.joints.size(); ++j)
    inverses.push_back(jointCoordinateInverse(osim.joints, static_cast<int>(j)));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(osim.joints.coordinates.size()));
  for (const char* file : {"ABD01.mot", "FLX01.mot", "SHRUG01.mot"}) {
    const Eigen::MatrixXd X = fileCoordinates(osim, file);
    double worst = 0.0, worst_residual = 0.0;
    int worst_frame = -1, max_starts = 0;
    std::string worst_coordinate;
    for (Eigen::Index k = 0; k < X.cols(); ++k) {
      const std::vector<BodyFrame> frames = framesAt(osim, X.col(k), zero);
      for (const JointCoordinateInverse& inv : inverses) {
        const JointCoordinateFit fit = fitJointCoordinates(inv, frames);
        worst_residual = std::max(worst_residual, fit.residual);
        max_starts = std::max(max_starts, fit.starts);
        for (const int c : inv.coordinates) {
          const double e = std::abs(fit.x[c] - X(c, k));
          if (e > worst) {
            worst = e;
            worst_frame = static_cast<int>(k);
            worst_coordinate = osim.joints.coordinates[static_cast<std::size_t>(c)].name;
          }
        }
      }
    }
    EXPECT_LT(worst, 1e-9) << file << ": " << worst_coordinate << " at frame " << worst_frame;
    EXPECT_LT(worst_residual, 1e-12) << file;
    {
      std::ostringstream v;
      v << worst;
      RecordProperty(std::string(file) + "_max_error_rad", v.str());
    }
    RecordProperty(std::string(file) + "_max_starts", std::to_string(max_starts));
  }
}

// The GlenoHumeral chain reaches each orientation twice; for this pose the second set of
// angles puts axial_rot outside ±π/2, so the range decides, even with a reference (the
// defaults) on the other branch's side.
TEST(JointCoordinateInverse, GlenohumeralBranchFollowsTheRanges) {
  const OsimModel& osim = tsm();
  const Glenohumeral g(osim);
  const int plane = g.plane, elv = g.elv, axial = g.axial;
  JointCoordinateInverse inv = g.inverse;
  ASSERT_EQ(inv.coordinates.size(), 3u);
  const Eigen::VectorXd x = g.at(osim, 1.2, 0.4, -1.3);
  const std::vector<BodyFrame> frames = framesAt(osim, x, Eigen::VectorXd::Zero(x.size()));
  // A reference on the far branch: the fit starts there, leaves the range, and comes back.
  inv.reference[plane] = 1.2 + std::numbers::pi - 2.0 * std::numbers::pi;
  inv.reference[elv] = -0.4;
  inv.reference[axial] = -1.3 + std::numbers::pi;
  const JointCoordinateFit fit = fitJointCoordinates(inv, frames);
  EXPECT_NEAR(fit.x[elv], 0.4, 1e-10);
  EXPECT_NEAR(fit.x[plane], 1.2, 1e-10);
  EXPECT_NEAR(fit.x[axial], -1.3, 1e-10);
  EXPECT_EQ(fit.range_violation, 0.0);
  EXPECT_GT(fit.starts, 1);
}

// At zero elevation plane_elv and axial_rot turn about nearly the same axis: only their
// combination is well defined, but shoulder_elv is (on the defaults' side of the branch
// point), and the pose is reached.
TEST(JointCoordinateInverse, ShoulderElevationAtTheYxySingularity) {
  const OsimModel& osim = tsm();
  const Glenohumeral g(osim);
  const JointCoordinateInverse& inv = g.inverse;
  const int elv = g.elv;
  for (const double e : {0.0, 1e-9, 1e-5, -1e-3}) {
    const Eigen::VectorXd x = g.at(osim, 0.7, e, 0.3);
    const std::vector<BodyFrame> frames = framesAt(osim, x, Eigen::VectorXd::Zero(x.size()));
    const JointCoordinateFit fit = fitJointCoordinates(inv, frames);
    EXPECT_NEAR(fit.x[elv], e, 1e-9) << e;
    EXPECT_LT(fit.residual, 1e-9) << e;
  }
}

// OpenSim's generalised speeds from the composed body velocities: the rate of every
// coordinate, except the ScapulothoracicJoint's three ellipsoid rotations, whose speeds are
// ω_FM in F = ẋ1 e_x + ẋ2 Rx(x1) e_y + ẋ3 Rx(x1) Ry(x2) e_z (body-fixed X-Y-Z).
TEST(JointCoordinateInverse, SpeedRowsGiveOpenSimsGeneralisedSpeeds) {
  const OsimModel& osim = tsm();
  const Eigen::MatrixXd X = fileCoordinates(osim, "ABD01.mot");
  const Eigen::Index nc = X.rows();
  Eigen::VectorXd xd(nc);
  for (Eigen::Index c = 0; c < nc; ++c) xd[c] = 0.3 + 0.1 * static_cast<double>(c % 5) - 0.05 * static_cast<double>(c);
  for (const Eigen::Index k : {Eigen::Index{0}, Eigen::Index{400}, Eigen::Index{800}}) {
    Eigen::VectorXd v;
    const std::vector<BodyFrame> frames = framesAt(osim, X.col(k), xd, &v);
    for (std::size_t j = 0; j < osim.joints.joints.size(); ++j) {
      const JointCoordinateInverse inv = jointCoordinateInverse(osim.joints, static_cast<int>(j));
      if (inv.coordinates.empty()) continue;
      const JointCoordinateFit fit = fitJointCoordinates(inv, frames);
      const JointDriverRows S = jointSpeedRows(inv, fit.x, frames);
      const TreeJoint& tj = inv.joint;
      for (std::size_t c = 0; c < inv.coordinates.size(); ++c) {
        Eigen::Matrix<double, 12, 1> vj = Eigen::Matrix<double, 12, 1>::Zero();
        vj.head<6>() = v.segment<6>(6 * tj.child);
        if (tj.parent != kGround) vj.tail<6>() = v.segment<6>(6 * tj.parent);
        const double u = S.row(static_cast<Eigen::Index>(c)).dot(vj.transpose());
        double expected = xd[inv.coordinates[c]];
        if (inv.angular_velocity_component[c] >= 0) {
          const int a = inv.coordinates[0], b = inv.coordinates[1], cc = inv.coordinates[2];
          const Mat3 Rx = Eigen::AngleAxisd(X(a, k), Vec3::UnitX()).toRotationMatrix();
          const Mat3 Ry = Eigen::AngleAxisd(X(b, k), Vec3::UnitY()).toRotationMatrix();
          const Vec3 w = xd[a] * Vec3::UnitX() + xd[b] * (Rx * Vec3::UnitY()) + xd[cc] * (Rx * Ry * Vec3::UnitZ());
          expected = w[inv.angular_velocity_component[c]];
        }
        EXPECT_NEAR(u, expected, 1e-9) << tj.name << " "
                                       << osim.joints.coordinates[static_cast<std::size_t>(inv.coordinates[c])].name;
      }
    }
  }
}
// The GlenoHumeral axial axis is not the plane axis (−0.0846, 0.9947, −0.0584 against y), so
// its two branches are not "plane + π, −elevation, axial + π": they meet at the branch point
// φ = atan2(−0.0584, 0.9947) ≈ −0.0586 rad of shoulder_elv and mirror about it. Near it both lie
// in range, and the pose alone cannot tell them apart; girdle keeps the branch on the
// reference's (the default's) side, shoulder_elv ≥ φ. Both are the same pose.
TEST(JointCoordinateInverse, GlenohumeralBranchesMirrorAboutTheBranchPoint) {
  const OsimModel& osim = tsm();
  const Glenohumeral g(osim);
  const JointCoordinateInverse& inv = g.inverse;
  const int elv = g.elv;
  const double phi = std::atan2(-0.058400000000000001, 0.99470000000000003);
  struct Case {
    double elevation, axial;
    bool mirrored;  // both branches in range: the one with shoulder_elv >= phi is returned
  };
  for (const Case c : {Case{-0.07, 0.3, true}, Case{-0.1, 0.3, true}, Case{-0.2, 0.9, true}, Case{-0.2, 0.3, false},
                       Case{-0.5, 0.3, false}, Case{-0.03, 0.3, false}}) {
    const Eigen::VectorXd x = g.at(osim, 0.7, c.elevation, c.axial);
    const std::vector<BodyFrame> frames = framesAt(osim, x, Eigen::VectorXd::Zero(x.size()));
    const JointCoordinateFit fit = fitJointCoordinates(inv, frames);
    EXPECT_EQ(fit.range_violation, 0.0);
    EXPECT_NEAR(fit.x[elv], c.mirrored ? 2.0 * phi - c.elevation : c.elevation, 1e-9) << c.elevation << " " << c.axial;
    // Whichever branch: the very same pose.
    const std::vector<BodyFrame> again = framesAt(osim, fit.x, Eigen::VectorXd::Zero(x.size()));
    for (std::size_t b = 0; b < frames.size(); ++b) {
      EXPECT_LT((again[b].R_GB - frames[b].R_GB).norm(), 1e-12) << b;
      EXPECT_LT((again[b].r_GB_G - frames[b].r_GB_G).norm(), 1e-12) << b;
    }
  }
}
