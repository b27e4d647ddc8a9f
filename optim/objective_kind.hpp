// The objectives of the load-sharing problem (docs/sharing-problem.md §6), in one table: each
// kind, the name the CLI (--objective and its help) and Python (girdle.solve(objective=...))
// take, and what it minimises in one line. How its terms are built is the kind's case in
// SharingNlp's constructor (optim/sharing_nlp.cpp).
//
// Both are switches over ObjectiveKind without a default, compiled with -Werror=switch
// (CMakeLists.txt): a kind without its row or its term does not build.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace girdle {

enum class ObjectiveKind { kEnergy, kActivationPower, kStressPower, kMinMaxActivation };

/// An objective's name as the CLI and Python take it, and what it minimises in one line.
struct ObjectiveChoice {
  ObjectiveKind kind;
  const char* name;
  const char* summary;
};

/// The row of `kind`; nullopt for an integer past the last kind (objectiveChoices counts so).
inline std::optional<ObjectiveChoice> objectiveRow(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::kEnergy:
      return ObjectiveChoice{kind, "energy", "metabolic energy, Praagman 2006 as Quental writes it (J; the default)"};
    case ObjectiveKind::kActivationPower:
      return ObjectiveChoice{kind, "activation2", "sum of squared activations (OpenSim's static optimisation)"};
    case ObjectiveKind::kStressPower:
      return ObjectiveChoice{kind, "stress2", "sum of squared muscle stresses, force over PCSA"};
    case ObjectiveKind::kMinMaxActivation:
      return ObjectiveChoice{kind, "minmax", "the largest activation of each frame (min-max fatigue)"};
  }
  return std::nullopt;
}

/// Every objective, in ObjectiveKind's order (the default first).
const std::vector<ObjectiveChoice>& objectiveChoices();
/// A name of objectiveChoices(); throws std::invalid_argument listing them.
ObjectiveKind parseObjectiveKind(const std::string& name);
const char* objectiveName(ObjectiveKind kind);

}  // namespace girdle
