#include "geometry/path_evaluation.hpp"

#include <algorithm>
#include <map>

#include "geometry/body_poses.hpp"
#include "geometry/cylinder_wrap.hpp"
#include "geometry/double_cylinder_wrap.hpp"
#include "geometry/moving_points.hpp"
#include "geometry/opensim_wrap_path.hpp"
#include "geometry/overloaded.hpp"
#include "geometry/sphere_wrap.hpp"
#include "geometry/stub_wrap.hpp"
#include "geometry/wrap_math.hpp"

namespace girdle {

namespace {

class Evaluator {
 public:
  Evaluator(const PathDefinition& path, const std::vector<BodyFrame>& frames) : path_(path), poses_(frames) {}

  PathState run() {
    const auto& el = path_.elements;
    for (std::size_t k = 0; k < el.size(); ++k) {
      std::visit(Overloaded{[&](const FixedPoint& p) { fixedPoint(static_cast<int>(k), p); },
                            [&](const SphereObstacle& o) { sphere(static_cast<int>(k), o); },
                            [&](const CylinderObstacle& o) { cylinder(static_cast<int>(k), o); },
                            [&](const DoubleCylinderObstacle& o) { doubleCylinder(static_cast<int>(k), o); },
                            [&](const StubObstacle& o) { stub(static_cast<int>(k), o); }},
                 el[k]);
    }
    return std::move(state_);
  }

 private:
  const FixedPoint& fixed(int k) const { return std::get<FixedPoint>(path_.elements[k]); }

  void addTerm(int body, const Vec3& p_G, const Vec3& g_G) { poses_.addGradientTerm(state_.gradient, body, p_G, g_G); }
  // The end-point rule of an obstacle on body `o`: δℓ = g·(δp − δp̄_o), p̄_o the point of o at p.
  void addRelativeTerm(int body, int o, const Vec3& p_G, const Vec3& g_G) {
    if (body == o) return;  // both sides move together: the terms cancel
    addTerm(body, p_G, g_G);
    addTerm(o, p_G, -g_G);
  }

  void addPoint(PathPointKind kind, int element, int part, int body, const Vec3& p_G) {
    PathPoint p;
    p.kind = kind;
    p.element = element;
    p.part = part;
    p.body = body;
    p.p_GP_G = p_G;
    p.p_BP_B = poses_.toBody(body, p_G);
    state_.points.push_back(p);
  }

  void fixedPoint(int k, const FixedPoint& p) {
    const Vec3 p_G = poses_.toGlobal(p.body, p.p_BP_B);
    addPoint(PathPointKind::kFixed, k, 0, p.body, p_G);
    if (k > 0 && std::holds_alternative<FixedPoint>(path_.elements[k - 1])) {
      const FixedPoint& a = fixed(k - 1);
      const Vec3 a_G = poses_.toGlobal(a.body, a.p_BP_B);
      const Vec3 d = p_G - a_G;
      state_.length += d.norm();
      const Vec3 u = wrap::unitOrZero(d);
      addTerm(a.body, a_G, -u);
      addTerm(p.body, p_G, u);
    }
  }

  // Bounding points of obstacle k.
  struct Ends {
    int body_a, body_b;
    Vec3 a_G, b_G;
  };
  Ends ends(int k) const {
    const FixedPoint& a = fixed(k - 1);
    const FixedPoint& b = fixed(k + 1);
    return {a.body, b.body, poses_.toGlobal(a.body, a.p_BP_B), poses_.toGlobal(b.body, b.p_BP_B)};
  }

  // Common tail of the single-body obstacles: points, terms, state.
  void singleBody(int k, ObstacleKind kind, int o, const Vec3& c_G, const Mat3& R_GO, const SurfaceWrap& w) {
    const Ends e = ends(k);
    const Vec3 ga = R_GO * w.grad_a, gb = R_GO * w.grad_b;
    addRelativeTerm(e.body_a, o, e.a_G, ga);
    addRelativeTerm(e.body_b, o, e.b_G, gb);
    if (w.contact) {
      addPoint(PathPointKind::kContactFirst, k, 0, o, c_G + R_GO * w.first);
      if (w.has_seam) addPoint(PathPointKind::kSeam, k, 0, o, c_G + R_GO * w.seam);
      addPoint(PathPointKind::kContactLast, k, 0, o, c_G + R_GO * w.last);
    }
    state_.length += w.length;
    ObstacleState s;
    s.element = k;
    s.kind = kind;
    s.status = w.status;
    s.part_status = {w.status, ObstacleStatus::kNoContact};
    s.stub_contact = w.stub_contact;
    s.length = w.length;
    s.surface_length = w.surface_length;
    s.wrap_angle = {w.wrap_angle, 0.0};
    s.iterations = w.iterations;
    state_.obstacles.push_back(s);
  }

  void sphere(int k, const SphereObstacle& o) {
    const Ends e = ends(k);
    const Vec3 c_G = poses_.toGlobal(o.body, o.p_BO_B);
    const Mat3& R_GO = poses_.pose(o.body).R;
    const SurfaceWrap w =
        wrapSphere(R_GO.transpose() * (e.a_G - c_G), R_GO.transpose() * (e.b_G - c_G), 0.5 * std::abs(o.diameter));
    singleBody(k, ObstacleKind::kSphere, o.body, c_G, R_GO, w);
  }

  void cylinder(int k, const CylinderObstacle& o) {
    const Ends e = ends(k);
    const Vec3 c_G = poses_.toGlobal(o.body, o.p_BO_B);
    const Mat3 R_GO = poses_.pose(o.body).R * o.R_BO;
    const SurfaceWrap w = wrapCylinder(R_GO.transpose() * (e.a_G - c_G), R_GO.transpose() * (e.b_G - c_G),
                                       0.5 * std::abs(o.diameter), o.diameter > 0.0 ? 1 : -1);
    singleBody(k, ObstacleKind::kCylinder, o.body, c_G, R_GO, w);
  }

  void stub(int k, const StubObstacle& o) {
    const Ends e = ends(k);
    const Vec3 c_G = poses_.toGlobal(o.body, o.p_BO_B);
    const Mat3 R_GO = poses_.pose(o.body).R * o.R_BO;
    const SurfaceWrap w = wrapStub(R_GO.transpose() * (e.a_G - c_G), R_GO.transpose() * (e.b_G - c_G),
                                   0.5 * std::abs(o.diameter), o.diameter > 0.0 ? 1 : -1);
    singleBody(k, ObstacleKind::kStub, o.body, c_G, R_GO, w);
  }

  CylinderPlacement place(const CylinderObstacle& c) const {
    CylinderPlacement p;
    p.origin_G = poses_.toGlobal(c.body, c.p_BO_B);
    p.R_GO = poses_.pose(c.body).R * c.R_BO;
    p.radius = 0.5 * std::abs(c.diameter);
    p.sense = c.diameter > 0.0 ? 1 : -1;
    return p;
  }

  void doubleCylinder(int k, const DoubleCylinderObstacle& o) {
    const Ends e = ends(k);
    const std::array<int, 2> body{o.first.body, o.second.body};
    const DoubleCylinderWrap w = wrapDoubleCylinder(e.a_G, e.b_G, place(o.first), place(o.second));
    if (w.contact[0] && w.contact[1]) {
      addRelativeTerm(e.body_a, body[0], e.a_G, w.grad_a_G);
      addTerm(body[1], w.first_G[1], w.middle_G);
      addTerm(body[0], w.last_G[0], -w.middle_G);
      addRelativeTerm(e.body_b, body[1], e.b_G, w.grad_b_G);
    } else if (w.contact[0] || w.contact[1]) {
      const int o_body = w.contact[0] ? body[0] : body[1];
      addRelativeTerm(e.body_a, o_body, e.a_G, w.grad_a_G);
      addRelativeTerm(e.body_b, o_body, e.b_G, w.grad_b_G);
    } else {
      addTerm(e.body_a, e.a_G, w.grad_a_G);
      addTerm(e.body_b, e.b_G, w.grad_b_G);
    }
    for (int part = 0; part < 2; ++part) {
      if (!w.contact[part]) continue;
      addPoint(PathPointKind::kContactFirst, k, part, body[part], w.first_G[part]);
      addPoint(PathPointKind::kContactLast, k, part, body[part], w.last_G[part]);
    }
    state_.length += w.length;
    ObstacleState s;
    s.element = k;
    s.kind = ObstacleKind::kDoubleCylinder;
    s.part_status = w.status;
    s.status = severity(w.status[0]) >= severity(w.status[1]) ? w.status[0] : w.status[1];
    s.length = w.length;
    s.surface_length = w.surface_length;
    s.wrap_angle = w.wrap_angle;
    s.iterations = w.iterations;
    state_.obstacles.push_back(s);
  }

  const PathDefinition& path_;
  BodyPoses poses_;
  PathState state_;
};

}  // namespace

PathState evaluatePath(const PathDefinition& path, const std::vector<BodyFrame>& frames) {
  if (!path.moving_points.empty()) {
    std::vector<JointCoordinateFit> fits;
    PathState s = evaluatePath(placeMovingPoints(path, frames, fits), frames);
    addMovingPointTerms(path, fits, frames, s);
    return s;
  }
  if (!path.opensim_wraps.empty()) return evaluateOsimPath(path, frames);
  return Evaluator(path, frames).run();
}

std::vector<BodyForceBlock> unitTensionForce(const PathState& state) {
  std::map<int, Eigen::Matrix<double, 6, 1>> blocks;
  for (const LengthGradientTerm& t : state.gradient) {
    auto [it, inserted] = blocks.try_emplace(t.body, Eigen::Matrix<double, 6, 1>::Zero());
    it->second.head<3>() -= t.g_G;
    it->second.tail<3>() -= t.p_BP_B.cross(t.g_B);
  }
  for (const CoordinateLengthTerm& t : state.coordinate_terms) {
    auto [child, c_new] = blocks.try_emplace(t.child, Eigen::Matrix<double, 6, 1>::Zero());
    child->second -= t.force_derivative * t.speed_row.head<6>().transpose();
    if (t.parent == kGround) continue;
    auto [parent, p_new] = blocks.try_emplace(t.parent, Eigen::Matrix<double, 6, 1>::Zero());
    parent->second -= t.force_derivative * t.speed_row.tail<6>().transpose();
  }
  std::vector<BodyForceBlock> out;
  out.reserve(blocks.size());
  for (const auto& [body, f] : blocks) out.push_back({body, f});
  return out;
}

void addUnitTensionForce(const PathState& state, double tension, Eigen::Ref<Eigen::VectorXd> generalised_force) {
  for (const LengthGradientTerm& t : state.gradient) {
    generalised_force.segment<3>(6 * t.body) -= tension * t.g_G;
    generalised_force.segment<3>(6 * t.body + 3) -= tension * t.p_BP_B.cross(t.g_B);
  }
  for (const CoordinateLengthTerm& t : state.coordinate_terms) {
    generalised_force.segment<6>(6 * t.child) -= tension * t.force_derivative * t.speed_row.head<6>().transpose();
    if (t.parent != kGround)
      generalised_force.segment<6>(6 * t.parent) -= tension * t.force_derivative * t.speed_row.tail<6>().transpose();
  }
}

Eigen::VectorXd lengthGradient(const PathState& state, int body_count) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(6 * body_count);
  addUnitTensionForce(state, -1.0, g);
  return g;
}

double lengtheningVelocity(const PathState& state, const std::vector<BodyTwist>& twists) {
  double v = 0.0;
  for (const LengthGradientTerm& t : state.gradient) {
    const BodyTwist& tw = twists[t.body];
    v += t.g_G.dot(tw.v_GB_G) + t.p_BP_B.cross(t.g_B).dot(tw.w_GB_B);
  }
  for (const CoordinateLengthTerm& t : state.coordinate_terms) {
    const auto block = [&](int body, int at) {
      const BodyTwist& tw = twists[body];
      return (t.speed_row.segment<3>(at) * tw.v_GB_G).value() + (t.speed_row.segment<3>(at + 3) * tw.w_GB_B).value();
    };
    double u = block(t.child, 0);
    if (t.parent != kGround) u += block(t.parent, 6);
    v += t.length_derivative * u;
  }
  return v;
}

}  // namespace girdle
