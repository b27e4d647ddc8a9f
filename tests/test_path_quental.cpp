// Obstacle-set paths on the built-in Quental 2012 skeleton: a few of Table 5's segments
// (one per obstacle type, numbers from reference/quental2012/muscle_paths.csv, typo fixes
// as the README suggests), evaluated at the reference pose and along an arm abduction about
// the glenohumeral centre: finite, at least the straight-line length, derivative equal to
// central differences, continuous except at reported status changes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "io/builtin_models.hpp"
#include "multibody/assembly.hpp"
#include "test_path_support.hpp"

using namespace girdle;

namespace {

constexpr double kPi = 3.14159265358979323846;

Mat3 axes(const Vec3& x, const Vec3& y, const Vec3& z) { return obstacleFrameFromAxes(x, y, z); }

struct Quental {
  Model model = loadModel("quental2012");
  int thorax = *model.findBody("Thorax"), scapula = *model.findBody("Scapula"), humerus = *model.findBody("Humerus"),
      ulna = *model.findBody("Ulna"), radius = *model.findBody("Radius");
  std::vector<PathDefinition> paths;

  Quental() {
    PathDefinition bicl;
    bicl.name = "BICl";
    bicl.elements = {FixedPoint{scapula, Vec3(0.044350, 0.007356, -0.005102)},
                     SphereObstacle{humerus, Vec3(-0.005207, 0.137592, 0.007898), 0.04850},
                     FixedPoint{humerus, Vec3(0.018847, 0.136860, 0.0130018)},
                     CylinderObstacle{humerus, Vec3(-0.031815, -0.137995, 0.028451),
                                      axes(Vec3(0.098752, 0.857697, 0.504583), Vec3(0.944683, 0.078567, -0.318433),
                                           Vec3(-0.312763, 0.508117, -0.802494)),
                                      0.1029},
                     FixedPoint{radius, Vec3(0.011267, 0.062358, -0.006852)}};
    PathDefinition dlta;
    dlta.name = "DLTa";
    dlta.elements = {FixedPoint{scapula, Vec3(0.075220, 0.018783, 0.019865)},
                     StubObstacle{scapula, Vec3(0.049576, -0.017267, -0.004009),
                                  axes(Vec3(0.796470, 0.025343, 0.604146), Vec3(-0.045315, -0.993811, 0.101428),
                                       Vec3(0.602976, -0.108163, -0.790392)),
                                  0.09256},
                     FixedPoint{humerus, Vec3(-0.006168, 0.036697, 0.034270)},
                     FixedPoint{humerus, Vec3(-0.001924, 0.009165, 0.024335)}};
    PathDefinition tmn;
    tmn.name = "TMN";
    tmn.elements = {FixedPoint{scapula, Vec3(-0.010403, -0.045772, 0.018824)},
                    FixedPoint{scapula, Vec3(0.005450, -0.034259, 0.031051)},
                    StubObstacle{humerus, Vec3(-0.004471, 0.141199, 0.010807),
                                 axes(Vec3(-0.812242, -0.073322, -0.578693), Vec3(-0.552557, -0.221224, 0.803583),
                                      Vec3(-0.186940, 0.972463, 0.139172)),
                                 0.04417},
                    FixedPoint{humerus, Vec3(-0.008878, 0.114531, 0.027503)}};
    PathDefinition trclg;
    trclg.name = "TRClg";
    DoubleCylinderObstacle dc;
    dc.first = CylinderObstacle{humerus, Vec3(0.071248, 0.005701, 0.027168),
                                axes(Vec3(0.982548, 0.152910, -0.105917), Vec3(-0.185258, 0.855620, -0.483315),
                                     Vec3(0.016721, 0.494502, 0.869015)),
                                0.24438};
    const Vec3 x2(-0.597712, 0.801133, 0.030436), y2(-0.790585, -0.595295, 0.143522);
    dc.second = CylinderObstacle{humerus, Vec3(-0.002512, -0.154233, 0.010295), axes(x2, y2, x2.cross(y2)), 0.058};
    trclg.elements = {FixedPoint{scapula, Vec3(0.022362, -0.030890, 0.012474)}, dc,
                      FixedPoint{ulna, Vec3(-0.027590, 0.120980, -0.003652)}};
    PathDefinition ltdt;
    ltdt.name = "LTDt";
    DoubleCylinderObstacle lc;
    lc.first = CylinderObstacle{thorax, Vec3(-0.099280, -0.152060, 0.056670),
                                axes(Vec3(-0.982399, 0.041482, 0.182131), Vec3(0.184377, 0.371728, 0.909848),
                                     Vec3(-0.029961, 0.927415, -0.372833)),
                                0.14888};
    lc.second = CylinderObstacle{scapula, Vec3(0.036207, -0.020636, 0.001606),
                                 axes(Vec3(0.586376, -0.479356, 0.652979), Vec3(0.316893, -0.606115, -0.729522),
                                      Vec3(0.745481, 0.634700, -0.203506)),
                                 -0.04182};
    ltdt.elements = {FixedPoint{thorax, Vec3(-0.165150, -0.187070, 0.001540)}, lc,
                     FixedPoint{humerus, Vec3(0.003710, 0.064121, 0.006400)}};
    PathDefinition sras;
    sras.name = "SRAs";
    sras.elements = {FixedPoint{thorax, Vec3(-0.056610, 0.013200, 0.085980)},
                     CylinderObstacle{thorax, Vec3(-0.084900, 0.018000, 0.045370),
                                      axes(Vec3(0.134578, 0.737302, 0.662023), Vec3(0.975759, -0.214962, 0.041050),
                                           Vec3(0.172576, 0.640451, -0.748358)),
                                      -0.07888},
                     FixedPoint{scapula, Vec3(-0.051469, 0.039337, -0.007516)}};
    paths = {bicl, dlta, tmn, trclg, ltdt, sras};
    for (const PathDefinition& p : paths) validatePath(p, model.bodyCount());
  }
};

double straightLength(const PathState& s) {
  double l = 0.0;
  const PathPoint* prev = nullptr;
  for (const PathPoint& p : s.points) {
    if (p.kind != PathPointKind::kFixed) continue;
    if (prev) l += (p.p_GP_G - prev->p_GP_G).norm();
    prev = &p;
  }
  return l;
}

std::string describe(const PathState& s) {
  std::string r;
  for (const ObstacleState& o : s.obstacles) {
    r += " " + std::string(toString(o.part_status[0]));
    if (o.kind == ObstacleKind::kDoubleCylinder) r += "+" + std::string(toString(o.part_status[1]));
    if (o.kind == ObstacleKind::kStub) r += ":" + std::string(toString(o.stub_contact));
  }
  return r;
}

TEST(PathQuental, ReferencePoseLengthsAndDerivatives) {
  Quental q;
  Workspace ws(q.model);
  setPositions(q.model, ws, q.model.referencePositions());
  std::mt19937 rng(99);
  for (const PathDefinition& p : q.paths) {
    const PathState s = evaluatePath(p, ws);
    ASSERT_TRUE(std::isfinite(s.length)) << p.name;
    EXPECT_GE(s.length, straightLength(s) - 1e-12) << p.name;
    EXPECT_NE(s.worstStatus(), ObstacleStatus::kNoSolution) << p.name;
    double worst = 0.0;
    int compared = 0;
    for (int k = 0; k < 20; ++k) {
      const Eigen::VectorXd dv = test::randomDirection(rng, q.model.bodyCount());
      const test::FdResult r = test::lengthDerivativeCheck(p, ws.frames, dv);
      if (!r.comparable) continue;
      ++compared;
      worst = std::max(worst, std::abs(r.analytic - r.numeric));
    }
    std::printf("%-6s L = %.6f m (straight %.6f m), obstacles:%s; FD max error %.1e over %d directions\n",
                p.name.c_str(), s.length, straightLength(s), describe(s).c_str(), worst, compared);
    EXPECT_GT(compared, 10) << p.name;
    EXPECT_LT(worst, 1e-7) << p.name;
  }
}

// Abduction of the arm (humerus, ulna, radius together) about the thorax z axis (anterior–
// posterior ISB axis is x; abduction in the coronal plane turns about x) through GH.
TEST(PathQuental, AbductionSweepIsContinuousExceptAtReportedChanges) {
  Quental q;
  Workspace ws(q.model);
  setPositions(q.model, ws, q.model.referencePositions());
  const std::vector<BodyFrame> start = ws.frames;
  const Vec3 gh = start[q.humerus].pointToGlobal(q.model.landmarks()[*q.model.findLandmark("Humerus", "GH")].p_BL_B);
  const Vec3 axis = Vec3::UnitX();  // abduction raises the arm laterally (towards +y from −y)
  const std::vector<int> arm{q.humerus, q.ulna, q.radius};
  const double step = 0.1 * kPi / 180.0;
  const int n = q.model.bodyCount();
  for (const PathDefinition& p : q.paths) {
    std::vector<double> L, rate;
    std::vector<std::string> regime;
    for (int i = 0; i <= 900; ++i) {   // 0° to 90°
      const double theta = -i * step;  // about +x, negative turns −y towards +z (lateral)
      std::vector<BodyFrame> f = start;
      Eigen::VectorXd v = Eigen::VectorXd::Zero(6 * n);
      const Mat3 Rk = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
      for (int b : arm) {
        f[b] = BodyFrame::fromPose(gh + Rk * (start[b].r_GB_G - gh), eulerParametersFromMatrix(Rk * start[b].R_GB));
        v.segment<3>(6 * b) = -axis.cross(f[b].r_GB_G - gh);
        v.segment<3>(6 * b + 3) = -(f[b].R_GB.transpose() * axis);
      }
      const PathState s = evaluatePath(p, f);
      L.push_back(s.length);
      rate.push_back(lengthGradient(s, n).dot(v));
      regime.push_back(describe(s));
    }
    double worst = 0.0;
    int changes = 0, reported = 0;
    for (std::size_t i = 0; i + 1 < L.size(); ++i) {
      const double trap = L[i + 1] - L[i] - 0.5 * (rate[i] + rate[i + 1]) * step;
      if (regime[i] != regime[i + 1]) {
        ++changes;
        const bool irregular = regime[i].find("wrong_side") != std::string::npos ||
                               regime[i + 1].find("wrong_side") != std::string::npos ||
                               regime[i].find("no_solution") != std::string::npos ||
                               regime[i + 1].find("no_solution") != std::string::npos;
        if (irregular) {
          ++reported;
          continue;
        }
      }
      worst = std::max(worst, std::abs(trap));
    }
    std::printf(
        "%-6s abduction 0–90°: L %.4f → %.4f m, %d regime changes (%d to/from wrong_side), "
        "max trapezoid error %.1e m; start%s, end%s\n",
        p.name.c_str(), L.front(), L.back(), changes, reported, worst, regime.front().c_str(), regime.back().c_str());
    EXPECT_LT(worst, 1e-6) << p.name;
  }
}

}  // namespace

namespace {

// All 37 segments of the model file (models/quental2012.yaml) along the same abduction:
// no failed solve, derivatives equal to central differences at the reference pose, and no
// jump in any length except at a reported status change.
TEST(PathQuental, AllModelSegmentsAlongAbduction) {
  const MusculoskeletalModel mm = loadMusculoskeletalModel("quental2012");
  const Model& model = mm.skeleton();
  Workspace ws(model);
  setPositions(model, ws, model.referencePositions());
  const std::vector<BodyFrame> start = ws.frames;
  const int n = model.bodyCount();
  std::mt19937 rng(5);
  double worst_fd = 0.0;
  int compared = 0;
  for (const MuscleSegment& m : mm.segments()) {
    for (int k = 0; k < 5; ++k) {
      const test::FdResult r = test::lengthDerivativeCheck(m.path, start, test::randomDirection(rng, n));
      if (!r.comparable) continue;
      ++compared;
      worst_fd = std::max(worst_fd, std::abs(r.analytic - r.numeric));
    }
  }
  EXPECT_LT(worst_fd, 1e-7);
  const int humerus = *model.findBody("Humerus");
  const Vec3 gh = start[humerus].pointToGlobal(model.landmarks()[*model.findLandmark("Humerus", "GH")].p_BL_B);
  const std::vector<int> arm{humerus, *model.findBody("Ulna"), *model.findBody("Radius")};
  const double step = 0.1 * kPi / 180.0;
  std::vector<std::vector<PathState>> states;
  std::vector<Eigen::VectorXd> rates;
  for (int i = 0; i <= 900; ++i) {
    std::vector<BodyFrame> f = start;
    Eigen::VectorXd v = Eigen::VectorXd::Zero(6 * n);
    const Mat3 Rk = Eigen::AngleAxisd(-i * step, Vec3::UnitX()).toRotationMatrix();
    for (int b : arm) {
      f[b] = BodyFrame::fromPose(gh + Rk * (start[b].r_GB_G - gh), eulerParametersFromMatrix(Rk * start[b].R_GB));
      v.segment<3>(6 * b) = -Vec3::UnitX().cross(f[b].r_GB_G - gh);
      v.segment<3>(6 * b + 3) = -(f[b].R_GB.transpose() * Vec3::UnitX());
    }
    std::vector<PathState> s;
    evaluateMusclePaths(mm, f, s);
    Eigen::VectorXd r(mm.segmentCount());
    for (int k = 0; k < mm.segmentCount(); ++k) r[k] = lengthGradient(s[k], n).dot(v);
    states.push_back(std::move(s));
    rates.push_back(r);
  }
  int unreported = 0, reported = 0, no_solution = 0;
  double worst = 0.0;
  for (int k = 0; k < mm.segmentCount(); ++k) {
    for (std::size_t i = 0; i + 1 < states.size(); ++i) {
      const PathState& a = states[i][k];
      const PathState& b = states[i + 1][k];
      no_solution += a.worstStatus() == ObstacleStatus::kNoSolution;
      const double trap = b.length - a.length - 0.5 * (rates[i][k] + rates[i + 1][k]) * step;
      const bool irregular = severity(a.worstStatus()) >= 3 || severity(b.worstStatus()) >= 3;
      if (describe(a) != describe(b) && irregular) {
        reported += std::abs(trap) > 1e-6;
        continue;
      }
      worst = std::max(worst, std::abs(trap));
      if (std::abs(trap) > 1e-6) {
        ++unreported;
        ADD_FAILURE() << mm.segment(k).name << " jumps at " << 0.1 * i << "°: " << describe(a) << " →" << describe(b)
                      << ", trapezoid error " << trap;
      }
    }
  }
  std::printf(
      "37 segments, abduction 0–90° in 0.1° steps: FD max error at the reference pose %.1e (%d directions); "
      "max trapezoid error %.1e m; %d reported jumps, %d unreported, %d no_solution samples\n",
      worst_fd, compared, worst, reported, unreported, no_solution);
  EXPECT_EQ(unreported, 0);
  EXPECT_EQ(no_solution, 0);
}

}  // namespace
