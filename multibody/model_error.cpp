#include "multibody/model_error.hpp"

namespace girdle {

namespace {
std::string compose(const std::string& element, const std::string& field, const std::string& problem,
                    const std::string& file, int line) {
  std::string s = element;
  if (!field.empty()) s += ", field '" + field + "'";
  s += ": " + problem;
  if (!file.empty()) s += " (" + file + (line > 0 ? " line " + std::to_string(line) : std::string()) + ")";
  return s;
}
}  // namespace

ModelError::ModelError(std::string element, std::string field, std::string problem, std::string file, int line)
    : Error(compose(element, field, problem, file, line), "model error", ExitCode::kBadFile),
      element_(std::move(element)),
      field_(std::move(field)),
      problem_(std::move(problem)),
      file_(std::move(file)),
      line_(line) {}

}  // namespace girdle
