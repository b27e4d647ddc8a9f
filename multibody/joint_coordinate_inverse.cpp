#include "multibody/joint_coordinate_inverse.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace girdle {

namespace {

constexpr double kResidualTolerance = 1e-13;
constexpr double kStepTolerance = 1e-15;
constexpr int kMaxSteps = 40;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kReached = 1e-9;  // |e| of a pose the joint reaches (m, rad)

struct Pose {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
};

Mat3 normalisedRotation(const BodyFrame& f) {
  const double n2 = f.p_GB.squaredNorm();
  return n2 > 0.0 ? Mat3(f.R_GB / n2) : f.R_GB;
}

/// X_FM from the frames of the joint's parent and child.
Pose relativePose(const TreeJoint& j, const std::vector<BodyFrame>& frames) {
  const bool ground = j.parent == kGround;
  const Mat3 R_P = ground ? Mat3::Identity() : normalisedRotation(frames[j.parent]);
  const Vec3 r_P = ground ? Vec3::Zero() : frames[j.parent].r_GB_G;
  const Mat3 R_C = normalisedRotation(frames[j.child]);
  const Mat3 R_GF = R_P * j.R_PF;
  Pose out;
  out.R = R_GF.transpose() * R_C * j.R_CM;
  out.p = R_GF.transpose() * (frames[j.child].r_GB_G + R_C * j.s_CM - (r_P + R_P * j.s_PF));
  return out;
}

Eigen::Matrix<double, 6, 1> poseError(const TreeJoint& j, const Eigen::VectorXd& x, const Pose& target) {
  const RelativeMotion m = jointPose(j, x);
  const Eigen::AngleAxisd rot(Mat3(target.R * m.R.transpose()));
  Eigen::Matrix<double, 6, 1> e;
  e << target.p - m.p, rot.angle() * rot.axis();
  return e;
}

/// Gauss–Newton from x (all coordinates), over the inverse's coordinates.
double solveFrom(const JointCoordinateInverse& inv, const Pose& target, Eigen::VectorXd& x, int& iterations) {
  const int nc = static_cast<int>(x.size());
  const Eigen::Index k = static_cast<Eigen::Index>(inv.coordinates.size());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nc);
  Eigen::Matrix<double, 6, 1> e = poseError(inv.joint, x, target);
  Eigen::MatrixXd W(6, k);
  for (int step = 0; step < kMaxSteps && e.norm() > kResidualTolerance; ++step) {
    for (Eigen::Index c = 0; c < k; ++c) {
      const RelativeMotion unit = jointMotion(inv.joint, x, Eigen::VectorXd::Unit(nc, inv.coordinates[c]), zero);
      W.col(c) << unit.p_rate, unit.w;
    }
    const Eigen::VectorXd delta = W.completeOrthogonalDecomposition().solve(e);
    for (Eigen::Index c = 0; c < k; ++c) x[inv.coordinates[c]] += delta[c];
    ++iterations;
    const Eigen::Matrix<double, 6, 1> e_new = poseError(inv.joint, x, target);
    const bool stalled = delta.norm() <= kStepTolerance;
    e = e_new;
    if (stalled) break;
  }
  return e.norm();
}

/// Moves the periodic coordinates by multiples of 2π: into the range if possible, nearest the
/// reference among the candidates; returns the total range violation.
double normalise(const JointCoordinateInverse& inv, Eigen::VectorXd& x) {
  double violation = 0.0;
  for (std::size_t c = 0; c < inv.coordinates.size(); ++c) {
    const int i = inv.coordinates[c];
    const double lo = inv.range_min[c], hi = inv.range_max[c], ref = inv.reference[i];
    auto outside = [&](double v) { return v < lo ? lo - v : v > hi ? v - hi : 0.0; };
    if (inv.periodic[c]) {
      // The representative nearest the reference, then its neighbours one period away.
      const double base = x[i] + kTwoPi * std::round((ref - x[i]) / kTwoPi);
      double best = base;
      for (const double cand : {base - kTwoPi, base + kTwoPi}) {
        const double vb = outside(best), vc = outside(cand);
        if (vc < vb || (vc == vb && std::abs(cand - ref) < std::abs(best - ref))) best = cand;
      }
      x[i] = best;
    }
    violation += outside(x[i]);
  }
  return violation;
}

double distanceToReference(const JointCoordinateInverse& inv, const Eigen::VectorXd& x) {
  double d = 0.0;
  for (const int i : inv.coordinates) d += (x[i] - inv.reference[i]) * (x[i] - inv.reference[i]);
  return d;
}

/// A rotation about unit axis n: (M − Mᵀ)/2 = sin θ [n]×, trace M = 1 + 2 cos θ.
double angleAbout(const Mat3& M, const Vec3& n) {
  const Vec3 v(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
  return std::atan2(0.5 * n.dot(v), 0.5 * (M.trace() - 1.0));
}

/// The angle that turns a about n onto b (their parts normal to n); `fallback` when either
/// part vanishes (the singular pose: the angle is not defined by this pair).
double turnAbout(const Vec3& n, const Vec3& a, const Vec3& b, double fallback) {
  const Vec3 ap = a - n * n.dot(a), bp = b - n * n.dot(b);
  if (ap.norm() < 1e-9 || bp.norm() < 1e-9) return fallback;
  return std::atan2(n.dot(ap.cross(bp)), ap.dot(bp));
}

/// Closed form for a joint whose free coordinates drive translations (along F's axes, before
/// any rotation) and exactly three rotations, each by one coordinate, with constant steps
/// between them (a CustomJoint): R = C0 Rot(a1, θ1) C1 Rot(a2, θ2) C2 Rot(a3, θ3) C3 is
/// rewritten as Rot(n1, θ1) Rot(n2, θ2) Rot(n3, θ3) and solved as Davenport angles:
/// n1ᵀ R n3 = A cos θ2 + B sin θ2 + C gives θ2 = φ ± acos(·), φ = atan2(B, A), the branch point;
/// θ1 turns Rot(n2, θ2) n3 onto R n3 about n1, θ3 is the rest about n3. Returns the two
/// branches (x vectors, with the sign of sin(θ2 − φ) of each), or nothing when the joint has
/// another form.
struct Branch {
  Eigen::VectorXd x;
  int side = 0;
};
std::optional<std::array<Branch, 2>> rotationChainBranches(const JointCoordinateInverse& inv, const Pose& target,
                                                           int* reference_side) {
  const auto isFree = [&](int c) {
    return std::find(inv.coordinates.begin(), inv.coordinates.end(), c) != inv.coordinates.end();
  };
  const auto value = [&](const JointStep& s) {
    return s.coordinate < 0 ? s.offset : s.slope * inv.reference[s.coordinate] + s.offset;
  };
  std::vector<Mat3> constants{Mat3::Identity()};
  std::vector<const JointStep*> rotations, translations;
  Vec3 fixed_p = Vec3::Zero();
  std::vector<int> used;
  for (const JointStep& s : inv.joint.steps) {
    const bool free = s.coordinate >= 0 && s.slope != 0.0 && isFree(s.coordinate);
    if (free) {
      if (std::find(used.begin(), used.end(), s.coordinate) != used.end()) return std::nullopt;
      used.push_back(s.coordinate);
    }
    switch (s.kind) {
      case JointStep::Kind::kEllipsoidOrigin: return std::nullopt;
      case JointStep::Kind::kTranslation:
        if (!rotations.empty() || !constants.back().isIdentity(0.0)) {
          if (free || value(s) != 0.0) return std::nullopt;  // a translation after a rotation
          break;
        }
        if (free)
          translations.push_back(&s);
        else
          fixed_p += s.axis * value(s);
        break;
      case JointStep::Kind::kRotation:
        if (free) {
          rotations.push_back(&s);
          constants.push_back(Mat3::Identity());
        } else {
          constants.back() = constants.back() * Eigen::AngleAxisd(value(s), s.axis).toRotationMatrix();
        }
        break;
    }
  }
  if (rotations.size() != 3 || used.size() != inv.coordinates.size()) return std::nullopt;
  Eigen::VectorXd x = inv.reference;
  // Translations: p = fixed + Σ (slope x + offset) a, least squares over their coordinates.
  if (!translations.empty()) {
    Eigen::MatrixXd A(3, static_cast<Eigen::Index>(translations.size()));
    Vec3 rhs = target.p - fixed_p;
    for (std::size_t i = 0; i < translations.size(); ++i) {
      A.col(static_cast<Eigen::Index>(i)) = translations[i]->axis * translations[i]->slope;
      rhs -= translations[i]->axis * translations[i]->offset;
    }
    const Eigen::VectorXd z = A.completeOrthogonalDecomposition().solve(rhs);
    for (std::size_t i = 0; i < translations.size(); ++i)
      x[translations[i]->coordinate] = z[static_cast<Eigen::Index>(i)];
  }
  const Mat3 C1 = constants[1], C12 = constants[1] * constants[2];
  const Vec3 n1 = rotations[0]->axis, n2 = C1 * rotations[1]->axis, n3 = C12 * rotations[2]->axis;
  const Mat3 R = constants[0].transpose() * target.R * constants[3].transpose() * C12.transpose();
  const double A = n1.dot(n3) - n1.dot(n2) * n2.dot(n3), B = n1.dot(n2.cross(n3)), C = n1.dot(n2) * n2.dot(n3);
  const double rho = std::hypot(A, B);
  if (rho < 1e-9) return std::nullopt;
  const double phi = std::atan2(B, A);
  const double c = std::clamp((n1.dot(R * n3) - C) / rho, -1.0, 1.0);
  const auto angleOf = [](const JointStep& s, double theta) { return (theta - s.offset) / s.slope; };
  const double theta1_ref = value(*rotations[0]);
  const double theta2_ref = value(*rotations[1]);
  *reference_side = std::sin(theta2_ref - phi) >= 0.0 ? 1 : -1;
  std::array<Branch, 2> out;
  for (int b = 0; b < 2; ++b) {
    const int side = b == 0 ? 1 : -1;
    const double t2 = phi + side * std::acos(c);
    const Mat3 R2 = Eigen::AngleAxisd(t2, n2).toRotationMatrix();
    const double t1 = turnAbout(n1, R2 * n3, R * n3, theta1_ref);
    const Mat3 M = (Eigen::AngleAxisd(t1, n1).toRotationMatrix() * R2).transpose() * R;
    const double t3 = angleAbout(M, n3);
    out[static_cast<std::size_t>(b)].x = x;
    out[static_cast<std::size_t>(b)].x[rotations[0]->coordinate] = angleOf(*rotations[0], t1);
    out[static_cast<std::size_t>(b)].x[rotations[1]->coordinate] = angleOf(*rotations[1], t2);
    out[static_cast<std::size_t>(b)].x[rotations[2]->coordinate] = angleOf(*rotations[2], t3);
    out[static_cast<std::size_t>(b)].side = side;
  }
  return out;
}

}  // namespace

JointCoordinateInverse jointCoordinateInverse(const JointCoordinates& joints, int joint) {
  JointCoordinateInverse inv;
  inv.joint = joints.joints.at(static_cast<std::size_t>(joint));
  inv.reference = joints.defaultValues();
  int ellipsoid_rotations = 0;
  bool before_ellipsoid = true;
  std::vector<int> first_rotation_component;  // per step: the ω component of an ellipsoid rotation, or −1
  bool has_ellipsoid = false;
  for (const JointStep& s : inv.joint.steps)
    has_ellipsoid = has_ellipsoid || s.kind == JointStep::Kind::kEllipsoidOrigin;
  for (const JointStep& s : inv.joint.steps) {
    if (s.kind == JointStep::Kind::kEllipsoidOrigin) before_ellipsoid = false;
    const bool ellipsoid_rotation = has_ellipsoid && before_ellipsoid && s.kind == JointStep::Kind::kRotation;
    first_rotation_component.push_back(ellipsoid_rotation ? ellipsoid_rotations : -1);
    if (ellipsoid_rotation) ++ellipsoid_rotations;
    if (!s.driven()) continue;
    const JointCoordinate& c = joints.coordinates.at(static_cast<std::size_t>(s.coordinate));
    if (c.locked) continue;
    bool known = false;
    for (const int i : inv.coordinates) known = known || i == s.coordinate;
    if (!known) {
      inv.coordinates.push_back(s.coordinate);
      inv.range_min.push_back(c.range_min);
      inv.range_max.push_back(c.range_max);
      inv.periodic.push_back(true);
      inv.angular_velocity_component.push_back(-1);
    }
  }
  // Periodicity and ellipsoid components, per coordinate over all of its steps.
  for (std::size_t c = 0; c < inv.coordinates.size(); ++c)
    for (std::size_t k = 0; k < inv.joint.steps.size(); ++k) {
      const JointStep& s = inv.joint.steps[k];
      if (!s.driven() || s.coordinate != inv.coordinates[c]) continue;
      if (s.kind != JointStep::Kind::kRotation || std::abs(std::abs(s.slope) - 1.0) > 0.0) inv.periodic[c] = false;
      if (first_rotation_component[k] >= 0) inv.angular_velocity_component[c] = first_rotation_component[k];
    }
  return inv;
}

JointCoordinateFit fitJointCoordinates(const JointCoordinateInverse& inv, const std::vector<BodyFrame>& frames) {
  JointCoordinateFit fit;
  fit.x = inv.reference;
  if (inv.coordinates.empty()) return fit;
  const Pose target = relativePose(inv.joint, frames);
  int reference_side = 0;
  if (const auto branches = rotationChainBranches(inv, target, &reference_side)) {
    // Both branches, polished by Gauss–Newton (a pose the joint does not quite reach); kept:
    // the one in range, then the one on the reference's side of the branch point.
    bool first = true;
    for (const Branch& b : *branches) {
      Eigen::VectorXd x = b.x;
      int iterations = 0;
      const double residual = solveFrom(inv, target, x, iterations);
      const double violation = normalise(inv, x);
      fit.iterations += iterations;
      const bool better = first || violation < fit.range_violation - 1e-12 ||
                          (std::abs(violation - fit.range_violation) <= 1e-12 && b.side == reference_side);
      if (better) {
        fit.x = x;
        fit.residual = residual;
        fit.range_violation = violation;
      }
      first = false;
    }
    fit.starts = 2;
    return fit;
  }
  fit.residual = solveFrom(inv, target, fit.x, fit.iterations);
  fit.range_violation = normalise(inv, fit.x);
  if (fit.range_violation == 0.0 && fit.residual <= kReached) return fit;
  // Outside the ranges, or the pose not reached from the reference: the other branches.
  std::vector<std::size_t> periodic;
  for (std::size_t c = 0; c < inv.coordinates.size(); ++c)
    if (inv.periodic[c]) periodic.push_back(c);
  const std::size_t subsets = periodic.size() >= 8 ? 0 : (std::size_t{1} << periodic.size());
  // Candidates rank by: the pose reached, then the range violation, then the distance to the reference.
  const auto better = [&](double residual, double violation, const Eigen::VectorXd& x) {
    const bool reached = residual <= kReached, best_reached = fit.residual <= kReached;
    if (reached != best_reached) return reached;
    if (!reached) return residual < fit.residual;
    if (std::abs(violation - fit.range_violation) > 1e-12) return violation < fit.range_violation;
    return distanceToReference(inv, x) < distanceToReference(inv, fit.x);
  };
  for (std::size_t mask = 1; mask < subsets; ++mask) {
    Eigen::VectorXd x = inv.reference;
    for (std::size_t b = 0; b < periodic.size(); ++b)
      if (mask & (std::size_t{1} << b)) x[inv.coordinates[periodic[b]]] += std::numbers::pi;
    int iterations = 0;
    const double residual = solveFrom(inv, target, x, iterations);
    fit.iterations += iterations;
    ++fit.starts;
    const double violation = normalise(inv, x);
    if (better(residual, violation, x)) {
      fit.x = x;
      fit.residual = residual;
      fit.range_violation = violation;
    }
  }
  return fit;
}

JointDriverRows jointSpeedRows(const JointCoordinateInverse& inv, const Eigen::VectorXd& x,
                               const std::vector<BodyFrame>& frames) {
  JointDriverRows rows = jointDriverRows(inv.joint, inv.coordinates, x, frames);
  // Ellipsoid rotations: u = N ẋ with N's columns the unit-rate angular velocities in F.
  std::vector<Eigen::Index> ellipsoid;
  for (std::size_t c = 0; c < inv.coordinates.size(); ++c)
    if (inv.angular_velocity_component[c] >= 0) ellipsoid.push_back(static_cast<Eigen::Index>(c));
  if (ellipsoid.empty()) return rows;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(x.size());
  Eigen::MatrixXd N(3, static_cast<Eigen::Index>(ellipsoid.size()));
  for (std::size_t e = 0; e < ellipsoid.size(); ++e)
    N.col(static_cast<Eigen::Index>(e)) =
        jointMotion(inv.joint, x, Eigen::VectorXd::Unit(x.size(), inv.coordinates[ellipsoid[e]]), zero).w;
  Eigen::MatrixXd rates(static_cast<Eigen::Index>(ellipsoid.size()), 12);
  for (std::size_t e = 0; e < ellipsoid.size(); ++e) rates.row(static_cast<Eigen::Index>(e)) = rows.row(ellipsoid[e]);
  const Eigen::MatrixXd omega = N * rates;  // 3 × 12: ω_FM in F
  for (std::size_t e = 0; e < ellipsoid.size(); ++e)
    rows.row(ellipsoid[e]) = omega.row(inv.angular_velocity_component[static_cast<std::size_t>(ellipsoid[e])]);
  return rows;
}

}  // namespace girdle
