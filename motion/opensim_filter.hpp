// The coordinate filtering of OpenSim's tools (InverseDynamicsTool, AnalyzeTool), so that a
// peer comparison sees the same input (shared/peers/opensim-arm26/README.md):
//   1. pad n/2 samples at each end by reflect-and-negate about the end sample,
//      s[−k] = 2 s[0] − s[k] (time too);
//   2. resample at the smallest time step, from the first padded time, by repeated addition
//      of the step (OpenSim's grid, with its rounding);
//   3. third-order Butterworth low-pass (bilinear transform with pre-warping,
//      w_a = tan(π f_c T)), run forwards and then backwards (zero lag); each pass copies its
//      first three samples from its input.
// girdle's own smoother (signal.hpp) is a different filter (a corrected second-order double
// pass); this one exists to reproduce OpenSim's numbers. Resampling uses girdle's cubic
// spline where OpenSim uses a quintic one: the knots move by less than 1e-6 s, so the
// difference is far below the comparisons' tolerances.
#pragma once

#include <Eigen/Core>

namespace girdle::motion {

/// One forward-backward pass of OpenSim's third-order Butterworth over uniform samples.
Eigen::VectorXd openSimLowpassIIR(const Eigen::VectorXd& x, double dt_s, double fc_hz);

struct OpenSimFiltered {
  Eigen::VectorXd time;  // the padded, resampled grid
  Eigen::MatrixXd data;  // one filtered column per input column
};

/// Steps 1 to 3 for every column of `data` sampled at `time` (increasing, nearly uniform).
OpenSimFiltered openSimFilterCoordinates(const Eigen::VectorXd& time, const Eigen::MatrixXd& data, double fc_hz);

}  // namespace girdle::motion
