#include "motion/inverse_dynamics_run.hpp"

#include <Eigen/LU>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "io/builtin_models.hpp"
#include "io/opensim_setup.hpp"
#include "io/osim_reader.hpp"
#include "motion/abduction.hpp"
#include "motion/arm_coordinates.hpp"
#include "motion/motion_file.hpp"
#include "motion/opensim_motion.hpp"
#include "multibody/generalised_forces.hpp"
#include "multibody/joint_coordinate_inverse.hpp"
#include "multibody/joint_coordinate_set.hpp"

namespace girdle::motion {

namespace {

Table forcesAlong(const Model& model, const GeneralisedCoordinates& coordinates, const Motion& m,
                  const std::vector<double>& time_range, std::vector<std::string>& notes) {
  std::vector<std::string> labels = {"time"};
  for (int c = 0; c < coordinates.count(); ++c)
    labels.push_back(coordinates.names()[static_cast<std::size_t>(c)] +
                     (coordinates.isRotation(c) ? "_moment" : "_force"));
  std::vector<int> frames;
  for (int k = 0; k < m.frames(); ++k) {
    if (!time_range.empty() && (m.time[k] < time_range[0] || m.time[k] > time_range[1])) continue;
    if (!isConsistent(m.status[static_cast<std::size_t>(k)])) {
      std::ostringstream s;
      s << "frame " << k << " (t = " << m.time[k] << " s) left out: its pose is not assembled";
      notes.push_back(s.str());
      continue;
    }
    frames.push_back(k);
  }
  if (frames.empty())
    throw MotionError("inverse dynamics: no frame to compute (outside the time range or unassembled)");
  Table t;
  t.labels = labels;
  t.data.resize(static_cast<Eigen::Index>(frames.size()), static_cast<Eigen::Index>(labels.size()));
  Workspace ws(model);
  for (std::size_t r = 0; r < frames.size(); ++r) {
    const int k = frames[r];
    const auto row = static_cast<Eigen::Index>(r);
    t.data(row, 0) = m.time[k];
    t.data.row(row).tail(coordinates.count()) =
        generalisedForces(model, ws, coordinates, m.q.col(k), m.v.col(k), m.vdot.col(k), m.pointLoads(model, k))
            .transpose();
  }
  return t;
}

/// OpenSim's generalised forces of an ellipsoid mobilizer's rotations (a
/// ScapulothoracicJoint's first three coordinates) are conjugate to its generalised speeds,
/// components of ω_FM in F (JointCoordinateInverse::angular_velocity_component), not to the
/// coordinate rates: with those speeds u = P q̇ (P: the rows of W = ∂ω/∂q̇ that each entry's
/// speed takes), τ_u = P⁻ᵀ τ_q. Rewrites those columns so that the table is OpenSim's
/// (docs/osim-import.md).
void toOpenSimSpeeds(const JointCoordinates& joints, const JointCoordinateSet& coordinates, const Motion& m, Table& t) {
  const int nc = static_cast<int>(joints.coordinates.size());
  for (std::size_t ji = 0; ji < joints.joints.size(); ++ji) {
    const JointCoordinateInverse inverse = jointCoordinateInverse(joints, static_cast<int>(ji));
    std::vector<int> c, component;  // global coordinate and ω component of each ellipsoid speed
    for (std::size_t e = 0; e < inverse.coordinates.size(); ++e)
      if (inverse.angular_velocity_component[e] >= 0) {
        c.push_back(inverse.coordinates[e]);
        component.push_back(inverse.angular_velocity_component[e]);
      }
    if (c.empty()) continue;
    const auto k = static_cast<Eigen::Index>(c.size());
    int frame = 0;  // the table's rows are frames of m, in order (forcesAlong)
    for (Eigen::Index row = 0; row < t.data.rows(); ++row) {
      while (m.time[frame] != t.data(row, 0)) ++frame;
      const Eigen::VectorXd x = coordinates.values(m.q.col(frame));
      Eigen::MatrixXd P(k, k);
      for (Eigen::Index j = 0; j < k; ++j) {
        const Vec3 w = jointMotion(joints.joints[ji], x, Eigen::VectorXd::Unit(nc, c[static_cast<std::size_t>(j)]),
                                   Eigen::VectorXd::Zero(nc))
                           .w;
        for (Eigen::Index i = 0; i < k; ++i) P(i, j) = w[component[static_cast<std::size_t>(i)]];
      }
      Eigen::VectorXd tau_q(k);
      for (Eigen::Index i = 0; i < k; ++i) tau_q[i] = t.data(row, 1 + c[static_cast<std::size_t>(i)]);
      const Eigen::VectorXd tau_u = P.transpose().partialPivLu().solve(tau_q);
      for (Eigen::Index i = 0; i < k; ++i) t.data(row, 1 + c[static_cast<std::size_t>(i)]) = tau_u[i];
    }
  }
}

}  // namespace

InverseDynamicsRun runInverseDynamics(const InverseDynamicsRequest& request) {
  std::optional<OpenSimSetup> setup;
  if (!request.setup.empty()) setup = readOpenSimSetup(request.setup, OpenSimJob::kInverseDynamics);
  const std::string model_spec = !request.model.empty()                ? request.model
                                 : setup && !setup->model_file.empty() ? setup->model_file
                                                                       : "quental2012";
  const std::string motion_spec = !request.motion.empty()                     ? request.motion
                                  : setup && !setup->coordinates_file.empty() ? setup->coordinates_file
                                                                              : "abduction";
  if (setup && !isOsimFile(model_spec))
    throw std::invalid_argument("an OpenSim setup needs an OpenSim model (.osim); the model is " + model_spec);
  if (request.time_range.size() == 2 && !(request.time_range[0] <= request.time_range[1]))
    throw std::invalid_argument("--time-range: the first time must not exceed the second");
  InverseDynamicsRun run;
  if (setup) {
    run.results_directory = setup->results_directory;
    run.output_name = std::filesystem::path(setup->output_file).stem().string();
    // Refused whatever the model: an old-format model's muscles may not even be readable.
    if (!setup->excludes_muscles)
      throw std::invalid_argument(request.setup +
                                  ": <forces_to_exclude> does not name the muscles; girdle's inverse dynamics always "
                                  "leaves muscle forces out: add 'muscles' to it");
  }
  if (isOsimFile(model_spec)) {
    if (motion_spec == "abduction")
      throw std::invalid_argument("--motion: an OpenSim model needs an OpenSim coordinates file (.mot or .sto)");
    const OsimModel osim = readOsimFile(model_spec);
    OpenSimMotionOptions mo;
    if (setup) {
      mo.lowpass_hz = setup->lowpass_hz;
      mo.initial_time = setup->initial_time;
      mo.final_time = setup->final_time;
    }
    if (request.lowpass_hz) mo.lowpass_hz = *request.lowpass_hz;
    if (request.time_range.size() == 2) {
      mo.initial_time = request.time_range[0];
      mo.final_time = request.time_range[1];
    }
    const Motion m = openSimCoordinateMotion(osim, readStorage(motion_spec), mo, motion_spec);
    const JointCoordinateSet coordinates(osim.model, osim.joints);
    run.model_name = osim.model.name();
    run.motion_description = m.description;
    run.forces = forcesAlong(osim.model, coordinates, m, {}, run.notes);
    toOpenSimSpeeds(osim.joints, coordinates, m, run.forces);
    return run;
  }
  if (request.lowpass_hz)
    throw std::invalid_argument("--lowpass-hz applies to an OpenSim model's coordinates file only");
  const Model model = loadModel(model_spec);
  std::unique_ptr<ArmCoordinates> coordinates;
  try {
    coordinates = std::make_unique<ArmCoordinates>(model);
  } catch (const MotionError& e) {
    throw MotionError("inverse dynamics of model " + model.name() +
                      ": girdle gives the generalised forces of an .osim model's coordinates or of a shoulder "
                      "model's arm (GH, elbow, forearm); this model is neither (" +
                      std::string(e.what()) + ")");
  }
  const Motion m =
      motion_spec == "abduction" ? generateAbduction(model, AbductionOptions{}) : readMotion(motion_spec, model);
  run.model_name = model.name();
  run.motion_description = m.description;
  run.forces = forcesAlong(model, *coordinates, m, request.time_range, run.notes);
  return run;
}

}  // namespace girdle::motion
