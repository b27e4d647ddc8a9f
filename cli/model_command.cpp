// `girdle model check MODEL [--json]` and `girdle model list`.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "io/builtin_models.hpp"
#include "io/osim_reader.hpp"
#include "multibody/model_summary.hpp"
#include "pipeline/named_inputs.hpp"

namespace girdle::cli {

namespace {

struct CheckOptions {
  std::string model = "quental2012";
  bool json = false;
};

/// An OpenSim model's joint coordinates: name, joint, kind, lock, default (assembled) value.
nlohmann::json jointCoordinatesJson(const JointCoordinates& joints) {
  nlohmann::json out = nlohmann::json::array();
  for (const JointCoordinate& c : joints.coordinates) {
    const TreeJoint& j = joints.joints[static_cast<std::size_t>(c.joint)];
    out.push_back({{"name", c.name},
                   {"joint", j.name},
                   {"joint_kind", j.kind},
                   {"motion_type", c.rotational ? "rotational" : "translational"},
                   {"locked", c.locked},
                   {"default_value", c.default_value}});
  }
  return out;
}

void printJointCoordinates(const JointCoordinates& joints, std::ostream& os) {
  int locked = 0;
  for (const JointCoordinate& c : joints.coordinates) locked += c.locked ? 1 : 0;
  os << "  joint coordinates      " << joints.coordinates.size() << "  (" << locked
     << " locked; the model's own, which motions give; default values as assembled)\n";
  for (const JointCoordinate& c : joints.coordinates) {
    const TreeJoint& j = joints.joints[static_cast<std::size_t>(c.joint)];
    os << "    " << std::left << std::setw(22) << c.name << std::setw(18) << j.name << std::setw(16) << j.kind
       << std::setw(14) << (c.rotational ? "rotational" : "translational") << std::right << std::defaultfloat
       << std::setprecision(6) << c.default_value << (c.rotational ? " rad" : " m") << (c.locked ? "  locked" : "")
       << "\n";
  }
}

int runCheck(const CheckOptions& o) {
  pipeline::requireKnownModel(o.model);
  const bool osim = isOsimFile(o.model);
  const OsimModel imported = osim ? readOsimFile(o.model) : OsimModel{};
  const Model model = osim ? imported.model : loadModel(o.model);
  const ModelSummary s = summariseModel(model);
  if (o.json) {
    nlohmann::json j;
    j["model"] = s.name;
    j["bodies"] = s.bodies;
    j["coordinates"] = s.coordinates;
    j["constraints"] = s.constraints;
    j["velocity_constraints"] = s.velocity_constraints;
    j["force_element_rows"] = s.force_element_rows;
    j["force_elements"] = s.force_elements;
    j["jacobian_rank"] = s.jacobian_rank;
    j["dof"] = s.dof;
    j["reference_residual_m"] = s.reference_residual_m;
    j["total_mass_kg"] = s.total_mass_kg;
    j["warnings"] = s.warnings;
    nlohmann::json gaps = nlohmann::json::array();
    for (const auto& g : s.gaps) gaps.push_back({{"name", g.name}, {"kind", g.kind}, {"max_residual", g.max_residual}});
    j["joints"] = gaps;
    if (osim) j["joint_coordinates"] = jointCoordinatesJson(imported.joints);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "model " << s.name << "\n"
            << "  bodies                 " << s.bodies << "\n"
            << "  coordinates            " << s.coordinates << "  (7 per body: centre of mass, Euler parameters)\n"
            << "  constraints            " << s.constraints << "  (" << s.bodies << " Euler normalisations + "
            << s.velocity_constraints << " joint rows; Jacobian rank " << s.jacobian_rank << ")\n"
            << "  degrees of freedom     " << s.dof << "\n";
  if (s.force_element_rows > 0) {
    std::cout << "  force elements         " << s.force_element_rows << "  (";
    for (std::size_t i = 0; i < s.force_elements.size(); ++i) std::cout << (i ? ", " : "") << s.force_elements[i];
    std::cout << ": ligaments of free length, tension >= 0 in the sharing problem, no kinematic constraint)\n";
  }
  std::cout << "  total mass             " << s.total_mass_kg << " kg\n"
            << std::scientific << std::setprecision(2) << "  reference residual     " << s.reference_residual_m
            << " m (largest |Φ| at the reference pose)\n";
  std::cout << "  joints at the reference pose:\n";
  for (const auto& g : s.gaps)
    std::cout << "    " << std::left << std::setw(24) << g.name << std::setw(20) << g.kind << g.max_residual << "\n";
  if (osim) printJointCoordinates(imported.joints, std::cout);
  for (const auto& w : s.warnings) std::cout << "  warning: " << w << "\n";
  return 0;
}

}  // namespace

void addModelCommands(CLI::App& app) {
  CLI::App* model = app.add_subcommand("model", "inspect models");
  model->require_subcommand(1);

  auto check_opts = std::make_shared<CheckOptions>();
  CLI::App* check = model->add_subcommand("check", "counts, degrees of freedom and assembly of a model");
  check->add_option("MODEL", check_opts->model, "model file, or a built-in model name (default quental2012)");
  check->add_flag("--json", check_opts->json, "print one JSON object");
  registerAction(check, [check_opts] { return runCheck(*check_opts); });

  CLI::App* list = model->add_subcommand("list", "names of the built-in models");
  registerAction(list, [] {
    for (const auto& name : builtinModelNames()) std::cout << name << "\n";
    return 0;
  });
}

}  // namespace girdle::cli
