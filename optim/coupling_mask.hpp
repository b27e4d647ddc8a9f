// The activation-dynamics rows of a range of frames of the sharing problem (sharing_nlp.hpp),
// numbered once for the NLP and the solver. The interval (s−1, s) of the range (1 ≤ s <
// frames) has two rows per muscle segment i, its activation and its deactivation bound:
//     position = 2 (m (s−1) + i) + bound,   2 m (frames − 1) positions in all.
// The active-set strategy of the solver (sharing_solver.hpp) chooses the rows of the NLP
// with a mask over these positions; the NLP tells the constraint row of each position.
#pragma once

#include <cstddef>
#include <vector>

namespace girdle {

/// Which bound of the activation dynamics a row expresses (sharing_problem.hpp, Coupling).
enum class ActivationBound { kActivation = 0, kDeactivation = 1 };

class CouplingMask {
 public:
  /// No rows (a range of one frame).
  CouplingMask() = default;
  /// The rows of `frames` consecutive frames of `muscles` segments, none included.
  CouplingMask(int muscles, int frames) : muscles_(muscles), included_(rowCount(muscles, frames), 0) {}

  /// The rows as written, 2 m (frames − 1): both bounds of every muscle on every interval.
  static std::size_t rowCount(int muscles, int frames) {
    return frames > 1 ? 2 * static_cast<std::size_t>(muscles) * static_cast<std::size_t>(frames - 1) : 0;
  }
  /// Position of the row of muscle `muscle` bounding frame `frame` of the range by frame − 1.
  static std::size_t position(int muscles, int frame, int muscle, ActivationBound bound) {
    return 2 * (static_cast<std::size_t>(frame - 1) * static_cast<std::size_t>(muscles) +
                static_cast<std::size_t>(muscle)) +
           static_cast<std::size_t>(bound);
  }

  std::size_t rowCount() const { return included_.size(); }
  bool includes(int frame, int muscle, ActivationBound bound) const {
    return included_[position(muscles_, frame, muscle, bound)] != 0;
  }
  void include(int frame, int muscle, ActivationBound bound) {
    included_[position(muscles_, frame, muscle, bound)] = 1;
  }

 private:
  int muscles_ = 0;
  std::vector<char> included_;
};

}  // namespace girdle
