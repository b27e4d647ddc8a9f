#include "optim/objective_kind.hpp"

#include <stdexcept>

namespace girdle {

const std::vector<ObjectiveChoice>& objectiveChoices() {
  static const std::vector<ObjectiveChoice> choices = [] {
    std::vector<ObjectiveChoice> rows;
    // ObjectiveKind has no explicit values: its kinds are 0, 1, ... up to the first without a row.
    for (int k = 0; const auto row = objectiveRow(static_cast<ObjectiveKind>(k)); ++k) rows.push_back(*row);
    return rows;
  }();
  return choices;
}

ObjectiveKind parseObjectiveKind(const std::string& s) {
  std::string names;
  for (const ObjectiveChoice& c : objectiveChoices()) {
    if (s == c.name) return c.kind;
    names += (names.empty() ? "" : ", ") + std::string(c.name);
  }
  throw std::invalid_argument("unknown objective '" + s + "' (" + names + ")");
}

const char* objectiveName(ObjectiveKind kind) { return objectiveRow(kind).value().name; }

}  // namespace girdle
