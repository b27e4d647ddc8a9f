#include "variants/impingement.hpp"

#include <fcl/fcl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "io/csv.hpp"
#include "io/output_file.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"

namespace girdle::variants {

namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

struct LocalSolid {
  Geometry geometry;
  int body = 0;
  Vec3 centre_B;  // the solid's centre in its body frame
  Mat3 R_B;       // its z axis in the body frame
};

/// A rotation whose z column is `z` (unit).
Mat3 frameWithZ(const Vec3& z) {
  const Vec3 zz = z.normalized();
  const Vec3 t = std::abs(zz.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 x = (t - t.dot(zz) * zz).normalized();
  Mat3 R;
  R.col(0) = x;
  R.col(1) = zz.cross(x);
  R.col(2) = zz;
  return R;
}

LocalSolid cylinderBetween(int body, const Vec3& a, const Vec3& b, double radius) {
  return {std::make_shared<fcl::Cylinderd>(radius, (b - a).norm()), body, 0.5 * (a + b), frameWithZ(b - a)};
}

LocalSolid capsuleBetween(int body, const Vec3& a, const Vec3& b, double radius) {
  return {std::make_shared<fcl::Capsuled>(radius, (b - a).norm()), body, 0.5 * (a + b), frameWithZ(b - a)};
}

fcl::Transform3d globalPose(const LocalSolid& s, const std::vector<BodyFrame>& frames) {
  const BodyFrame& f = frames[s.body];
  const Mat3 R = f.R_GB / f.p_GB.squaredNorm();
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = R * s.R_B;
  t.translation() = f.r_GB_G + R * s.centre_B;
  return t;
}

double distance(const LocalSolid& a, const LocalSolid& b, const std::vector<BodyFrame>& frames) {
  fcl::CollisionObjectd oa(a.geometry, globalPose(a, frames)), ob(b.geometry, globalPose(b, frames));
  fcl::DistanceRequestd req;
  fcl::DistanceResultd res;
  fcl::distance(&oa, &ob, req, res);
  return std::max(0.0, res.min_distance);
}

}  // namespace

const std::vector<std::string>& ImpingementSeries::pairNames() {
  static const std::vector<std::string> n = {"cup_neck", "cup_pillar", "stem_neck", "stem_pillar"};
  return n;
}

ImpingementSeries reverseImpingement(const MusculoskeletalModel& model, const ReverseJoint& j,
                                     const motion::Motion& mot) {
  const Model& skel = model.skeleton();
  const auto hum = skel.findBody("Humerus"), scap = skel.findBody("Scapula");
  const auto ai = skel.findLandmark("Scapula", "AI");
  if (!hum || !scap || !ai)
    throw std::runtime_error("impingement: the model needs bodies Humerus, Scapula and landmark Scapula/AI");
  const double mm = 1e-3;
  const double R = j.spec.cup_radius_mm * mm, d = j.spec.cup_depth_mm * mm, wall = 3.0 * mm;
  const Vec3 c = j.centre_humerus_B, a = j.cup_axis_humerus_B.normalized();
  const double rim = R * std::sin(j.half_angle_rad);
  const LocalSolid cup = cylinderBetween(*hum, c - (R - d) * a, c - (R + wall) * a, rim + wall);
  const LocalSolid stem = cylinderBetween(*hum, c - (R + wall) * a, c - (R + wall + 15.0 * mm) * a, 8.0 * mm);
  const Vec3 g = j.glenoid_centre_scapula_B, x = Vec3::UnitX(), y = Vec3::UnitY();
  const LocalSolid neck = cylinderBetween(*scap, g - 2.0 * mm * x, g - 17.0 * mm * x, 12.0 * mm);
  const Vec3 p0 = g - 17.0 * mm * y - 3.0 * mm * x;
  const Vec3 toward_ai = (skel.landmarks()[*ai].p_BL_B - p0).normalized();
  const LocalSolid pillar = capsuleBetween(*scap, p0, p0 + 35.0 * mm * toward_ai, 7.0 * mm);

  ImpingementSeries s;
  const int n = mot.frames();
  s.time = mot.time;
  s.elevation_deg = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  if (mot.angles.cols() == n && mot.angles.rows() > motion::kHumerusElevation)
    s.elevation_deg = mot.angles.row(motion::kHumerusElevation).transpose() * 180.0 / std::numbers::pi;
  s.distance_m.resize(4, n);
  s.min_distance_m.resize(n);
  Workspace ws(skel);
  for (int k = 0; k < n; ++k) {
    setPositions(skel, ws, mot.q.col(k));
    s.distance_m.col(k) << distance(cup, neck, ws.frames), distance(cup, pillar, ws.frames),
        distance(stem, neck, ws.frames), distance(stem, pillar, ws.frames);
    s.min_distance_m[k] = s.distance_m.col(k).minCoeff();
    if (s.min_distance_m[k] <= 0.0) s.contact_frames.push_back(k);
  }
  return s;
}

void writeImpingement(const ImpingementSeries& s, const std::filesystem::path& csv) {
  CsvWriter f(significantDigits(8));
  f.field("time").field("elevation_deg");
  for (const std::string& p : ImpingementSeries::pairNames()) f.field(p + "_mm");
  f.field("min_mm").field("impinged").endRecord();
  for (Eigen::Index k = 0; k < s.time.size(); ++k) {
    f.field(s.time[k]).field(s.elevation_deg[k]);
    for (int p = 0; p < 4; ++p) f.field(1e3 * s.distance_m(p, k));
    f.field(1e3 * s.min_distance_m[k]).field(s.min_distance_m[k] <= 0.0 ? "1" : "0").endRecord();
  }
  writeFileAtomically(csv, f.text());
}

nlohmann::json impingementSummary(const ImpingementSeries& s) {
  nlohmann::json j;
  j["file"] = "impingement.csv";
  Eigen::Index k = 0;
  const double m = s.min_distance_m.size() ? s.min_distance_m.minCoeff(&k) : 0.0;
  j["min_distance_mm"] = 1e3 * m;
  j["min_distance_time_s"] = s.time.size() ? s.time[k] : 0.0;
  j["impinged_frames"] = s.contact_frames.size();
  std::vector<double> times;
  for (int f : s.contact_frames) times.push_back(s.time[f]);
  j["impinged_times_s"] = times;
  return j;
}

}  // namespace girdle::variants
