#include "motion/abduction.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "motion/euler_angles.hpp"
#include "motion/isb_angles.hpp"
#include "motion/time_profile.hpp"

namespace girdle::motion {

double planeOfElevation(ElevationPlane plane) {
  switch (plane) {
    case ElevationPlane::kCoronal: return 0.0;
    case ElevationPlane::kScapular: return radians(35.0);
    case ElevationPlane::kFlexion: return radians(90.0);
  }
  return 0.0;
}

ElevationPlane parseElevationPlane(const std::string& text) {
  if (text == "coronal" || text == "abduction") return ElevationPlane::kCoronal;
  if (text == "scapular") return ElevationPlane::kScapular;
  if (text == "flexion" || text == "sagittal") return ElevationPlane::kFlexion;
  throw MotionError("unknown plane of elevation '" + text + "' (coronal, scapular or flexion)");
}

ShoulderRhythm parseShoulderRhythm(const std::string& text) {
  if (text == "ludewig2009") return ShoulderRhythm::kLudewig2009;
  if (text == "degroot2001") return ShoulderRhythm::kDegroot2001;
  throw MotionError("unknown shoulder rhythm '" + text +
                    "' (ludewig2009: bone-pin means of Ludewig et al. 2009; "
                    "degroot2001: the de Groot & Brand 2001 regression)");
}

std::string rhythmName(ShoulderRhythm rhythm) {
  switch (rhythm) {
    case ShoulderRhythm::kLudewig2009: return "ludewig2009";
    case ShoulderRhythm::kDegroot2001: return "degroot2001";
  }
  throw MotionError("unknown shoulder rhythm");
}

Eigen::VectorXd shoulderWeights(const ShoulderKinematics& sk, const ShoulderWeights& w) {
  const Model& model = sk.model();
  const ShoulderBodies& b = sk.bodies();
  Eigen::VectorXd out = defaultKinematicWeights(model);
  for (int i = 0; i < model.bodyCount(); ++i) out.segment<3>(6 * i).setConstant(w.translation);
  const double inf = std::numeric_limits<double>::infinity();
  // Holding the clavicle holds its long axis (elevation and protraction); its spin about the
  // axis stays free, for a ligament between clavicle and scapula (the conoid) to set it.
  out.segment<3>(6 * b.clavicle + 3) = w.hold_clavicle ? Vec3(inf, inf, w.clavicle.z()) : w.clavicle;
  out.segment<3>(6 * b.scapula + 3) = w.scapula;
  out.segment<3>(6 * b.humerus + 3).setConstant(inf);
  out.segment<3>(6 * b.ulna + 3).setConstant(w.forearm);
  out.segment<3>(6 * b.radius + 3).setConstant(w.forearm);
  return out;
}

std::vector<PointMass> handLoads(const Model& model, const HandLoadOptions& o) {
  if (o.mass_kg == 0.0) return {};
  if (!(o.mass_kg > 0.0) || !std::isfinite(o.mass_kg))
    throw MotionError("hand mass must be a non-negative number of kg, got " + std::to_string(o.mass_kg));
  PointMass m;
  m.mass_kg = o.mass_kg;
  if (o.point_B) {
    m.p_B = *o.point_B;
  } else {
    const auto rs = model.findLandmark("Radius", "RS");
    if (!rs) throw MotionError("model '" + model.name() + "' has no landmark Radius/RS to place the hand load at");
    m.p_B = model.landmarks()[*rs].p_BL_B + Vec3(0.0, -0.07, 0.0);
  }
  return {m};
}

ShoulderWeights abductionWeights(const AbductionOptions& o) {
  if (o.weights) return *o.weights;
  return o.rhythm == ShoulderRhythm::kLudewig2009 ? ShoulderWeights::forBonePins() : ShoulderWeights{};
}

Eigen::VectorXd frameTimes(double duration_s, double rate_hz) {
  if (!(duration_s > 0.0) || !(rate_hz > 0.0) || !std::isfinite(duration_s) || !std::isfinite(rate_hz))
    throw MotionError("duration and rate must be positive (got " + std::to_string(duration_s) + " s, " +
                      std::to_string(rate_hz) + " Hz)");
  const long n = std::lround(duration_s * rate_hz) + 1;
  if (n < 2 || n > 10'000'000) throw MotionError("duration × rate gives " + std::to_string(n) + " frames");
  Eigen::VectorXd t(n);
  for (long k = 0; k < n; ++k) t[k] = static_cast<double>(k) / rate_hz;
  return t;
}

namespace {

/// The pose and exact body rates of a path's prescribed angles at t (both motions).
template <class AnglePath>
PrescribedFrame prescribedFrame(const ShoulderKinematics& sk, const AnglePath& path, double t) {
  AngleVector a, da, dda;
  path.angles(t, a, da, dda);
  PrescribedFrame f;
  f.q = sk.pose(a);
  sk.bodyRates(a, da, dda, f.v, f.vdot);
  return f;
}

ShoulderWeights weightsOf(const AbductionOptions& o) { return abductionWeights(o); }
ShoulderWeights weightsOf(const ShrugOptions& o) { return o.weights; }

/// A path sampled at `rate_hz`, fitted to the constraints, with its hand load and the angles
/// of the delivered poses; the caller writes the description.
template <class AnglePath, class Options>
Motion sampledMotion(const Model& model, const ShoulderKinematics& sk, const AnglePath& path, const Options& o) {
  Motion m;
  m.loads = handLoads(model, o.load);
  computeMotion(
      model, [&path](double t) { return path(t); }, frameTimes(o.duration_s, o.rate_hz),
      shoulderWeights(sk, weightsOf(o)), o.kinematics, m);
  m.angles.resize(kJointAngleCount, m.frames());
  for (int k = 0; k < m.frames(); ++k) m.angles.col(k) = sk.angles(m.q.col(k));
  return m;
}

}  // namespace

// ---------------------------------------------------------------- abduction

AbductionPath::AbductionPath(const ShoulderKinematics& sk, const AbductionOptions& o) : sk_(&sk), o_(o) {
  if (!(o.duration_s > 0.0)) throw MotionError("abduction: the duration must be positive");
  if (!std::isfinite(o.start_deg) || !std::isfinite(o.end_deg) || o.start_deg < 1.0 || o.end_deg < 1.0 ||
      o.start_deg > 179.0 || o.end_deg > 179.0)
    throw MotionError(
        "abduction: humeral elevation must stay within 1° to 179° (the Y-Z-Y angles are singular at 0 "
        "and 180°), got " +
        std::to_string(o.start_deg) + "° to " + std::to_string(o.end_deg) + "°");
  if (!std::isfinite(o.rhythm_scale) || o.rhythm_scale < 0.0)
    throw MotionError("abduction: the rhythm scale must be a non-negative number, got " +
                      std::to_string(o.rhythm_scale));
  const AngleVector& ref = sk.referenceAngles();
  plane_ = o.plane_deg ? radians(*o.plane_deg) : planeOfElevation(o.plane);
  axial_ = ref[kHumerusPlane] + ref[kHumerusAxial] - plane_ + radians(o.humerus_axial_offset_deg);
  elbow_ = o.elbow_deg ? radians(*o.elbow_deg) : ref[kElbowFlexion];
  forearm_ = o.forearm_deg ? radians(*o.forearm_deg) : ref[kForearmRotation];
  hz_ref_ = ref[kHumerusElevation];
  g_rest_ = deGrootBrand2001(0.0, hz_ref_, o.rest);
  if (o.rhythm == ShoulderRhythm::kLudewig2009 || o.humerus_axial == AbductionOptions::HumerusAxial::kBonepin) {
    const IsbKinematics isb(sk);
    R_clavicle_isb_B_ = isb.frameInBody(IsbBone::kClavicle);
    R_scapula_isb_B_ = isb.frameInBody(IsbBone::kScapula);
    R_humerus_isb_B_ = isb.frameInBody(IsbBone::kHumerus);
    ludewig_ref_ = ludewig_.at(plane_, hz_ref_);
  }
}

AngleVector AbductionPath::deGrootGirdle(double elevation) const {
  const GirdleAngles g = deGrootBrand2001(plane_, elevation, o_.rest);
  AngleVector a = AngleVector::Zero();
  const AngleVector& ref = sk_->referenceAngles();
  a.segment<3>(kClavicleProtraction) =
      ref.segment<3>(kClavicleProtraction) + o_.rhythm_scale * (g.clavicle - g_rest_.clavicle);
  a.segment<3>(kScapulaProtraction) =
      ref.segment<3>(kScapulaProtraction) + o_.rhythm_scale * (g.scapula - g_rest_.scapula);
  return a;
}

AngleVector AbductionPath::bonePinGirdle(double elevation) const {
  const IsbGirdleAngles g = ludewig_.at(plane_, elevation);
  const Vec3 sc = ludewig_ref_.sc + o_.rhythm_scale * (g.sc - ludewig_ref_.sc);
  const Vec3 st = ludewig_ref_.st + o_.rhythm_scale * (g.st - ludewig_ref_.st);
  // Body orientations in the thorax (the global frame) from the ISB frames, then the DSEM
  // angles that ShoulderKinematics::pose takes: R_GB = R_GF R_BFᵀ, R_D = P R_GB P_boneᵀ.
  const Mat3& P = isbToDsem();
  const Mat3 R_clavicle = eulerMatrix(EulerSequence::kYXZ, sc) * R_clavicle_isb_B_.transpose();
  const Mat3 R_scapula = eulerMatrix(EulerSequence::kYXZ, st) * R_scapula_isb_B_.transpose();
  AngleVector a = AngleVector::Zero();
  a.segment<3>(kClavicleProtraction) = eulerAngles(EulerSequence::kYZX, P * R_clavicle * P.transpose());
  a.segment<3>(kScapulaProtraction) = eulerAngles(EulerSequence::kYZX, P * R_scapula);
  return a;
}

AngleVector AbductionPath::elevationDependent(double elevation) const {
  AngleVector a = girdleAngles(elevation);
  a[kHumerusPlane] = plane_;
  a[kHumerusElevation] = elevation;
  a[kHumerusAxial] = axial_;
  if (o_.humerus_axial == AbductionOptions::HumerusAxial::kBonepin) {
    // ISB thorax → humerus Y-X-Y (plane, −elevation, axial) → body → DSEM Y-Z-Y.
    const Vec3 ht(plane_, -elevation, ludewig_.humerusAxial(plane_, elevation) + radians(o_.humerus_axial_offset_deg));
    const Mat3& P = isbToDsem();
    const Mat3 R_humerus = eulerMatrix(EulerSequence::kYXY, ht) * R_humerus_isb_B_.transpose();
    a.segment<3>(kHumerusPlane) = eulerAngles(EulerSequence::kYZY, P * R_humerus * P.transpose());
  }
  return a;
}

AngleVector AbductionPath::girdleAngles(double elevation) const {
  return o_.rhythm == ShoulderRhythm::kLudewig2009 ? bonePinGirdle(elevation) : deGrootGirdle(elevation);
}

void AbductionPath::angles(double t, AngleVector& a, AngleVector& da, AngleVector& dda) const {
  const ProfileValue s = minimumJerk(t / o_.duration_s);
  const double range = radians(o_.end_deg - o_.start_deg);
  const double hz = radians(o_.start_deg) + range * s.value;
  const double dhz = range * s.rate / o_.duration_s;
  const double ddhz = range * s.acceleration / (o_.duration_s * o_.duration_s);

  a = sk_->referenceAngles();
  a.head<9>() = elevationDependent(hz).head<9>();
  a[kElbowFlexion] = elbow_;
  a[kForearmRotation] = forearm_;

  // Rates by the chain rule: G' Ḣz and G'' Ḣz² + G' Ḧz, with G' and G'' the derivatives in Hz
  // of the angles that change with it. The regression with the reference humerus is linear (G'
  // its slopes, G'' = 0); the bone-pin girdle and humerus are smooth but nonlinear (the Euler
  // conversions), so G' and G'' are taken by fourth-order central differences (h = 1 mrad:
  // truncation ~h⁴, rounding ~1e-10).
  Eigen::Matrix<double, 9, 1> d1 = Eigen::Matrix<double, 9, 1>::Zero(), d2 = d1;
  if (o_.rhythm == ShoulderRhythm::kDegroot2001 && o_.humerus_axial == AbductionOptions::HumerusAxial::kReference) {
    const RhythmSlopes k = deGrootBrand2001Slopes();
    d1.segment<3>(kClavicleProtraction) = o_.rhythm_scale * k.clavicle_d_elevation;
    d1.segment<3>(kScapulaProtraction) = o_.rhythm_scale * k.scapula_d_elevation;
    d1[kHumerusElevation] = 1.0;
  } else {
    constexpr double h = 1e-3;
    const auto g = [this](double e) -> Eigen::Matrix<double, 9, 1> { return elevationDependent(e).head<9>(); };
    const auto gm2 = g(hz - 2 * h), gm1 = g(hz - h), g0 = g(hz), gp1 = g(hz + h), gp2 = g(hz + 2 * h);
    d1 = (gm2 - 8.0 * gm1 + 8.0 * gp1 - gp2) / (12.0 * h);
    d2 = (-gm2 + 16.0 * gm1 - 30.0 * g0 + 16.0 * gp1 - gp2) / (12.0 * h * h);
  }
  da = AngleVector::Zero();
  dda = AngleVector::Zero();
  da.head<9>() = d1 * dhz;
  dda.head<9>() = d2 * dhz * dhz + d1 * ddhz;
}

PrescribedFrame AbductionPath::operator()(double t) const { return prescribedFrame(*sk_, *this, t); }

Motion generateAbduction(const Model& model, const AbductionOptions& o) {
  const ShoulderKinematics sk(model);
  const AbductionPath path(sk, o);
  Motion m = sampledMotion(model, sk, path, o);
  std::ostringstream d;
  d << "girdle motion abduction: humeral elevation " << o.start_deg << " to " << o.end_deg << " deg (minimum jerk) in "
    << o.duration_s << " s at " << o.rate_hz << " Hz, plane of elevation " << degrees(planeOfElevation(o.plane))
    << " deg";
  if (o.plane_deg) d << " (given " << *o.plane_deg << " deg)";
  if (o.rhythm == ShoulderRhythm::kLudewig2009)
    d << ", clavicle and scapula by the bone-pin means of Ludewig et al. 2009 (ISB angles)";
  else
    d << ", clavicle and scapula by de Groot & Brand 2001 relative to the reference pose";
  if (o.rhythm_scale != 1.0) d << " (girdle change x " << o.rhythm_scale << ")";
  if (o.load.mass_kg > 0) d << ", hand mass " << o.load.mass_kg << " kg";
  m.description = d.str();
  return m;
}

// ---------------------------------------------------------------- shrug

ShrugPath::ShrugPath(const ShoulderKinematics& sk, const ShrugOptions& o) : sk_(&sk), o_(o) {
  if (!(o.duration_s > 0.0)) throw MotionError("shrug: the duration must be positive");
  if (!(o.rise_fraction > 0.0 && o.rise_fraction <= 0.5))
    throw MotionError("shrug: rise_fraction must be in (0, 0.5], got " + std::to_string(o.rise_fraction));
  base_ = sk.referenceAngles();
  if (o.arm_elevation_deg) {
    if (!(*o.arm_elevation_deg >= 1.0 && *o.arm_elevation_deg <= 179.0))
      throw MotionError("shrug: arm elevation must be within 1° to 179°");
    const double axial = base_[kHumerusPlane] + base_[kHumerusAxial];
    base_[kHumerusPlane] = 0.0;
    base_[kHumerusElevation] = radians(*o.arm_elevation_deg);
    base_[kHumerusAxial] = axial;
  }
  if (o.elbow_deg) base_[kElbowFlexion] = radians(*o.elbow_deg);
  if (o.forearm_deg) base_[kForearmRotation] = radians(*o.forearm_deg);
  rise_s_ = o.rise_fraction * o.duration_s;
}

void ShrugPath::angles(double t, AngleVector& a, AngleVector& da, AngleVector& dda) const {
  SmoothProfile p(0.0);
  p.rampTo(radians(o_.elevation_deg), rise_s_).hold(o_.duration_s - 2.0 * rise_s_).rampTo(0.0, rise_s_);
  const ProfileValue e = p.at(t);
  a = base_;
  a[kClavicleElevation] += e.value;
  da = AngleVector::Zero();
  dda = AngleVector::Zero();
  da[kClavicleElevation] = e.rate;
  dda[kClavicleElevation] = e.acceleration;
}

PrescribedFrame ShrugPath::operator()(double t) const { return prescribedFrame(*sk_, *this, t); }

Motion generateShrug(const Model& model, const ShrugOptions& o) {
  const ShoulderKinematics sk(model);
  const ShrugPath path(sk, o);
  Motion m = sampledMotion(model, sk, path, o);
  std::ostringstream d;
  d << "girdle motion shrug: clavicle elevation +" << o.elevation_deg << " deg and back (minimum jerk ramps of "
    << o.rise_fraction * o.duration_s << " s) in " << o.duration_s << " s at " << o.rate_hz << " Hz, arm still";
  if (o.load.mass_kg > 0) d << ", hand mass " << o.load.mass_kg << " kg";
  m.description = d.str();
  return m;
}

}  // namespace girdle::motion
