#include "optim/glenoid_frame.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <variant>

#include "multibody/spherical_joint.hpp"
#include "optim/sharing_problem.hpp"

namespace girdle {

namespace {

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

void checkAngle(const char* what, double deg) {
  if (!std::isfinite(deg) || std::abs(deg) >= 90.0)
    throw std::invalid_argument(std::string("glenoid frame: ") + what +
                                " must be finite and within (-90, 90) deg (got " + std::to_string(deg) + ")");
}

}  // namespace

GlenoidFrame ScapularGlenoidFrame::inGlobal(const Mat3& R_GB) const {
  GlenoidFrame g;
  g.normal_G = R_GB * normal_B;
  g.zero_direction_G = R_GB * superior_B;
  g.sense = sense;
  return g;
}

Mat3 ScapularGlenoidFrame::R_BF() const {
  Mat3 R;
  R.col(0) = anterior_B;
  R.col(1) = superior_B;
  R.col(2) = normal_B;
  return R;
}

ScapularGlenoidFrame scapularGlenoidFrame(const Vec3& ac, const Vec3& ts, const Vec3& ai, const Vec3& gh,
                                          const GlenoidFrameOptions& o, double head_radius_m) {
  checkAngle("version_deg", o.version_deg);
  checkAngle("inclination_deg", o.inclination_deg);
  if (!std::isfinite(head_radius_m) || head_radius_m < 0.0)
    throw std::invalid_argument("glenoid frame: the humeral head radius must be finite and >= 0");
  if (!ac.allFinite() || !ts.allFinite() || !ai.allFinite() || !gh.allFinite())
    throw std::invalid_argument("glenoid frame: the landmarks must be finite");
  const double s = o.left_shoulder ? -1.0 : 1.0;
  const Vec3 a = ac - ts, b = ai - ts;
  const Vec3 cross = a.cross(b);
  if (cross.norm() <= 1e-6 * a.norm() * b.norm())
    throw std::invalid_argument("glenoid frame: AC, TS and AI are collinear: no scapular plane");
  ScapularGlenoidFrame f;
  f.plane_normal_B = s * cross.normalized();
  const Vec3& p = f.plane_normal_B;
  const Vec3 d = gh - ts;
  const Vec3 t = d - d.dot(p) * p;
  if (t.norm() <= 1e-6 * std::max(d.norm(), 1e-12))
    throw std::invalid_argument("glenoid frame: TS -> GH is normal to the scapular plane: no transverse axis");
  f.transverse_axis_B = t.normalized();
  const Vec3 u = s * f.transverse_axis_B.cross(p);
  const double iota = radians(o.inclination_deg), psi = radians(o.version_deg);
  const Vec3 n1 = std::cos(iota) * f.transverse_axis_B + std::sin(iota) * u;
  f.superior_B = std::cos(iota) * u - std::sin(iota) * f.transverse_axis_B;
  f.normal_B = std::cos(psi) * n1 - std::sin(psi) * p;
  f.anterior_B = std::cos(psi) * p + std::sin(psi) * n1;
  f.sense = f.normal_B.cross(f.superior_B).dot(f.anterior_B) > 0.0 ? +1 : -1;
  f.head_centre_B = gh;
  f.head_radius_m = head_radius_m;
  f.centre_B = gh - head_radius_m * f.normal_B;
  f.version_deg = o.version_deg;
  f.inclination_deg = o.inclination_deg;
  return f;
}

std::optional<double> humeralHeadRadius(const MusculoskeletalModel& model, int humerus, const Vec3& p_B) {
  std::optional<double> r;
  for (const MuscleSegment& s : model.segments())
    for (const PathElement& e : s.path.elements)
      if (const auto* sphere = std::get_if<SphereObstacle>(&e))
        if (sphere->body == humerus && (sphere->p_BO_B - p_B).norm() <= 1e-3) {
          const double radius = std::abs(sphere->diameter) / 2.0;
          if (!r || radius > *r) r = radius;
        }
  return r;
}

ScapularGlenoidFrame scapularGlenoidFrame(const MusculoskeletalModel& model, const std::string& scapula_body,
                                          const std::string& gh_joint, const GlenoidFrameOptions& o) {
  const Model& skel = model.skeleton();
  const auto scapula = skel.findBody(scapula_body);
  if (!scapula)
    throw SharingProblemError("model " + skel.name() + ": no body '" + scapula_body + "' for the glenoid frame");
  auto landmark = [&](const std::string& name) {
    const auto k = skel.findLandmark(scapula_body, name);
    if (!k)
      throw SharingProblemError("model " + skel.name() + ": the glenoid frame needs landmark " + scapula_body + "/" +
                                name + " (GlenoidFrameOptions names AC, TS, AI and GH on the scapula)");
    return skel.landmarks()[*k].p_BL_B;
  };
  const Vec3 ac = landmark(o.acromioclavicular), ts = landmark(o.trigonum_spinae), ai = landmark(o.angulus_inferior),
             gh = landmark(o.head_centre);
  // The humeral head: a sphere of the humerus centred at its side of the GH joint.
  double radius = 0.0;
  if (const auto k = skel.findConstraint(gh_joint))
    if (const auto* joint = dynamic_cast<const SphericalJoint*>(&skel.constraint(*k))) {
      const bool scapula_is_a = joint->bodyA() == *scapula;
      if (scapula_is_a || joint->bodyB() == *scapula) {
        const int humerus = scapula_is_a ? joint->bodyB() : joint->bodyA();
        const Vec3& p = scapula_is_a ? joint->pointOnB() : joint->pointOnA();
        if (humerus >= 0)
          if (const auto r = humeralHeadRadius(model, humerus, p)) radius = *r;
      }
    }
  try {
    return scapularGlenoidFrame(ac, ts, ai, gh, o, radius);
  } catch (const std::invalid_argument& e) {
    throw SharingProblemError("model " + skel.name() + ", body " + scapula_body + ": " + e.what());
  }
}

}  // namespace girdle
