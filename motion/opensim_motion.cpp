#include "motion/opensim_motion.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "motion/opensim_filter.hpp"
#include "motion/signal.hpp"
#include "multibody/assembly.hpp"

namespace girdle::motion {

Motion openSimCoordinateMotion(const OsimModel& osim, const Table& coordinates, const OpenSimMotionOptions& options,
                               const std::string& source_name) {
  const auto& coords = osim.joints.coordinates;
  const int nc = static_cast<int>(coords.size());
  if (coordinates.rows() < 4)
    throw MotionError(source_name + ": " + std::to_string(coordinates.rows()) +
                      " rows; at least 4 are needed for splines");
  const Eigen::VectorXd defaults = osim.joints.defaultValues();
  // OpenSim converts the rotational coordinates only; translations stay in metres.
  Eigen::VectorXd to_si(nc);
  for (int c = 0; c < nc; ++c)
    to_si[c] =
        coordinates.in_degrees && coords[static_cast<std::size_t>(c)].rotational ? std::numbers::pi / 180.0 : 1.0;
  Eigen::MatrixXd raw(coordinates.rows(), nc);
  for (int c = 0; c < nc; ++c) {
    const double to_rad = to_si[c];
    const auto col = coordinates.findColumn(coords[static_cast<std::size_t>(c)].name);
    if (coords[static_cast<std::size_t>(c)].locked) {
      raw.col(c).setConstant(defaults[c] / to_rad);
    } else if (!col) {
      throw MotionError(source_name + ": no column for coordinate '" + coords[static_cast<std::size_t>(c)].name +
                        "' of the model; add it (OpenSim's tools need every unlocked coordinate)");
    } else {
      raw.col(c) = coordinates.data.col(*col);
      // A coordinate beyond 1000 rad (57 000°) is damage, not motion; splines would spread it.
      for (Eigen::Index r = 0; r < raw.rows(); ++r)
        if (std::abs(raw(r, c) * to_rad) > 1e3) {
          std::ostringstream m;
          m << source_name << ", column '" << coords[static_cast<std::size_t>(c)].name
            << "' at t = " << coordinates.time()[r] << " s: " << raw(r, c)
            << (!coords[static_cast<std::size_t>(c)].rotational ? " m"
                : coordinates.in_degrees                        ? " deg"
                                                                : " rad")
            << " is not a joint coordinate";
          throw MotionError(m.str());
        }
    }
  }
  const Eigen::VectorXd file_time = coordinates.time();
  Eigen::VectorXd grid = file_time;
  Eigen::MatrixXd values = raw;
  if (options.lowpass_hz > 0.0) {
    const OpenSimFiltered f = openSimFilterCoordinates(file_time, raw, options.lowpass_hz);
    grid = f.time;
    values = f.data;
  }
  std::vector<CubicSpline> splines;
  for (int c = 0; c < nc; ++c) splines.emplace_back(grid, Eigen::VectorXd(values.col(c) * to_si[c]));

  const double t0 = options.initial_time.value_or(file_time[0]);
  const double t1 = options.final_time.value_or(file_time[file_time.size() - 1]);
  if (!(t0 <= t1) || t0 < file_time[0] - 1e-9 || t1 > file_time[file_time.size() - 1] + 1e-9)
    throw MotionError(source_name + ": time range " + std::to_string(t0) + " to " + std::to_string(t1) +
                      " s is not within the file's " + std::to_string(file_time[0]) + " to " +
                      std::to_string(file_time[file_time.size() - 1]) + " s");
  Eigen::Index first = -1, last = -1;
  for (Eigen::Index k = 0; k < grid.size(); ++k) {
    if (grid[k] <= t0) first = k;
    if (grid[k] <= t1) last = k;
  }
  if (first < 0) first = 0;  // t0 before the first grid time (rounding of the file's times)

  Motion m;
  const Model& model = osim.model;
  m.resize(model, static_cast<int>(last - first + 1));
  m.description =
      "OpenSim coordinates " + source_name +
      (options.lowpass_hz > 0.0 ? ", low-pass " + std::to_string(options.lowpass_hz) + " Hz (OpenSim's filter)"
                                : ", unfiltered");
  Workspace ws(model);
  for (Eigen::Index k = first; k <= last; ++k) {
    Eigen::VectorXd q(nc), qd(nc), qdd(nc);
    for (int c = 0; c < nc; ++c) {
      if (coords[static_cast<std::size_t>(c)].locked) {
        q[c] = defaults[c];
        qd[c] = qdd[c] = 0.0;
      } else {
        splines[static_cast<std::size_t>(c)].evaluate(grid[k], q[c], qd[c], qdd[c]);
      }
    }
    const CartesianState s = composeState(model, osim.joints, q, qd, qdd);
    const int f = static_cast<int>(k - first);
    m.time[f] = grid[k];
    m.q.col(f) = s.q;
    m.v.col(f) = s.v;
    m.vdot.col(f) = s.vdot;
    setPositions(model, ws, s.q);
    Eigen::VectorXd phi;
    kinematicResiduals(model, ws, phi);
    m.max_residual_m[f] = phi.size() ? phi.cwiseAbs().maxCoeff() : 0.0;
  }
  return m;
}

}  // namespace girdle::motion
