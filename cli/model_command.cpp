// `girdle model check MODEL [--json]` and `girdle model list`.
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/named_inputs.hpp"
#include "io/builtin_models.hpp"
#include "multibody/model_summary.hpp"

namespace girdle::cli {

namespace {

struct CheckOptions {
  std::string model = "quental2012";
  bool json = false;
};

int runCheck(const CheckOptions& o) {
  requireKnownModel(o.model);
  const Model model = loadModel(o.model);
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
  std::cout
            << "  total mass             " << s.total_mass_kg << " kg\n"
            << std::scientific << std::setprecision(2)
            << "  reference residual     " << s.reference_residual_m << " m (largest |Φ| at the reference pose)\n";
  std::cout << "  joints at the reference pose:\n";
  for (const auto& g : s.gaps)
    std::cout << "    " << std::left << std::setw(24) << g.name << std::setw(20) << g.kind << g.max_residual << "\n";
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
