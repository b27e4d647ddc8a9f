// girdle._core: the C++ library as seen from Python (pybind11). The user-facing API, with
// its keyword arguments and the picklable Results class, is python/girdle/__init__.py.
//
// The GIL is deliberately kept during a solve: Ipopt with Debian's sequential MUMPS is not
// thread-safe, so Python threads must not solve at the same time; holding the GIL makes
// threads safe (and serial). Parallel studies use processes.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <variant>

#include "io/builtin_models.hpp"
#include "io/osim_reader.hpp"
#include "io/storage.hpp"
#include "motion/abduction.hpp"
#include "motion/isb_angles.hpp"
#include "motion/motion_file.hpp"
#include "motion/opensim_motion.hpp"
#include "multibody/model_error.hpp"
#include "optim/sharing_analysis.hpp"
#include "pipeline/result_folder.hpp"
#include "pipeline/solve_request.hpp"
#include "variants/apply_variant.hpp"

namespace py = pybind11;
using namespace girdle;

namespace {

std::vector<std::string> segmentNames(const MusculoskeletalModel& m) {
  std::vector<std::string> n;
  for (const auto& s : m.segments()) n.push_back(s.name);
  return n;
}

std::vector<std::string> bodyNames(const MusculoskeletalModel& m) {
  std::vector<std::string> n;
  for (int i = 0; i < m.skeleton().bodyCount(); ++i) n.push_back(m.skeleton().body(i).name);
  return n;
}

std::vector<std::string> jointNames(const MusculoskeletalModel& m) {
  std::vector<std::string> n;
  for (const auto& c : m.skeleton().constraints()) n.push_back(c->name());
  return n;
}

/// Frames × items from the library's items × frames.
Eigen::MatrixXd byFrame(const Eigen::MatrixXd& items_by_frame) { return items_by_frame.transpose(); }

/// Frames × joints × 6 (force N, moment N·m) from 3-per-joint force and moment rows.
py::array_t<double> wrenchArray(const Eigen::MatrixXd& force, const Eigen::MatrixXd& moment, double force_scale,
                                bool with_moment) {
  const py::ssize_t F = force.cols(), J = force.rows() / 3, C = with_moment ? 6 : 3;
  py::array_t<double> out({F, J, C});
  auto r = out.mutable_unchecked<3>();
  for (py::ssize_t t = 0; t < F; ++t)
    for (py::ssize_t k = 0; k < J; ++k)
      for (py::ssize_t c = 0; c < 3; ++c) {
        r(t, k, c) = force(3 * k + c, t) * force_scale;
        if (with_moment) r(t, k, 3 + c) = moment(3 * k + c, t);
      }
  return out;
}

std::vector<std::string> namesOf(const std::vector<int>& indices, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (int i : indices) out.push_back(i >= 0 && i < static_cast<int>(names.size()) ? names[i] : std::to_string(i));
  return out;
}

/// Per-frame status and, for the frames that failed, what could not be balanced.
py::dict frameDiagnostics(const SharingAnalysis& a) {
  std::vector<std::string> status;
  std::vector<double> residual, reserve;
  std::vector<bool> within;
  py::dict failed;
  for (int t = 0; t < a.frames(); ++t) {
    const FrameResult& f = a.solution.frames[t];
    status.emplace_back(toString(f.status));
    residual.push_back(f.max_equation_residual);
    reserve.push_back(f.max_reserve);
    within.push_back(f.within_tolerance);
    if (f.status == SolveStatus::kOptimal && f.within_tolerance) continue;
    py::list rows;
    for (const ResidualRow& r : f.diagnostics.largest_residuals) rows.append(py::make_tuple(r.label, r.residual));
    py::dict d;
    d["largest_residuals"] = rows;
    d["muscles_at_lower"] = namesOf(f.diagnostics.muscles_at_lower, a.segment_names);
    d["muscles_at_upper"] = namesOf(f.diagnostics.muscles_at_upper, a.segment_names);
    d["violated_inequalities"] = f.diagnostics.violated_inequalities;
    d["violated_coupling"] = namesOf(f.diagnostics.violated_coupling, a.segment_names);
    d["active_reserves"] = namesOf(f.diagnostics.active_reserves, a.reserve_names);
    d["from_fallback"] = f.from_fallback;
    failed[py::int_(t)] = d;
  }
  py::dict out;
  out["frame_status"] = status;
  out["frame_max_residual"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(residual.data(), a.frames()));
  out["frame_max_reserve"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(reserve.data(), a.frames()));
  out["frame_within_tolerance"] = within;
  out["frame_diagnostics"] = failed;
  py::list solves;
  for (const SolveReport& r : a.solution.solves) {
    py::dict d;
    d["status"] = toString(r.status);
    d["ipopt_message"] = r.message;
    d["first_frame"] = r.first_frame;
    d["frame_count"] = r.frame_count;
    d["iterations"] = r.iterations;
    d["objective"] = r.objective;
    d["seconds"] = r.seconds;
    d["cpu_seconds"] = r.cpu_seconds;
    d["variables"] = r.variables;
    d["retried_without_mehrotra"] = r.retried_without_mehrotra;
    solves.append(d);
  }
  out["solves"] = solves;
  return out;
}

/// The arrays of an analysis, frames first, as Results (python/girdle/__init__.py) holds them.
py::dict resultsDict(const SharingAnalysis& a) {
  py::dict d;
  d["time"] = a.time;
  d["segment_names"] = a.segment_names;
  d["reserve_names"] = a.reserve_names;
  d["joint_names"] = a.joint_names;
  d["joint_kinds"] = a.joint_kinds;
  d["activations"] = byFrame(a.solution.activations);
  d["forces"] = byFrame(a.forces.tendon);
  d["forces_active"] = byFrame(a.forces.active_tendon);
  d["forces_passive"] = byFrame(a.forces.passive_tendon);
  d["reserves"] = byFrame(a.reserves);
  d["reactions_N"] = wrenchArray(a.reaction_force_N, a.reaction_moment_Nm, 1.0, true);
  d["reactions_BW"] = wrenchArray(a.reaction_force_N, a.reaction_moment_Nm, 100.0 / a.body_weight_N, false);
  d["reactions_body_frame"] = wrenchArray(a.reaction_force_B_N, a.reaction_moment_B_Nm, 1.0, true);
  d["muscle_lengths"] = byFrame(a.musculotendon_length_m);
  d["muscle_velocities"] = byFrame(a.musculotendon_velocity_m_s);
  Eigen::MatrixXd work(static_cast<Eigen::Index>(a.work.size()), 3);
  for (std::size_t i = 0; i < a.work.size(); ++i)
    work.row(static_cast<Eigen::Index>(i)) << a.work[i].positive, a.work[i].negative, a.work[i].net;
  d["muscle_work_J"] = work;
  d["failed_frames"] = a.failed_frames;
  d["acceptable_frames"] = a.acceptable_frames;
  d.attr("update")(frameDiagnostics(a));
  return d;
}

using ModelArg = std::variant<std::string, std::shared_ptr<MusculoskeletalModel>>;
using MotionArg = std::variant<std::string, motion::Motion>;

/// `girdle solve` from Python: the same request, the same steps (pipeline/solve_request.hpp),
/// and with `out` the same result folder.
py::dict solve(const ModelArg& model, const MotionArg& mot, const std::string& mode, const std::string& objective,
               bool coupling, bool stability, bool gh_stability, bool st_compression, bool reserves,
               double reserve_weight, bool refine_reserves, bool passive, std::optional<double> body_mass_kg,
               const std::vector<std::string>& disabled_segments, const std::vector<std::string>& variant,
               const std::string& linear_solver, const std::string& rhythm,
               std::optional<std::array<double, 2>> time_range, std::optional<double> lowpass_hz,
               double glenoid_version_deg, double glenoid_inclination_deg, std::optional<std::string> out,
               bool report) {
  pipeline::SolveRequest r;
  if (const auto* name = std::get_if<std::string>(&model))
    r.model = *name;
  else
    r.loaded_model = std::get<std::shared_ptr<MusculoskeletalModel>>(model);
  if (const auto* name = std::get_if<std::string>(&mot))
    r.motion = *name;
  else
    r.loaded_motion = std::get<motion::Motion>(mot);
  r.rhythm = rhythm;
  r.variant_assignments = variant;
  r.time_range = time_range;
  r.lowpass_hz = lowpass_hz;
  AnalysisOptions& o = r.analysis;
  o.mode = parseSharingMode(mode);
  o.objective = parseObjectiveKind(objective);
  o.coupling = coupling;
  o.stability = stability;
  o.gh_stability = gh_stability;
  o.st_compression = st_compression;
  o.reserves = reserves;
  o.reserve_weight = reserve_weight;
  o.refine_reserves = refine_reserves;
  o.passive = passive;
  o.body_mass_kg = body_mass_kg.value_or(o.body_mass_kg);
  o.disabled_segments = disabled_segments;
  o.linear_solver = linear_solver;
  o.glenoid.version_deg = glenoid_version_deg;
  o.glenoid.inclination_deg = glenoid_inclination_deg;
  r.objective_given = true;
  r.body_mass_given = body_mass_kg.has_value();
  const pipeline::SolveRun run = pipeline::solve(r);
  py::dict d = resultsDict(run.analysis);
  if (out) {
    std::filesystem::create_directories(*out);
    d["summary_json"] = pipeline::writeResultFolder(*out, run, {report, true}).summary.dump();
  } else {
    d["summary_json"] = pipeline::runSummary(run).dump();
  }
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "girdle's C++ core; use the `girdle` package";
  // Same messages as the CLI (which prints "girdle: model error: <message>").
  // girdle::Error and its kinds (multibody/error.hpp); pybind11 tries the last registered first.
  const py::object error = py::register_exception<Error>(m, "Error", PyExc_ValueError);
  py::register_exception<ModelError>(m, "ModelError", error.ptr());
  py::register_exception<motion::MotionError>(m, "MotionError", error.ptr());
  py::register_exception<StorageError>(m, "StorageError", error.ptr());
  py::register_exception<SharingProblemError>(m, "SharingProblemError", error.ptr());
  py::register_exception<variants::VariantError>(m, "VariantError", error.ptr());

  py::class_<MusculoskeletalModel, std::shared_ptr<MusculoskeletalModel>>(m, "Model")
      .def_property_readonly("name", &MusculoskeletalModel::name)
      .def_property_readonly("segment_names", &segmentNames)
      .def_property_readonly("muscle_names", &MusculoskeletalModel::muscles)
      .def_property_readonly("body_names", &bodyNames)
      .def_property_readonly("joint_names", &jointNames)
      .def("__repr__", [](const MusculoskeletalModel& mm) {
        return "<girdle.Model " + mm.name() + ": " + std::to_string(mm.skeleton().bodyCount()) + " bodies, " +
               std::to_string(mm.segmentCount()) + " segments>";
      });

  // dynamic_attr: python/girdle attaches isb_angles and isb_angle_names (they need the model).
  py::class_<motion::Motion>(m, "Motion", py::dynamic_attr())
      .def_readonly("time", &motion::Motion::time)
      .def_readonly("description", &motion::Motion::description)
      .def_readonly("model_name", &motion::Motion::model_name)
      .def_property_readonly("frames", &motion::Motion::frames)
      // The DSEM joint angles of the poses (rad), frames × 11, or None if not computed.
      .def_property_readonly("angles",
                             [](const motion::Motion& mo) -> py::object {
                               if (mo.angles.rows() != motion::kJointAngleCount || mo.angles.cols() != mo.frames())
                                 return py::none();
                               return py::cast(byFrame(mo.angles));
                             })
      .def_property_readonly_static("angle_names",
                                    [](const py::object&) {
                                      const auto& n = motion::jointAngleNames();
                                      return std::vector<std::string>(n.begin(), n.end());
                                    })
      .def("__repr__", [](const motion::Motion& mo) {
        return "<girdle.Motion " + std::to_string(mo.frames()) + " frames: " + mo.description + ">";
      });

  m.def("builtin_models", &builtinModelNames, "names of the models compiled into girdle");
  // ISB angles of a motion's poses (motion/isb_angles.hpp): frames × 15, rad.
  m.def(
      "isb_angles",
      [](const MusculoskeletalModel& model, const motion::Motion& mo, const std::string& scapula_frame) {
        if (mo.q.rows() != model.skeleton().positionCoordinateCount())
          throw std::invalid_argument("the motion has " + std::to_string(mo.q.rows() / 7) + " bodies, model " +
                                      model.name() + " has " + std::to_string(model.skeleton().bodyCount()));
        const motion::IsbKinematics isb(model.skeleton(), motion::parseScapulaFrame(scapula_frame));
        return byFrame(motion::isbAngleMatrix(isb, mo.q));
      },
      py::arg("model"), py::arg("motion"), py::arg("scapula_frame") = "AC");
  {
    const auto& n = motion::isbAngleNames();
    m.attr("isb_angle_names") = std::vector<std::string>(n.begin(), n.end());
  }
  m.def(
      "load_model",
      [](const std::string& path_or_name) {
        return std::make_shared<MusculoskeletalModel>(loadMusculoskeletalModel(path_or_name));
      },
      py::arg("path_or_name"));
  m.def(
      "abduction",
      [](const MusculoskeletalModel& model, double start_deg, double end_deg, double duration_s, double rate_hz,
         const std::string& plane, double hand_mass_kg, double rhythm_scale, const std::string& rhythm) {
        motion::AbductionOptions o;
        o.rhythm = motion::parseShoulderRhythm(rhythm);
        o.start_deg = start_deg;
        o.end_deg = end_deg;
        o.duration_s = duration_s;
        o.rate_hz = rate_hz;
        o.plane = motion::parseElevationPlane(plane);
        o.load.mass_kg = hand_mass_kg;
        o.rhythm_scale = rhythm_scale;
        return motion::generateAbduction(model.skeleton(), o);
      },
      py::arg("model"), py::arg("start_deg"), py::arg("end_deg"), py::arg("duration_s"), py::arg("rate_hz"),
      py::arg("plane"), py::arg("hand_mass_kg"), py::arg("rhythm_scale") = 1.0, py::arg("rhythm") = "ludewig2009");
  py::class_<ReverseGlenohumeralStability>(m, "ReverseStability")
      .def_readonly("half_angle_rad", &ReverseGlenohumeralStability::half_angle_rad)
      .def_readonly("cup_axis_B", &ReverseGlenohumeralStability::cup_axis_B);
  // A variant (variants/apply_variant.hpp): the edited model and what the solve needs from it.
  m.def(
      "variant_model",
      [](const std::string& path_or_name, const std::vector<std::pair<std::string, std::string>>& assignments,
         double base_body_mass_kg) {
        variants::VariantSpec spec;
        variants::setVariantMap(spec, assignments);
        variants::VariantModel v = variants::applyVariant(path_or_name, spec, base_body_mass_kg);
        py::dict d;
        d["model"] = std::make_shared<MusculoskeletalModel>(v.model);
        d["body_mass_kg"] = v.body_mass_kg;
        d["removed_segments"] = spec.removedSegments();
        d["hand_load_kg"] = spec.hand_load_kg.value_or(0.0);
        d["rhythm_scale"] = spec.rhythm_scale.value_or(1.0);
        d["has_rhythm_scale"] = spec.rhythm_scale.has_value();
        d["reverse"] = v.reverse ? py::cast(v.reverse->stability()) : py::none();
        d["summary_json"] = variants::variantSummary(v).dump();
        return d;
      },
      py::arg("path_or_name"), py::arg("assignments"), py::arg("base_body_mass_kg"));
  m.def(
      "read_motion",
      [](const std::string& path, const MusculoskeletalModel& model) {
        return motion::readMotion(path, model.skeleton());
      },
      py::arg("path"), py::arg("model"));
  // An OpenSim coordinates file (.mot/.sto, e.g. an IK result) prepared as OpenSim's tools do
  // (pad, resample, optional low-pass), as `girdle solve --model X.osim --motion FILE`.
  m.def(
      "opensim_motion",
      [](const std::string& osim_path, const std::string& coordinates_path, double lowpass_hz,
         std::optional<double> initial_time, std::optional<double> final_time) {
        motion::OpenSimMotionOptions o;
        o.lowpass_hz = lowpass_hz;
        o.initial_time = initial_time;
        o.final_time = final_time;
        return motion::openSimCoordinateMotion(readOsimFile(osim_path), readStorage(coordinates_path), o,
                                               coordinates_path);
      },
      py::arg("osim_path"), py::arg("coordinates_path"), py::arg("lowpass_hz"), py::arg("initial_time"),
      py::arg("final_time"));
  m.def("solve", &solve, py::arg("model"), py::arg("motion"), py::arg("mode"), py::arg("objective"),
        py::arg("coupling"), py::arg("stability"), py::arg("gh_stability"), py::arg("st_compression"),
        py::arg("reserves"), py::arg("reserve_weight"), py::arg("refine_reserves"), py::arg("passive"),
        py::arg("body_mass_kg"), py::arg("disabled_segments"), py::arg("variant"), py::arg("linear_solver"),
        py::arg("rhythm"), py::arg("time_range"), py::arg("lowpass_hz"), py::arg("glenoid_version_deg"),
        py::arg("glenoid_inclination_deg"), py::arg("out"), py::arg("report"));
  m.attr("default_reserve_weight") = AnalysisOptions{}.reserve_weight;
  m.attr("default_body_mass_kg") = AnalysisOptions{}.body_mass_kg;
  m.attr("default_glenoid_version_deg") = GlenoidFrameOptions{}.version_deg;
  m.attr("default_glenoid_inclination_deg") = GlenoidFrameOptions{}.inclination_deg;
}
