#include "study/motion_elevation.hpp"

#include <cmath>
#include <numbers>

#include "io/builtin_models.hpp"
#include "motion/abduction.hpp"
#include "motion/motion_file.hpp"
#include "motion/shoulder_kinematics.hpp"

namespace girdle::study {

std::optional<double> ElevationCurve::timeAt(double deg) const {
  for (std::size_t k = 1; k < elevation_deg.size(); ++k) {
    const double e0 = elevation_deg[k - 1], e1 = elevation_deg[k];
    if ((e0 - deg) * (e1 - deg) <= 0.0 && e0 != e1) {
      const double s = (deg - e0) / (e1 - e0);
      return time_s[k - 1] + s * (time_s[k] - time_s[k - 1]);
    }
    if (e0 == deg) return time_s[k - 1];
  }
  if (!elevation_deg.empty() && elevation_deg.back() == deg) return time_s.back();
  return std::nullopt;
}

std::optional<ElevationCurve> humeralElevation(const std::string& model_name, const std::string& motion_name) {
  const Model model = loadModel(model_name);
  std::optional<motion::ShoulderKinematics> sk;
  try {
    sk.emplace(model);
  } catch (const motion::MotionError&) {
    return std::nullopt;  // not a shoulder model
  }
  const motion::Motion m = motion_name == "abduction" ? motion::generateAbduction(model, motion::AbductionOptions{})
                                                      : motion::readMotion(motion_name, model);
  ElevationCurve c;
  for (int k = 0; k < m.frames(); ++k) {
    const double e =
        m.angles.size() ? m.angles(motion::kHumerusElevation, k) : sk->angles(m.q.col(k))(motion::kHumerusElevation);
    c.time_s.push_back(m.time[k]);
    c.elevation_deg.push_back(std::abs(e) * 180.0 / std::numbers::pi);
  }
  return c;
}

}  // namespace girdle::study
