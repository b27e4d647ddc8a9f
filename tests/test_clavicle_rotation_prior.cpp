// The clavicle's axial rotation prior of the marker fit (motion/clavicle_rotation_prior.hpp):
// its gradient against finite differences on the constraint manifold's tangent, and landmark
// fits of the built-in abduction (which follows the same bone-pin curve) giving the clavicle back.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "motion/clavicle_rotation_prior.hpp"
#include "motion/measured_motion.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"

#include "marker_fixtures.hpp"
#include "quental_fixtures.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

const std::vector<std::pair<std::string, std::string>> kLandmarks{
    {"Thorax", "IJ"},  {"Clavicle", "SC"}, {"Scapula", "AC"}, {"Scapula", "TS"}, {"Scapula", "AI"},
    {"Humerus", "GH"}, {"Humerus", "HUC"}, {"Ulna", "US"},    {"Radius", "RS"}};

double clavicleSpinError(const Model& model, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const IsbKinematics isb(model);
  return std::abs(isb.angles(a).sc[2] - isb.angles(b).sc[2]);
}

}  // namespace

// r(q ⊕ δ) − r(q ⊖ δ) against 2 gᵀδ (the target moves with the humerus and the thorax and the
// gradient says so), for random rotations of every body at poses along the abduction.
TEST(ClavicleRotationPrior, GradientMatchesFiniteDifferences) {
  const Model& model = test::quental();
  const ClavicleRotationPrior prior(model);
  Workspace ws(model);
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  const int nv = model.velocityCoordinateCount();
  Eigen::VectorXd g(nv), dummy(nv);
  double worst = 0.0;
  const motion::Motion& m = test::defaultAbduction();
  for (int k = 0; k < m.frames(); k += 20) {
    const Eigen::VectorXd q = m.q.col(k);
    setPositions(model, ws, q);
    prior.residual(ws, q, g);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd d(nv);
      for (int i = 0; i < nv; ++i) d[i] = n01(rng);
      const double h = 1e-6;
      Eigen::VectorXd qp = q, qm = q;
      integratePositions(model, qp, h * d);
      integratePositions(model, qm, -h * d);
      setPositions(model, ws, qp);
      const double rp = prior.residual(ws, qp, dummy);
      setPositions(model, ws, qm);
      const double rm = prior.residual(ws, qm, dummy);
      const double fd = (rp - rm) / (2 * h);
      worst = std::max(worst, std::abs(fd - g.dot(d)) / std::max(1.0, std::abs(fd)));
    }
  }
  std::cout << "[clavicle prior] largest relative gradient error " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

// Landmarks cannot see the spin: held, the fit keeps the reference spin (the abduction's 20° at
// the top are lost); with the prior it follows the bone-pin curve the abduction was made from.
TEST(ClavicleRotationPrior, LandmarkFitRecoversTheAbductionsClavicle) {
  const Model& model = test::quental();
  const motion::Motion& ref = test::defaultAbduction();
  const MarkerTable table = test::landmarkTable(model, ref, kLandmarks);
  MarkerMotionOptions o;
  o.cutoff_hz = 0.0;
  const Motion with = motionFromMarkers(model, table, o).motion;
  o.clavicle_rotation = ClavicleRotation::kHold;
  const Motion held = motionFromMarkers(model, table, o).motion;
  double worst_with = 0.0, worst_held = 0.0;
  for (int k = 0; k < ref.frames(); ++k) {
    worst_with = std::max(worst_with, clavicleSpinError(model, with.q.col(k), ref.q.col(k)));
    worst_held = std::max(worst_held, clavicleSpinError(model, held.q.col(k), ref.q.col(k)));
  }
  const double deg = 180.0 / M_PI;
  std::cout << "[clavicle prior] largest spin error: prior " << worst_with * deg << " deg, held " << worst_held * deg
            << " deg\n";
  EXPECT_GT(worst_held * deg, 10.0);
  // The abduction's curve is taken at its own (DSEM) elevation, the prior's at the ISB
  // humerothoracic one; they differ by a degree or two, the spin by a fraction of that.
  EXPECT_LT(worst_with * deg, 1.0);
  EXPECT_NE(with.description.find("Ludewig"), std::string::npos);
}
