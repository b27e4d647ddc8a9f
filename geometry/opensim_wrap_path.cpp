#include "geometry/opensim_wrap_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "geometry/body_poses.hpp"
#include "geometry/wrap_math.hpp"

namespace girdle {

namespace {

constexpr int kMaxPasses = 8;
constexpr double kLengthConvergence = 0.0005;  // m, between passes

struct Node {
  int body = kGround;
  Vec3 p_G = Vec3::Zero();
  int fixed = -1;  // element index of a fixed point, else −1
  int wrap = -1;   // index in opensim_wraps of a tangent point, else −1
  bool first = false;
};

ObstacleKind kindOf(OsimWrapShape s) {
  switch (s) {
    case OsimWrapShape::kCylinder: return ObstacleKind::kWrapCylinder;
    case OsimWrapShape::kSphere: return ObstacleKind::kWrapSphere;
    case OsimWrapShape::kEllipsoid: return ObstacleKind::kWrapEllipsoid;
  }
  return ObstacleKind::kWrapCylinder;
}

class OsimEvaluator {
 public:
  OsimEvaluator(const PathDefinition& path, const std::vector<BodyFrame>& frames) : path_(path), poses_(frames) {}

  PathState run() {
    for (std::size_t k = 0; k < path_.elements.size(); ++k) {
      const FixedPoint& p = std::get<FixedPoint>(path_.elements[k]);
      nodes_.push_back({p.body, poses_.toGlobal(p.body, p.p_BP_B), static_cast<int>(k), -1, false});
    }
    const int count = static_cast<int>(path_.opensim_wraps.size());
    surface_.assign(count, 0.0);
    action_.assign(count, OsimWrapAction::kNoWrap);
    std::vector<int> order(count);
    std::iota(order.begin(), order.end(), 0);
    const int passes = count < 2 ? 1 : kMaxPasses;
    double last_length = std::numeric_limits<double>::infinity();
    for (int pass = 0; pass < passes; ++pass) {
      for (int i : order) applyWrap(i);
      const double length = currentLength();
      if (std::abs(length - last_length) < kLengthConvergence) break;
      last_length = length;
      if (pass == 0 && count > 1 && action_[order[0]] == OsimWrapAction::kNoWrap &&
          action_[order[1]] == OsimWrapAction::kInside)
        std::swap(order[0], order[1]);
    }
    return state();
  }

 private:
  int position(int fixed) const {
    for (std::size_t j = 0; j < nodes_.size(); ++j)
      if (nodes_[j].fixed == fixed) return static_cast<int>(j);
    return -1;
  }

  void applyWrap(int i) {
    const OsimPathWrap& pw = path_.opensim_wraps[i];
    const OsimWrapObject& o = pw.object;
    nodes_.erase(std::remove_if(nodes_.begin(), nodes_.end(), [&](const Node& n) { return n.wrap == i; }),
                 nodes_.end());
    surface_[i] = 0.0;
    action_[i] = OsimWrapAction::kNoWrap;
    const int n_fixed = static_cast<int>(path_.elements.size());
    const int start = position(pw.range_first < 0 ? 0 : pw.range_first);
    const int end = position(pw.range_last < 0 ? n_fixed - 1 : pw.range_last);
    const Vec3 c_G = poses_.toGlobal(o.body, o.p_BO_B);
    const Mat3 R_GO = poses_.pose(o.body).R * o.R_BO;
    int best_at = -1;
    OsimSegmentWrap best;
    double best_change = std::numeric_limits<double>::infinity();
    for (int j = start; j < end; ++j) {
      const Node &a = nodes_[j], &b = nodes_[j + 1];
      if (a.wrap >= 0 && a.wrap == b.wrap) continue;
      const Vec3 p1 = R_GO.transpose() * (a.p_G - c_G), p2 = R_GO.transpose() * (b.p_G - c_G);
      const OsimSegmentWrap w = wrapOsimSegment(o, p1, p2);
      action_[i] = w.action;
      if (w.action == OsimWrapAction::kMandatory) {
        best = w;
        best_at = j;
        break;
      }
      if (w.action == OsimWrapAction::kWrapped) {
        const double change = w.length(p1, p2) - (p2 - p1).norm();
        if (change < best_change) {
          best_change = change;
          best = w;
          best_at = j;
        }
      }
    }
    if (best_at < 0) return;
    action_[i] = best.action;
    surface_[i] = best.surface_length;
    const Node r1{o.body, c_G + R_GO * best.r1, -1, i, true}, r2{o.body, c_G + R_GO * best.r2, -1, i, false};
    nodes_.insert(nodes_.begin() + best_at + 1, {r1, r2});
  }

  double currentLength() const {
    double l = std::accumulate(surface_.begin(), surface_.end(), 0.0);
    for (std::size_t j = 1; j < nodes_.size(); ++j)
      if (nodes_[j].wrap < 0 || nodes_[j].wrap != nodes_[j - 1].wrap)  // not the chord under a wrap's surface part
        l += (nodes_[j].p_G - nodes_[j - 1].p_G).norm();
    return l;
  }

  void addTerm(PathState& s, int body, const Vec3& p_G, const Vec3& g_G) const {
    poses_.addGradientTerm(s.gradient, body, p_G, g_G);
  }

  PathState state() const {
    PathState s;
    s.length = currentLength();
    for (std::size_t j = 0; j < nodes_.size(); ++j) {
      const Node& n = nodes_[j];
      PathPoint p;
      p.kind =
          n.wrap < 0 ? PathPointKind::kFixed : (n.first ? PathPointKind::kContactFirst : PathPointKind::kContactLast);
      p.element = n.wrap < 0 ? n.fixed : n.wrap;
      p.body = n.body;
      p.p_GP_G = n.p_G;
      p.p_BP_B = poses_.toBody(n.body, n.p_G);
      s.points.push_back(p);
      if (j == 0) continue;
      const Node& a = nodes_[j - 1];
      if (a.wrap >= 0 && a.wrap == n.wrap) continue;  // the surface part: both ends on one body
      const Vec3 u = wrap::unitOrZero(n.p_G - a.p_G);
      addTerm(s, a.body, a.p_G, -u);
      addTerm(s, n.body, n.p_G, u);
    }
    for (std::size_t i = 0; i < path_.opensim_wraps.size(); ++i) {
      ObstacleState o;
      o.element = static_cast<int>(i);
      o.kind = kindOf(path_.opensim_wraps[i].object.shape);
      const OsimWrapAction a = action_[i];
      o.status = a == OsimWrapAction::kInside ? ObstacleStatus::kEndPointInside
                 : surface_[i] > 0.0 || a == OsimWrapAction::kWrapped || a == OsimWrapAction::kMandatory
                     ? ObstacleStatus::kWrapped
                     : ObstacleStatus::kNoContact;
      o.part_status = {o.status, ObstacleStatus::kNoContact};
      o.surface_length = surface_[i];
      for (std::size_t j = 1; j + 2 < nodes_.size(); ++j)
        if (nodes_[j].wrap == static_cast<int>(i) && nodes_[j].first)
          o.length =
              (nodes_[j].p_G - nodes_[j - 1].p_G).norm() + surface_[i] + (nodes_[j + 2].p_G - nodes_[j + 1].p_G).norm();
      s.obstacles.push_back(o);
    }
    return s;
  }

  const PathDefinition& path_;
  BodyPoses poses_;
  std::vector<Node> nodes_;
  std::vector<double> surface_;
  std::vector<OsimWrapAction> action_;
};

}  // namespace

PathState evaluateOsimPath(const PathDefinition& path, const std::vector<BodyFrame>& frames) {
  return OsimEvaluator(path, frames).run();
}

}  // namespace girdle
