// Smoothing and interpolation of sampled trajectories (joint angles, marker coordinates).
//
// Low-pass filter. A second-order Butterworth section (bilinear transform with pre-warping,
// K = tan(π f_c / f_s) / C, see below):
//     b = (K², 2K², K²) / (1 + √2K + K²),   a = (1, 2(K² − 1), 1 − √2K + K²) / (1 + √2K + K²),
// run forwards and then backwards (zero lag, the response squared: fourth order overall).
// A double pass puts the −3 dB point below the section's own cut-off; following Winter (2009,
// Biomechanics and Motor Control of Human Movement, 4th ed., §3.4.4) the pre-warped
// analogue cut-off is divided by C = (2^{1/2} − 1)^{1/4} = 0.802, so that the *zero-lag*
// filter has its −3 dB point (gain 1/√2) exactly at the requested cut-off f_c. Ends: the signal is extended by an odd
// reflection about each end sample (max(9, 6 f_s/f_c) samples, at most n − 1) and the filter
// starts in the steady state of the first sample, which keeps ramps and offsets undistorted.
// The sampling must be uniform (checked by the callers); gaps must be filled first.
//
// Cubic spline. Interpolating, "not-a-knot" ends (the third derivative is continuous at the
// second and the second-to-last knots, as MATLAB's spline), so that the end accelerations are
// not forced to zero as a natural spline would. Outside the knots it continues the end cubics.
// 1 knot: constant; 2: straight line; 3: the parabola.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace girdle::motion {

/// Zero-lag Butterworth low-pass of uniformly sampled x (rate fs, cut-off fc, both Hz).
/// Requires 0 < fc < fs/2.
Eigen::VectorXd butterworthLowPass(const Eigen::VectorXd& x, double fs_hz, double fc_hz);

/// Gain |H(f)| of the zero-lag filter above (the forward-backward product of two sections).
double butterworthGain(double f_hz, double fs_hz, double fc_hz);

/// Fills the samples where valid[k] is false by linear interpolation between the nearest valid
/// samples (held constant before the first and after the last). Needs one valid sample.
Eigen::VectorXd fillGapsLinear(const Eigen::VectorXd& t, const Eigen::VectorXd& x, const std::vector<bool>& valid);

class CubicSpline {
 public:
  CubicSpline() = default;
  /// Knots t (strictly increasing) and values y.
  CubicSpline(const Eigen::VectorXd& t, const Eigen::VectorXd& y);

  double value(double t) const;
  /// Value, first and second derivative at t.
  void evaluate(double t, double& y, double& dy, double& ddy) const;
  bool empty() const { return t_.size() == 0; }
  double front() const { return t_[0]; }
  double back() const { return t_[t_.size() - 1]; }

 private:
  Eigen::VectorXd t_, y_, m_;  // knots, values, second derivatives at the knots
};

}  // namespace girdle::motion
