#include "motion/motion.hpp"

#include <algorithm>

namespace girdle::motion {

const char* toString(FrameStatus s) {
  switch (s) {
    case FrameStatus::kOk: return "ok";
    case FrameStatus::kInterpolated: return "interpolated";
    case FrameStatus::kExtrapolated: return "extrapolated";
    case FrameStatus::kUnassembled: return "unassembled";
    case FrameStatus::kBridged: return "bridged";
  }
  return "unknown";
}

void Motion::resize(const Model& model, int n) {
  time.setZero(n);
  q.setZero(model.positionCoordinateCount(), n);
  v.setZero(model.velocityCoordinateCount(), n);
  vdot.setZero(model.velocityCoordinateCount(), n);
  status.assign(static_cast<std::size_t>(n), FrameStatus::kOk);
  max_residual_m.setZero(n);
  model_name = model.name();
}

std::vector<PointLoad> Motion::pointLoads(const Model& model, int k) const {
  std::vector<PointLoad> out;
  for (const PointMass& m : loads) {
    const auto body = model.findBody(m.body);
    if (!body) throw MotionError("load '" + m.name + "': model '" + model.name() + "' has no body '" + m.body + "'");
    const int i = *body;
    const Vec4 p = q.col(k).segment<4>(kPositionCoordinatesPerBody * i + 3);
    const Mat3 R = rotationMatrix(p);
    const Vec3 w = v.col(k).segment<3>(kVelocityCoordinatesPerBody * i + 3);
    const Vec3 dw = vdot.col(k).segment<3>(kVelocityCoordinatesPerBody * i + 3);
    const Vec3 a_r = vdot.col(k).segment<3>(kVelocityCoordinatesPerBody * i);
    const Vec3 a_P = a_r + R * (dw.cross(m.p_B) + w.cross(w.cross(m.p_B)));
    out.push_back({i, m.p_B, m.mass_kg * (model.gravity_G() - a_P)});
  }
  return out;
}

int Motion::count(FrameStatus s) const { return static_cast<int>(std::count(status.begin(), status.end(), s)); }

Motion Motion::selectFrames(const std::vector<int>& keep) const {
  Motion m;
  m.model_name = model_name;
  m.description = description;
  m.loads = loads;
  const auto n = static_cast<Eigen::Index>(keep.size());
  m.time.resize(n);
  m.q.resize(q.rows(), n);
  m.v.resize(v.rows(), n);
  m.vdot.resize(vdot.rows(), n);
  m.max_residual_m.resize(n);
  if (angles.cols() == frames()) m.angles.resize(angles.rows(), n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const int k = keep[static_cast<std::size_t>(j)];
    m.time[j] = time[k];
    m.q.col(j) = q.col(k);
    m.v.col(j) = v.col(k);
    m.vdot.col(j) = vdot.col(k);
    m.max_residual_m[j] = max_residual_m[k];
    if (m.angles.size()) m.angles.col(j) = angles.col(k);
    m.status.push_back(status[static_cast<std::size_t>(k)]);
  }
  for (const FrameIssue& i : issues) {
    if (i.frame < 0) {
      m.issues.push_back(i);
      continue;
    }
    const auto it = std::find(keep.begin(), keep.end(), i.frame);
    if (it == keep.end()) continue;
    FrameIssue r = i;
    r.frame = static_cast<int>(it - keep.begin());
    m.issues.push_back(r);
  }
  return m;
}

}  // namespace girdle::motion
