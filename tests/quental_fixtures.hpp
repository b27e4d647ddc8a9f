// The built-in Quental 2012 skeleton and its default abduction, loaded once per test binary,
// and the short abduction (40° to 60° in 0.5 s at 10 Hz) of the quick end-to-end solves.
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

inline motion::AbductionOptions shortAbductionOptions() {
  motion::AbductionOptions o;
  o.start_deg = 40.0;
  o.end_deg = 60.0;
  o.duration_s = 0.5;
  o.rate_hz = 10.0;
  return o;
}

}  // namespace girdle::test
