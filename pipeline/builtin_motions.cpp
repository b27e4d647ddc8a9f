#include "pipeline/builtin_motions.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>

#include "motion/abduction.hpp"
#include "motion/elbow_range.hpp"
#include "motion/motion_file.hpp"
#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "multibody/workspace.hpp"
#include "pipeline/named_inputs.hpp"

namespace girdle::pipeline {

namespace {

int requireBody(const Model& model, const std::string& name) {
  const auto b = model.findBody(name);
  if (!b) throw motion::MotionError("the sweep needs a body named " + name + " (model " + model.name() + ")");
  return *b;
}

}  // namespace

motion::Motion humeralElevationSweep(const Model& model, double total_deg, double rate_deg_per_s,
                                     double frame_rate_hz) {
  const int humerus = requireBody(model, "Humerus");
  const std::vector<int> arm = {humerus, requireBody(model, "Ulna"), requireBody(model, "Radius")};
  const auto gh = model.findLandmark("Scapula", "GH");
  if (!gh) throw motion::MotionError("the sweep needs the landmark Scapula GH (model " + model.name() + ")");

  Workspace ws(model);
  const Eigen::VectorXd q_ref_guess = model.referencePositions();
  ProjectionResult ref = projectPositions(model, ws, q_ref_guess);
  if (!ref.converged) throw motion::MotionError("the reference pose does not assemble: " + ref.message);
  const Eigen::VectorXd q_ref = ref.q;
  setPositions(model, ws, q_ref);
  const Landmark& l = model.landmarks()[static_cast<std::size_t>(*gh)];
  const Vec3 centre_G = ws.frames[static_cast<std::size_t>(l.body)].pointToGlobal(l.p_BL_B);
  const Vec3 axis_G(-1.0, 0.0, 0.0);
  const double omega = rate_deg_per_s * std::numbers::pi / 180.0;  // rad/s

  const double duration = total_deg / rate_deg_per_s;
  const int n = static_cast<int>(std::lround(duration * frame_rate_hz)) + 1;
  motion::Motion m;
  m.resize(model, n);
  m.model_name = model.name();
  std::ostringstream d;
  d << "built-in humeral elevation sweep: the arm turned rigidly about Scapula GH about the thorax -X axis by 0 to "
    << total_deg << " deg at " << rate_deg_per_s << " deg/s, " << frame_rate_hz
    << " Hz, clavicle and scapula at the reference pose (no shoulder rhythm)";
  m.description = d.str();

  Eigen::VectorXd weights = defaultKinematicWeights(model);
  weights.segment<3>(6 * humerus + 3).setConstant(std::numeric_limits<double>::infinity());
  for (int k = 0; k < n; ++k) {
    const double t = k / frame_rate_hz;
    const double theta = omega * t;
    const Mat3 Rk = Eigen::AngleAxisd(theta, axis_G).toRotationMatrix();
    Eigen::VectorXd q = q_ref;
    Eigen::VectorXd v = Eigen::VectorXd::Zero(model.velocityCoordinateCount());
    for (int b : arm) {
      const BodyFrame& f0 = ws.frames[static_cast<std::size_t>(b)];  // reference (ws holds q_ref until below)
      const Vec3 r = centre_G + Rk * (f0.r_GB_G - centre_G);
      const Mat3 R = Rk * f0.R_GB;
      q.segment<3>(7 * b) = r;
      q.segment<4>(7 * b + 3) = eulerParametersFromMatrix(R);
      v.segment<3>(6 * b) = omega * axis_G.cross(r - centre_G);
      v.segment<3>(6 * b + 3) = omega * (R.transpose() * axis_G);
    }
    Workspace wk(model);
    const ProjectionResult p = projectPositions(model, wk, q, weights);
    m.time[k] = t;
    m.q.col(k) = p.q;
    m.status[static_cast<std::size_t>(k)] = p.converged ? motion::FrameStatus::kOk : motion::FrameStatus::kUnassembled;
    m.max_residual_m[k] = p.max_residual;
    setPositions(model, wk, p.q);
    m.v.col(k) = projectVelocities(model, wk, v, defaultKinematicWeights(model));
    m.vdot.col(k).setZero();  // not used by the path commands
    if (!p.converged) m.issues.push_back({k, -1, t, "", "frame " + std::to_string(k) + ": " + p.message});
  }
  return m;
}

const std::vector<std::string>& builtinMotionNames() {
  static const std::vector<std::string> names = {"abduction", "shrug", "sweep", "elbow"};
  return names;
}

bool isBuiltinMotion(const std::string& spec) {
  const auto& n = builtinMotionNames();
  return std::find(n.begin(), n.end(), spec) != n.end();
}

std::vector<std::string> solvableBuiltinMotions() {
  std::vector<std::string> n;
  for (const std::string& m : builtinMotionNames())
    if (m != "sweep" && m != "elbow") n.push_back(m);
  return n;
}

motion::Motion pathMotion(const Model& model, const std::string& spec) {
  if (spec == "abduction") return motion::generateAbduction(model, motion::AbductionOptions{});
  if (spec == "shrug") return motion::generateShrug(model, motion::ShrugOptions{});
  if (spec == "sweep") return humeralElevationSweep(model);
  if (spec == "elbow")
    return motion::elbowRangeMotion(model, motion::generateAbduction(model, motion::AbductionOptions{}).q.col(0));
  requireKnownMotion(spec, builtinMotionNames());
  return motion::readMotion(spec, model);
}

}  // namespace girdle::pipeline
