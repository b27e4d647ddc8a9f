#include "geometry/double_cylinder_wrap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "geometry/cylinder_wrap.hpp"
#include "geometry/wrap_math.hpp"

namespace girdle {

namespace {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

Vec3 toFrame(const CylinderPlacement& c, const Vec3& p_G) { return c.R_GO.transpose() * (p_G - c.origin_G); }
Vec3 toGlobal(const CylinderPlacement& c, const Vec3& p_O) { return c.origin_G + c.R_GO * p_O; }

// The coupled problem: T on U written as (u, z), L(u, z) = ℓ_U(a, T) + ℓ_V(T, b).
class Coupled {
 public:
  Coupled(const Vec3& a_U, const Vec3& b_V, const CylinderPlacement& u, const CylinderPlacement& v)
      : a_(a_U),
        b_V_(b_V),
        R_U_(u.radius),
        s_U_(u.sense >= 0 ? 1.0 : -1.0),
        R_V_(v.radius),
        s_V_(v.sense >= 0 ? 1 : -1) {
    const double d = std::hypot(a_.x(), a_.y());
    double alpha = 0.0;
    wrap::tangentFrom(d, R_U_, &t_a_, &alpha);
    theta_q_ = std::atan2(a_.y(), a_.x()) + s_U_ * alpha;
    R_VU_ = v.R_GO.transpose() * u.R_GO;
    c_VU_ = v.R_GO.transpose() * (u.origin_G - v.origin_G);
  }

  struct Eval {
    double F = 0.0;
    Vec2 residual = Vec2::Zero();  // tangency of T → G to U at T, and pitch match
    Vec3 m_U = Vec3::Zero();       // unit direction T → G (U frame)
    double l_u = 0.0, l_xy = 0.0, theta_t = 0.0;
    Vec3 T_U = Vec3::Zero();
    SurfaceWrap wv;
  };

  Eval eval(double u, double z) const {
    Eval e;
    e.theta_t = theta_q_ + s_U_ * u / R_U_;
    e.T_U = wrap::radialPoint(R_U_, e.theta_t, z);
    e.l_xy = t_a_ + u;
    const double dz = z - a_.z();
    e.l_u = std::max(std::hypot(e.l_xy, dz), 1e-300);
    const Vec3 T_V = R_VU_ * e.T_U + c_VU_;
    e.wv = wrapCylinder(T_V, b_V_, R_V_, s_V_);
    e.F = e.l_u + e.wv.length;
    e.m_U = R_VU_.transpose() * (-e.wv.grad_a);
    const Vec3 n_U(std::cos(e.theta_t), std::sin(e.theta_t), 0.0);
    e.residual << e.m_U.dot(n_U), e.m_U.z() - dz / e.l_u;
    return e;
  }

  /// (u, z) of a point of U's surface (U frame), u measured from Q in the sense of U.
  Vec2 parameters(const Vec3& T_U) const {
    const double theta = std::atan2(T_U.y(), T_U.x());
    double delta = wrap::angleToPi(s_U_ * (theta - theta_q_));
    if (delta < 0.0) delta = 0.0;
    return {R_U_ * delta, T_U.z()};
  }

  double uMax() const { return wrap::kPi * R_U_; }
  double radiusU() const { return R_U_; }
  double tangentA() const { return t_a_; }
  double thetaQ() const { return theta_q_; }
  double senseU() const { return s_U_; }
  const Vec3& a() const { return a_; }

 private:
  Vec3 a_, b_V_;
  double R_U_, s_U_, R_V_;
  int s_V_;
  double t_a_ = 0.0, theta_q_ = 0.0;
  Mat3 R_VU_;
  Vec3 c_VU_;
};

struct CoupledResult {
  Vec2 x;
  Coupled::Eval e;
  int iterations = 0;
};

// Newton's method on the tangency conditions at T (G follows from V's closed form, so the
// segment T → G is always tangent to V). Minimising L over T instead would be degenerate:
// the length is stationary to second order when the contact point slides along the path.
std::optional<CoupledResult> solveCoupled(const Coupled& c, Vec2 x) {
  const double u_max = c.uMax();
  const double R = c.radiusU();
  x[0] = std::clamp(x[0], 0.0, u_max);
  Coupled::Eval e = c.eval(x[0], x[1]);
  const double h = 1e-7 * R;
  int it = 0;
  bool converged = false;
  for (; it < 50; ++it) {
    if (e.residual.lpNorm<Eigen::Infinity>() < 1e-14) {
      converged = true;
      break;
    }
    Mat2 J;
    for (int j = 0; j < 2; ++j) {
      Vec2 xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      J.col(j) = (c.eval(xp[0], xp[1]).residual - c.eval(xm[0], xm[1]).residual) / (2.0 * h);
    }
    if (!(std::abs(J.determinant()) > 1e-300)) break;
    Vec2 step = -J.inverse() * e.residual;
    const double norm = step.norm();
    if (norm > 0.5 * R) step *= 0.5 * R / norm;
    // Backtracking on |residual|².
    double alpha = 1.0;
    bool moved = false;
    const double merit = e.residual.squaredNorm();
    for (int k = 0; k < 30; ++k) {
      Vec2 xn = x + alpha * step;
      xn[0] = std::clamp(xn[0], 0.0, u_max);
      const Coupled::Eval en = c.eval(xn[0], xn[1]);
      if (en.residual.squaredNorm() < merit * (1.0 - 1e-4 * alpha)) {
        moved = true;
        x = xn;
        e = en;
        break;
      }
      alpha *= 0.5;
    }
    if (!moved) {
      converged = e.residual.lpNorm<Eigen::Infinity>() < 1e-11;
      break;
    }
  }
  if (!converged) return std::nullopt;
  // The root must leave T forwards (in U's sense), not backwards.
  const Vec3 forward = c.senseU() * wrap::azimuthal(e.theta_t);
  if (!(e.m_U.dot(forward) > 0.0)) return std::nullopt;
  return CoupledResult{x, e, it};
}

struct Candidate {
  DoubleCylinderWrap w;
  int wrong_sides = 0;
};

int countWrongSides(const DoubleCylinderWrap& w) {
  return (w.status[0] == ObstacleStatus::kWrongSide) + (w.status[1] == ObstacleStatus::kWrongSide);
}

// Only one cylinder (index k) touches the path: its wrap of a → b.
DoubleCylinderWrap single(const SurfaceWrap& s, int k, const CylinderPlacement& c, ObstacleStatus other) {
  DoubleCylinderWrap w;
  w.status[k] = s.status;
  w.status[1 - k] = other;
  w.length = s.length;
  w.surface_length = s.surface_length;
  w.contact[k] = s.contact;
  w.first_G[k] = toGlobal(c, s.first);
  w.last_G[k] = toGlobal(c, s.last);
  w.wrap_angle[k] = s.wrap_angle;
  w.grad_a_G = c.R_GO * s.grad_a;
  w.grad_b_G = c.R_GO * s.grad_b;
  return w;
}

}  // namespace

DoubleCylinderWrap wrapDoubleCylinder(const Vec3& a_G, const Vec3& b_G, const CylinderPlacement& cu,
                                      const CylinderPlacement& cv) {
  const Vec3 a_U = toFrame(cu, a_G), b_U = toFrame(cu, b_G);
  const Vec3 a_V = toFrame(cv, a_G), b_V = toFrame(cv, b_G);
  std::vector<Candidate> candidates;
  auto add = [&](const DoubleCylinderWrap& w) { candidates.push_back({w, countWrongSides(w)}); };

  const SurfaceWrap u1 = wrapCylinder(a_U, b_U, cu.radius, cu.sense);
  const SurfaceWrap v2 = wrapCylinder(a_V, b_V, cv.radius, cv.sense);
  std::optional<SurfaceWrap> v1, u2;
  if (u1.contact) {
    v1 = wrapCylinder(toFrame(cv, toGlobal(cu, u1.last)), b_V, cv.radius, cv.sense);
    if (!v1->contact) add(single(u1, 0, cu, v1->status));
  }
  if (v2.contact) {
    u2 = wrapCylinder(a_U, toFrame(cu, toGlobal(cv, v2.first)), cu.radius, cu.sense);
    if (!u2->contact) add(single(v2, 1, cv, u2->status));
  }
  if (!u1.contact && !v2.contact) {
    const SurfaceWrap s = straightWrap(a_G, b_G, ObstacleStatus::kNoContact);
    DoubleCylinderWrap w;
    w.status = {u1.status, v2.status};
    w.length = s.length;
    w.grad_a_G = s.grad_a;
    w.grad_b_G = s.grad_b;
    add(w);
  }
  const bool try_both = (u1.contact && v1 && v1->contact) || (v2.contact && u2 && u2->contact);
  if (try_both) {
    const wrap::EndProjection pa = wrap::projectOntoCylinder(a_U, cu.radius);
    const Coupled coupled(pa.point, b_V, cu, cv);
    std::vector<Vec2> starts;
    if (u1.contact) starts.push_back(coupled.parameters(u1.last));
    if (u2 && u2->contact) starts.push_back(coupled.parameters(u2->last));
    for (const Vec2& x0 : starts) {
      const std::optional<CoupledResult> r = solveCoupled(coupled, x0);
      if (!r) continue;
      const double u = r->x[0];
      const Coupled::Eval& e = r->e;
      if (!(u > 1e-12 * cu.radius && u < coupled.uMax() * (1.0 - 1e-12)) || !e.wv.contact) continue;
      DoubleCylinderWrap w;
      const double s_U = coupled.senseU();
      const double dz = e.T_U.z() - pa.point.z();
      const Vec3 q_U = wrap::radialPoint(cu.radius, coupled.thetaQ(), pa.point.z() + dz * coupled.tangentA() / e.l_xy);
      const Vec3 t_first_U = (e.l_xy * s_U * wrap::azimuthal(coupled.thetaQ()) + dz * Vec3::UnitZ()) / e.l_u;
      Vec3 grad_a_U = -t_first_U;
      double length = e.F;
      w.status[0] = ObstacleStatus::kWrapped;
      if (pa.inside) {
        grad_a_U = pa.jacobian.transpose() * grad_a_U - pa.normal;
        length += pa.depth;
        w.status[0] = ObstacleStatus::kEndPointInside;
      }
      w.status[1] = e.wv.status;
      w.length = length;
      w.surface_length = e.l_u * u / e.l_xy + e.wv.surface_length;
      w.contact = {true, true};
      w.first_G = {toGlobal(cu, q_U), toGlobal(cv, e.wv.first)};
      w.last_G = {toGlobal(cu, e.T_U), toGlobal(cv, e.wv.last)};
      w.wrap_angle = {u / cu.radius, e.wv.wrap_angle};
      w.grad_a_G = cu.R_GO * grad_a_U;
      w.grad_b_G = cv.R_GO * e.wv.grad_b;
      w.middle_G = -(cv.R_GO * e.wv.grad_a);
      w.iterations = r->iterations;
      add(w);
      break;
    }
  }
  if (candidates.empty()) {
    const SurfaceWrap s = straightWrap(a_G, b_G, ObstacleStatus::kNoSolution);
    DoubleCylinderWrap w;
    w.status = {ObstacleStatus::kNoSolution, ObstacleStatus::kNoSolution};
    w.length = s.length;
    w.grad_a_G = s.grad_a;
    w.grad_b_G = s.grad_b;
    return w;
  }
  const auto best = std::min_element(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    if (x.wrong_sides != y.wrong_sides) return x.wrong_sides < y.wrong_sides;
    return x.w.length < y.w.length;
  });
  return best->w;
}

}  // namespace girdle
