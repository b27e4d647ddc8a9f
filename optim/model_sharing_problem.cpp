#include "optim/model_sharing_problem.hpp"

#include <cmath>

#include "geometry/path_evaluation.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"
#include "muscles/muscle_force.hpp"
#include "optim/stability_constraints.hpp"

namespace girdle {

namespace {

std::string frameLabel(int t, double time) {
  return "frame " + std::to_string(t) + " (t = " + std::to_string(time) + " s)";
}

int requireConstraint(const Model& m, const std::string& name, const std::string& what) {
  const auto k = m.findConstraint(name);
  if (!k) throw SharingProblemError("model " + m.name() + ": no " + what + " named '" + name + "'");
  return *k;
}

/// The muscles' sharing constants, with the disabled segments' activations fixed at 0.
/// Returns which segments are disabled.
std::vector<bool> addMuscles(const MusculoskeletalModel& model, const ModelProblemOptions& options, SharingProblem& p) {
  for (const MuscleSegment& s : model.segments()) p.muscles.push_back(sharingMuscle(s.parameters));
  std::vector<bool> disabled(model.segmentCount(), false);
  for (const std::string& name : options.disabled_segments) {
    const auto i = model.findSegment(name);
    if (!i)
      throw SharingProblemError("model " + model.skeleton().name() + ": no muscle segment named '" + name +
                                "' to disable");
    disabled[*i] = true;
    p.muscles[*i].min_activation = p.muscles[*i].max_activation = 0.0;
  }
  return disabled;
}

/// The labels of the equation rows (force and moment per body), and a moment reserve on
/// each axis of every body with mass if reserves are on.
void addBodyRowsAndReserves(const Model& skel, const ModelProblemOptions& options, SharingProblem& p) {
  for (int i = 0; i < skel.bodyCount(); ++i) {
    const std::string& body = skel.body(i).name;
    for (const char* axis : {"x", "y", "z"}) {
      p.coordinate_labels.push_back(body + "_f" + axis);
    }
    for (const char* axis : {"x", "y", "z"}) p.coordinate_labels.push_back(body + "_m" + axis);
    if (options.reserves && skel.body(i).mass_kg > 0.0)
      for (int j = 0; j < 3; ++j)
        p.reserves.push_back({body + "_reserve_m" + std::string(1, "xyz"[j]), 6 * i + 3 + j,
                              options.reserve_strength_Nm, options.reserve_weight, kUnbounded});
  }
}

/// The model's coordinate actuators as activation-like reserves (their direction per frame).
void addModelActuators(const MusculoskeletalModel& model, SharingProblem& p) {
  for (const CoordinateActuator& a : model.actuators()) {
    ReserveActuator ra;
    ra.name = a.name;
    ra.coordinate = -1;  // direction per frame: reserve_directions
    ra.strength = a.optimal_force;
    ra.weight = 1.0;
    ra.min_value = a.min_control;
    ra.max_value = a.max_control;
    ra.activation_like = true;
    p.reserves.push_back(ra);
  }
}

void addMultiplierLabels(const Model& skel, SharingProblem& p) {
  for (int k = 0; k < static_cast<int>(skel.constraints().size()); ++k)
    for (int r = 0; r < skel.constraint(k).rows(); ++r)
      p.multiplier_labels.push_back(skel.constraint(k).name() + "_" + std::to_string(r));
}

/// Joint-stability geometry that does not change with the pose (only a model with a
/// shoulder girdle has it: an OpenSim arm model solves without these rows).
struct StabilityGeometry {
  int gh = -1, scapula = -1;
  bool humerus_is_body_b = false;
  std::optional<int> humerus;
  StabilityPolygon reverse_polygon;
  std::vector<int> scapulothoracic;  ///< constraint indices of the contacts
  std::vector<int> ligament_rows;    ///< multiplier rows of the ligaments
};

StabilityGeometry stabilityGeometry(const MusculoskeletalModel& model, const ModelProblemOptions& options,
                                    ModelSharingProblem& out) {
  const Model& skel = model.skeleton();
  StabilityGeometry g;
  if (options.glenohumeral_stability) {
    g.gh = requireConstraint(skel, options.glenohumeral_joint, "glenohumeral joint");
    const auto found = skel.findBody(options.scapula_body);
    if (!found) throw SharingProblemError("model " + skel.name() + ": no body '" + options.scapula_body + "'");
    g.scapula = *found;
    const Constraint& gh_joint = skel.constraint(g.gh);
    if (gh_joint.bodyA() != g.scapula && gh_joint.bodyB() != g.scapula)
      throw SharingProblemError("joint " + gh_joint.name() + " does not involve body '" + options.scapula_body + "'");
    g.humerus_is_body_b = gh_joint.bodyA() == g.scapula;
    out.glenoid = scapularGlenoidFrame(model, options.scapula_body, options.glenohumeral_joint, options.glenoid);
    if (options.reverse_stability) {
      g.humerus = skel.findBody(options.reverse_stability->humerus_body);
      if (!g.humerus || (gh_joint.bodyA() != *g.humerus && gh_joint.bodyB() != *g.humerus))
        throw SharingProblemError("reverse stability: joint " + gh_joint.name() + " does not involve body '" +
                                  options.reverse_stability->humerus_body + "'");
      g.reverse_polygon = reverseConePolygon(options.reverse_stability->half_angle_rad);
    }
  }
  if (options.scapulothoracic_compression)
    for (const auto& name : options.scapulothoracic_contacts)
      g.scapulothoracic.push_back(requireConstraint(skel, name, "contact"));
  // A ligament can only pull: its multiplier, its tension, is bounded at ≥ 0 in every frame.
  for (int k = 0; k < static_cast<int>(skel.constraints().size()); ++k)
    if (skel.constraint(k).kind() == "ligament") g.ligament_rows.push_back(skel.rowOffset(k));
  return g;
}

/// Φ_v, M v̇ and g of frame t (the workspace left at the frame's pose and velocities).
void setFrameDynamics(const Model& skel, Workspace& ws, const Eigen::SparseMatrix<double>& M,
                      const MotionFrames& motion, int t, SharingFrame& f) {
  const std::string where = frameLabel(t, motion.time[t]);
  if (!motion.q.col(t).allFinite() || !motion.v.col(t).allFinite() || !motion.vdot.col(t).allFinite())
    throw SharingProblemError(where + ": the motion has NaN or infinite coordinates");
  f.time_s = motion.time[t];
  setPositions(skel, ws, motion.q.col(t));
  setVelocities(skel, ws, motion.v.col(t));
  constraintJacobian(skel, ws);
  f.constraint_jacobian = ws.jacobian;
  f.inertial_force = M * motion.vdot.col(t);
  const std::vector<PointLoad> none;
  Eigen::VectorXd g;
  appliedForces(skel, ws, t < static_cast<int>(motion.loads.size()) ? motion.loads[t] : none, g);
  f.applied_force = g;
}

/// The muscle paths and Hill states of frame t, and the frame's C, P, K and Q.
void setMuscleTerms(const MusculoskeletalModel& model, const ModelProblemOptions& options,
                    const std::vector<bool>& disabled, const Workspace& ws, const std::string& where,
                    std::vector<PathState>& paths, std::vector<MuscleState>& states, SharingFrame& f) {
  const int m = model.segmentCount();
  evaluateMusclePaths(model, ws.frames, paths);
  std::vector<Eigen::Triplet<double>> q_entries;
  f.active_tendon_coefficient.resize(m);
  f.passive_tendon_force.resize(m);
  f.active_fibre_coefficient.resize(m);
  states.resize(m);
  for (int i = 0; i < m; ++i) {
    const PathState& path = paths[i];
    if (!std::isfinite(path.length))
      throw SharingProblemError(where + ": the path of segment " + model.segment(i).name + " has no finite length");
    const double v_mt = lengtheningVelocity(path, ws.twists);
    const MuscleState state = muscleState(model.segment(i).parameters, path.length, v_mt);
    states[i] = state;
    const MuscleForce force = muscleForce(model.segment(i).parameters, state);
    f.active_tendon_coefficient[i] = force.active_tendon_coefficient;
    f.active_fibre_coefficient[i] = force.active_fibre_coefficient;
    f.passive_tendon_force[i] = options.exclude_passive_force || disabled[i] ? 0.0 : force.passive_tendon_force;
    for (const BodyForceBlock& block : unitTensionForce(path))
      for (int j = 0; j < 6; ++j)
        if (block.force[j] != 0.0) q_entries.emplace_back(6 * block.body + j, i, block.force[j]);
  }
  f.unit_tension_force.resize(model.skeleton().velocityCoordinateCount(), m);
  f.unit_tension_force.setFromTriplets(q_entries.begin(), q_entries.end());
}

/// The directions d_j of the model's actuators (reserves first_actuator…) at the frame's pose.
void setActuatorDirections(const MusculoskeletalModel& model, const Workspace& ws, int first_actuator, int reserves,
                           SharingFrame& f) {
  const int actuators = reserves - first_actuator;
  if (actuators <= 0) return;
  std::vector<Eigen::Triplet<double>> d_entries;
  for (int j = 0; j < actuators; ++j) {
    const ActuatorDirection d = actuatorDirection(model.actuators()[static_cast<std::size_t>(j)], ws.frames);
    for (int k = 0; k < 6; ++k) {
      if (d.force[k] != 0.0) d_entries.emplace_back(6 * d.child + k, first_actuator + j, d.force[k]);
      if (d.parent != kGround && d.force[6 + k] != 0.0)
        d_entries.emplace_back(6 * d.parent + k, first_actuator + j, d.force[6 + k]);
    }
  }
  f.reserve_directions.resize(model.skeleton().velocityCoordinateCount(), reserves);
  f.reserve_directions.setFromTriplets(d_entries.begin(), d_entries.end());
}

/// The GH stability rows, the ST compression bounds and the ligament bounds of the frame.
void addStabilityRows(const MusculoskeletalModel& model, const ModelProblemOptions& options, const StabilityGeometry& g,
                      const ScapularGlenoidFrame* glenoid_in_scapula, const Workspace& ws, SharingFrame& f) {
  const Model& skel = model.skeleton();
  if (options.glenohumeral_stability) {
    GlenohumeralStabilitySpec spec;
    spec.name = options.glenohumeral_joint;
    spec.multiplier_offset = skel.rowOffset(g.gh);
    spec.reaction_sign = glenohumeralReactionSign(g.humerus_is_body_b);
    const GlenoidFrame glenoid = glenoid_in_scapula->inGlobal(ws.frames[g.scapula].R_GB);
    if (options.reverse_stability) {
      // The force of the glenosphere on the humerus pushes into the cup: n = −cup axis.
      const Mat3& R_hum = ws.frames[*g.humerus].R_GB;
      spec.glenoid.normal_G = -(R_hum * options.reverse_stability->cup_axis_B.normalized());
      spec.glenoid.zero_direction_G = R_hum.col(0);
      spec.glenoid.sense = +1;
      spec.polygon = g.reverse_polygon;
      // The force components are still reported in the scapula's glenoid frame.
      spec.reporting_glenoid = glenoid;
    } else {
      spec.glenoid = glenoid;  // 0° superior, 90° anterior (glenoid_frame.hpp)
    }
    addGlenohumeralStability(f, model.segmentCount(), spec);
  }
  if (options.scapulothoracic_compression)
    for (int k : g.scapulothoracic) {
      ScapulothoracicContactSpec spec;
      spec.name = skel.constraint(k).name();
      spec.multiplier_row = skel.rowOffset(k);
      // |reaction| per unit λ: the norm of the force part of the contact's Jacobian row.
      spec.force_per_unit_multiplier = ws.block_b[k].block<1, 3>(0, 0).norm();
      spec.min_compression_N = options.min_scapulothoracic_compression_N;
      addScapulothoracicCompression(f, spec);
    }
  for (int row : g.ligament_rows) addLigamentTension(f, row);
}

}  // namespace

ModelSharingProblem buildSharingProblem(const MusculoskeletalModel& model, const MotionFrames& motion,
                                        const ModelProblemOptions& options) {
  const Model& skel = model.skeleton();
  const int nv = skel.velocityCoordinateCount();
  const int frames = static_cast<int>(motion.time.size());
  if (motion.q.cols() != frames || motion.v.cols() != frames || motion.vdot.cols() != frames ||
      motion.q.rows() != skel.positionCoordinateCount() || motion.v.rows() != nv || motion.vdot.rows() != nv)
    throw SharingProblemError("motion: q, v, v̇ must have one column per frame and the model's coordinate counts");

  ModelSharingProblem out;
  SharingProblem& p = out.problem;
  p.objective = options.objective;
  p.coupling = options.coupling;
  const std::vector<bool> disabled = addMuscles(model, options, p);
  addBodyRowsAndReserves(skel, options, p);
  const int first_actuator = p.reserveCount();
  if (options.model_actuators) addModelActuators(model, p);
  addMultiplierLabels(skel, p);
  const StabilityGeometry stability = stabilityGeometry(model, options, out);

  Workspace ws(skel);
  const Eigen::SparseMatrix<double> M = massMatrix(skel);
  out.paths.resize(frames);
  out.states.resize(frames);
  p.frames.resize(frames);
  for (int t = 0; t < frames; ++t) {
    SharingFrame& f = p.frames[t];
    setFrameDynamics(skel, ws, M, motion, t, f);
    setMuscleTerms(model, options, disabled, ws, frameLabel(t, motion.time[t]), out.paths[t], out.states[t], f);
    setActuatorDirections(model, ws, first_actuator, p.reserveCount(), f);
    addStabilityRows(model, options, stability, out.glenoid ? &*out.glenoid : nullptr, ws, f);
  }
  validate(p);
  return out;
}

}  // namespace girdle
