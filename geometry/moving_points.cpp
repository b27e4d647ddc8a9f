#include "geometry/moving_points.hpp"

#include <algorithm>
#include <map>

#include "geometry/body_poses.hpp"

namespace girdle {

Vec3 movingPointLocation(const MovingPoint& mp, double x) {
  const double xc = std::clamp(x, mp.range_min, mp.range_max);
  Vec3 p;
  for (int a = 0; a < 3; ++a) p[a] = mp.location[a].value(mp.follows[a] ? xc : 0.0);
  return p + mp.shift;
}

Vec3 movingPointDerivative(const MovingPoint& mp, double x) {
  Vec3 d;
  for (int a = 0; a < 3; ++a) d[a] = mp.follows[a] ? mp.location[a].derivative(x) : 0.0;
  return d;
}

PathDefinition placeMovingPoints(const PathDefinition& path, const std::vector<BodyFrame>& frames,
                                 std::vector<JointCoordinateFit>& fits) {
  fits.clear();
  for (const JointCoordinateInverse& src : path.coordinate_sources) fits.push_back(fitJointCoordinates(src, frames));
  PathDefinition placed;
  placed.name = path.name;
  placed.elements = path.elements;
  placed.opensim_wraps = path.opensim_wraps;
  for (const MovingPoint& mp : path.moving_points) {
    const double x = fits[static_cast<std::size_t>(mp.source)].x[mp.coordinate];
    std::get<FixedPoint>(placed.elements[static_cast<std::size_t>(mp.element)]).p_BP_B = movingPointLocation(mp, x);
  }
  return placed;
}

void addMovingPointTerms(const PathDefinition& path, const std::vector<JointCoordinateFit>& fits,
                         const std::vector<BodyFrame>& frames, PathState& state) {
  const BodyPoses poses(frames);
  // (source, coordinate) → its term.
  std::map<std::pair<int, int>, CoordinateLengthTerm> terms;
  for (const MovingPoint& mp : path.moving_points) {
    const JointCoordinateInverse& src = path.coordinate_sources[static_cast<std::size_t>(mp.source)];
    const auto speed = std::find(src.coordinates.begin(), src.coordinates.end(), mp.coordinate);
    if (speed == src.coordinates.end()) continue;  // a locked coordinate: the point stays where it is
    const auto at = std::find_if(state.points.begin(), state.points.end(), [&](const PathPoint& p) {
      return p.kind == PathPointKind::kFixed && p.element == mp.element;
    });
    if (at == state.points.end()) continue;
    const double x = fits[static_cast<std::size_t>(mp.source)].x[mp.coordinate];
    const Vec3 dp_G = poses.pose(at->body).R * movingPointDerivative(mp, x);
    if (dp_G.isZero(0.0)) continue;
    double force = 0.0, length = 0.0;
    const auto segment = [&](const PathPoint& from, const PathPoint& to, double sign) {
      const Vec3 d = to.p_GP_G - from.p_GP_G;
      const double len = d.norm();
      if (!(len > 0.0)) return;
      const double dl = sign * d.dot(dp_G) / len;  // the segment's length change per unit x
      length += dl;
      if (from.body != to.body) force += dl;
    };
    if (at != state.points.begin()) segment(*(at - 1), *at, +1.0);    // into the point: grows as it moves along
    if (at + 1 != state.points.end()) segment(*at, *(at + 1), -1.0);  // out of it: shrinks
    auto [it, inserted] = terms.try_emplace({mp.source, mp.coordinate});
    CoordinateLengthTerm& t = it->second;
    if (inserted) {
      const auto row = static_cast<Eigen::Index>(speed - src.coordinates.begin());
      t.child = src.joint.child;
      t.parent = src.joint.parent;
      t.speed_row = jointSpeedRows(src, fits[static_cast<std::size_t>(mp.source)].x, frames).row(row);
    }
    t.force_derivative += force;
    t.length_derivative += length;
  }
  for (auto& [key, t] : terms) state.coordinate_terms.push_back(t);
}

}  // namespace girdle
