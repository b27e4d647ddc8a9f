#include "io/opensim_setup.hpp"

#include <cmath>
#include <filesystem>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/text.hpp"

namespace girdle {

namespace {

class Setup {
 public:
  explicit Setup(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& element, const std::string& problem) const {
    throw std::runtime_error(path_ + ": <" + element + "> " + problem);
  }
  std::vector<double> numbers(const pugi::xml_node& owner, const char* field) const {
    NumberList list = readNumberList(owner.child(field).text().get());
    if (list.bad_word) fail(field, "'" + *list.bad_word + "' is not a finite number");
    return std::move(list.values);
  }
  std::optional<double> number(const pugi::xml_node& owner, const char* field) const {
    if (!owner.child(field)) return std::nullopt;
    const std::vector<double> v = numbers(owner, field);
    if (v.size() != 1) fail(field, "needs one number");
    return v[0];
  }
  /// A path of the setup, relative to the setup file.
  std::string file(const pugi::xml_node& owner, const char* field) const {
    const std::string f = trim(owner.child(field).text().get());
    if (f.empty()) return {};
    const std::filesystem::path p(f);
    return p.is_absolute() ? f : (std::filesystem::path(path_).parent_path() / p).string();
  }
  /// An input file the setup names must exist: checked here, so that a wrong path names the
  /// setup file and its element.
  void requireFile(const char* field, const std::string& resolved) const {
    std::error_code ec;
    if (!resolved.empty() && !std::filesystem::is_regular_file(resolved, ec))
      fail(field, "names " + resolved + ", which is not a file (paths are relative to the setup file)");
  }
  void refuseNonEmpty(const pugi::xml_node& owner, const char* field, const std::string& what) const {
    if (!trim(owner.child(field).text().get()).empty())
      fail(field, "is set; girdle does not read " + what + " from a setup file: remove it or solve without the setup");
  }

 private:
  std::string path_;
};

bool isTrue(const pugi::xml_node& n) { return trim(n.text().get()) == "true"; }

/// Every field of the setup, checked.
OpenSimSetup readSetupFields(const Setup& s, const std::string& path, OpenSimJob job) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(path.c_str());
  if (!parsed) throw std::runtime_error(path + ": cannot be read as XML (" + std::string(parsed.description()) + ")");
  // The tool: under <OpenSimDocument>, or the root element itself (older files).
  const pugi::xml_node root = doc.child("OpenSimDocument") ? doc.child("OpenSimDocument") : doc;
  OpenSimSetup out;
  pugi::xml_node tool = root.child("AnalyzeTool");
  if (tool) {
    out.tool = "AnalyzeTool";
  } else if ((tool = root.child("InverseDynamicsTool"))) {
    out.tool = "InverseDynamicsTool";
  } else {
    const pugi::xml_node first = root.first_child();
    throw std::runtime_error(path + ": <" + std::string(first ? first.name() : "") +
                             "> is not a tool girdle reads; give an AnalyzeTool (StaticOptimization or "
                             "InverseDynamics) or an InverseDynamicsTool setup");
  }
  out.name = tool.attribute("name").value();
  out.model_file = s.file(tool, "model_file");
  out.coordinates_file = s.file(tool, "coordinates_file");
  out.results_directory = s.file(tool, "results_directory");
  if (const auto f = s.number(tool, "lowpass_cutoff_frequency_for_coordinates")) out.lowpass_hz = *f;
  s.refuseNonEmpty(tool, "external_loads_file", "external loads");
  if (out.tool == "InverseDynamicsTool") {
    out.inverse_dynamics = true;
    if (tool.child("time_range")) {
      const std::vector<double> r = s.numbers(tool, "time_range");
      if (r.size() != 2 || !(r[0] <= r[1])) s.fail("time_range", "needs two increasing times");
      out.initial_time = r[0];
      out.final_time = r[1];
    }
    std::istringstream excluded(tool.child("forces_to_exclude").text().get());
    for (std::string w; excluded >> w;) out.excludes_muscles = out.excludes_muscles || lower(w) == "muscles";
    out.output_file = trim(tool.child("output_gen_force_file").text().get());
    return out;  // for girdle solve too: its model, motion and times
  }
  out.initial_time = s.number(tool, "initial_time");
  out.final_time = s.number(tool, "final_time");
  s.refuseNonEmpty(tool, "states_file", "a states file (give coordinates_file)");
  s.refuseNonEmpty(tool, "speeds_file", "a speeds file (speeds come from the coordinates)");
  s.refuseNonEmpty(tool, "force_set_files", "force-set (reserve actuator) files");
  for (const pugi::xml_node& a : tool.child("AnalysisSet").child("objects").children()) {
    const std::string kind = a.name();
    if (kind != "StaticOptimization" && kind != "InverseDynamics") continue;
    if (a.child("on") && !isTrue(a.child("on"))) continue;
    if (kind == "InverseDynamics") {
      if (isTrue(a.child("use_model_force_set")))
        s.fail("use_model_force_set",
               "is true (the InverseDynamics analysis would solve for the model's actuators); girdle's inverse "
               "dynamics gives the generalised force of every coordinate: set it to false");
      // With use_model_force_set false OpenSim's analysis disables the model's actuators,
      // muscles among them.
      out.inverse_dynamics = true;
      out.excludes_muscles = true;
      continue;
    }
    out.static_optimization = true;
    if (const auto p = s.number(a, "activation_exponent")) {
      if (!(*p >= 1.0)) s.fail("activation_exponent", "must be at least 1");
      out.activation_exponent = *p;
    }
    if (a.child("use_muscle_physiology") && !isTrue(a.child("use_muscle_physiology")))
      s.fail("use_muscle_physiology",
             "is false; girdle's muscles always use their force-length-velocity physiology: set it to true");
  }
  if (job == OpenSimJob::kStaticOptimization && !out.static_optimization)
    throw std::runtime_error(
        path +
        ": the AnalyzeTool has no active <StaticOptimization> analysis, the only one "
        "girdle solve runs" +
        std::string(out.inverse_dynamics ? " (it has an InverseDynamics analysis: run girdle id --setup)" : ""));
  if (job == OpenSimJob::kInverseDynamics && !out.inverse_dynamics)
    throw std::runtime_error(
        path + ": the AnalyzeTool has no active <InverseDynamics> analysis for girdle id" +
        std::string(out.static_optimization ? " (it has a StaticOptimization: run girdle solve --opensim-setup)" : ""));
  return out;
}

}  // namespace

OpenSimSetup readOpenSimSetup(const std::string& path, OpenSimJob job) {
  const Setup s(path);
  OpenSimSetup out = readSetupFields(s, path, job);
  s.requireFile("model_file", out.model_file);
  s.requireFile("coordinates_file", out.coordinates_file);
  return out;
}

}  // namespace girdle
