// The built-in Quental 2012 skeleton and its default abduction, loaded once per test binary.
#pragma once

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"

namespace girdle::test {

inline const Model& quental() {
  static const Model m = loadModel("quental2012");
  return m;
}

inline const motion::Motion& defaultAbduction() {
  static const motion::Motion m = motion::generateAbduction(quental(), motion::AbductionOptions{});
  return m;
}

}  // namespace girdle::test
