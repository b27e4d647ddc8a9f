// The 37 muscle segments of the Quental et al. (2012) model (models/quental2012.yaml, Table 5):
// the model loads with its counts and the typo decisions of models/quental2012/README.md §6;
// at the reference pose every path is plausible, regular and clear of its own obstacles; over
// the default abduction (motion/abduction.hpp, 13° → 109°) every l̃ stays in the model's working
// range 0.65–1.1, and a segment whose l̃ is not 1 at the reference pose (parameter rule 3) has
// its tendon shifted so that one end of that range is met exactly; the generalised force of a unit tension agrees with
// central differences of the length on the constraint manifold; and the lengths are continuous along the motion.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "geometry/path_collision.hpp"
#include "geometry/path_evaluation.hpp"
#include "io/builtin_models.hpp"
#include "io/model_reader.hpp"
#include "motion/abduction.hpp"
#include "motion/elbow_range.hpp"
#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "muscles/muscle_state.hpp"
#include "muscles/musculoskeletal_model.hpp"
#include "test_support.hpp"

namespace girdle {
namespace {

const std::string kQuentalPath = std::string(GIRDLE_SOURCE_DIR) + "/models/quental2012.yaml";

const MusculoskeletalModel& quental() {
  static const MusculoskeletalModel model = readMusculoskeletalModelFile(kQuentalPath);
  return model;
}

/// The default abduction (motion/abduction.hpp defaults: coronal, 13° → 109°, 7 s, 20 Hz).
const motion::Motion& abduction() {
  static const motion::Motion m = motion::generateAbduction(quental().skeleton(), motion::AbductionOptions{});
  return m;
}

std::vector<BodyFrame> framesAt(const Model& model, const Eigen::VectorXd& q) {
  Workspace ws(model);
  setPositions(model, ws, q);
  return ws.frames;
}

BodyFrame frameOf(const std::vector<BodyFrame>& frames, int body) {
  return body == kGround ? BodyFrame{} : frames[static_cast<std::size_t>(body)];
}

// ---- geometry helpers: how far a global point is outside an obstacle ------------------------

double outsideCylinder(const CylinderObstacle& c, const std::vector<BodyFrame>& frames, const Vec3& p_G) {
  const BodyFrame f = frameOf(frames, c.body);
  const Mat3 R_GO = f.R_GB * c.R_BO;
  const Vec3 p_O = R_GO.transpose() * (p_G - f.pointToGlobal(c.p_BO_B));
  return std::hypot(p_O.x(), p_O.y()) - 0.5 * std::abs(c.diameter);
}

/// Signed distance (m) of p_G from the obstacle's surface, positive outside; +inf for a point.
double outside(const PathElement& e, const std::vector<BodyFrame>& frames, const Vec3& p_G) {
  if (const auto* s = std::get_if<SphereObstacle>(&e)) {
    const BodyFrame f = frameOf(frames, s->body);
    return (p_G - f.pointToGlobal(s->p_BO_B)).norm() - 0.5 * std::abs(s->diameter);
  }
  if (const auto* c = std::get_if<CylinderObstacle>(&e)) return outsideCylinder(*c, frames, p_G);
  if (const auto* d = std::get_if<DoubleCylinderObstacle>(&e))
    return std::min(outsideCylinder(d->first, frames, p_G), outsideCylinder(d->second, frames, p_G));
  if (const auto* s = std::get_if<StubObstacle>(&e)) {
    const BodyFrame f = frameOf(frames, s->body);
    const Mat3 R_GO = f.R_GB * s->R_BO;
    const Vec3 p_O = R_GO.transpose() * (p_G - f.pointToGlobal(s->p_BO_B));
    const double r = 0.5 * std::abs(s->diameter);
    return p_O.z() <= 0.0 ? std::hypot(p_O.x(), p_O.y()) - r : p_O.norm() - r;
  }
  return std::numeric_limits<double>::infinity();
}

bool onSurface(const PathPoint& a, const PathPoint& b) {
  return (a.kind == PathPointKind::kContactFirst || a.kind == PathPointKind::kSeam) &&
         (b.kind == PathPointKind::kSeam || b.kind == PathPointKind::kContactLast) && a.element == b.element &&
         a.part == b.part;
}

/// How deep the straight pieces of a path enter obstacles (m; negative = inside), sampled at 64
/// interior points per piece. `own`: the obstacles that act on the piece (the one between its
/// two bounding fixed points: the obstacle-set method guarantees it is clear of them);
/// `other`: every other obstacle of the same path.
struct Clearance {
  double own = std::numeric_limits<double>::infinity();
  double other = std::numeric_limits<double>::infinity();
  std::string own_where, other_where;
};

Clearance clearance(const PathDefinition& path, const PathState& s, const std::vector<BodyFrame>& frames) {
  Clearance c;
  for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
    const PathPoint& a = s.points[i];
    const PathPoint& b = s.points[i + 1];
    if (onSurface(a, b)) continue;
    // The fixed points that bound the piece's span: an obstacle always sits between two.
    const int lower = a.kind == PathPointKind::kFixed ? a.element : a.element - 1;
    const int upper = b.kind == PathPointKind::kFixed ? b.element : b.element + 1;
    for (int j = 0; j < 64; ++j) {
      const double t = (j + 0.5) / 64.0;
      const Vec3 p = (1.0 - t) * a.p_GP_G + t * b.p_GP_G;
      for (int k = 0; k < static_cast<int>(path.elements.size()); ++k) {
        if (std::holds_alternative<FixedPoint>(path.elements[static_cast<std::size_t>(k)])) continue;
        const double d = outside(path.elements[static_cast<std::size_t>(k)], frames, p);
        const bool own = k > lower && k < upper;
        double& worst = own ? c.own : c.other;
        if (d < worst) {
          worst = d;
          (own ? c.own_where : c.other_where) = "piece " + std::to_string(i) + " (points " + std::to_string(i) + "-" +
                                                std::to_string(i + 1) + ") vs element " + std::to_string(k + 1);
        }
      }
    }
  }
  return c;
}

/// Straight pieces that cross another obstacle of their path, as the paper's data have them:
/// DLTs's origin (scapular spine) lies 14.3 mm inside the radius of the DLTs stub (57.2 mm
/// from its axis, radius 71.4 mm; 68.4 mm from its centre, so inside the cap's sphere too,
/// whichever way the stub runs). The stub acts on via 2 → via 4 only, so the obstacle-set path
/// is not changed by it (models/quental2012/README.md §6). Any other crossing is a failure.
void expectClear(const MuscleSegment& s, const Clearance& c, const std::string& where) {
  EXPECT_GE(c.own, -1e-9) << s.name << " " << where << ": " << c.own_where;
  if (s.name == "DLTs") {
    EXPECT_NEAR(c.other, -0.01427, 1e-4) << where << ": " << c.other_where;
    EXPECT_EQ(c.other_where.rfind("piece 0 ", 0), 0u) << c.other_where;
  } else {
    EXPECT_GE(c.other, -1e-9) << s.name << " " << where << ": " << c.other_where;
  }
}

// ---- 1. the model ------------------------------------------------------------------------------

TEST(QuentalMuscles, LoadsWith37SegmentsOf21Muscles) {
  const MusculoskeletalModel& mm = quental();
  EXPECT_EQ(mm.segmentCount(), 37);
  EXPECT_EQ(mm.muscleCount(), 21);
  EXPECT_EQ(mm.skeleton().bodyCount(), 7);
  EXPECT_EQ(mm.segment(0).name, "SBCL");
  EXPECT_EQ(mm.segment(36).name, "PRNT");
  const std::vector<std::pair<std::string, int>> groups = {
      {"serratus_anterior", 3}, {"trapezius", 4}, {"rhomboids", 3}, {"pectoralis_major", 3}, {"latissimus_dorsi", 3},
      {"deltoid", 3},           {"triceps", 3},   {"biceps", 2},    {"subclavius", 1},       {"teres_minor", 1}};
  for (const auto& [muscle, count] : groups) {
    const auto m = mm.findMuscle(muscle);
    ASSERT_TRUE(m.has_value()) << muscle;
    EXPECT_EQ(static_cast<int>(mm.segmentsOfMuscle(*m).size()), count) << muscle;
  }
  // The built-in copy is the same model; the skeleton reader still returns the skeleton.
  EXPECT_EQ(loadMusculoskeletalModel("quental2012").segmentCount(), 37);
  EXPECT_EQ(readModelFile(kQuentalPath).bodyCount(), 7);
}

TEST(QuentalMuscles, TypoDecisionsAreInTheModel) {
  const MusculoskeletalModel& mm = quental();
  const Model& model = mm.skeleton();
  const auto element = [&](const std::string& segment, int k) -> const PathElement& {
    return mm.segment(*mm.findSegment(segment)).path.elements.at(static_cast<std::size_t>(k - 1));
  };
  // #5: the INFR stub in the humerus frame, its centre 5.5 mm from the humeral head.
  const auto& infr = std::get<StubObstacle>(element("INFR", 3));
  EXPECT_EQ(infr.body, *model.findBody("Humerus"));
  const Vec3 head = model.landmarks()[static_cast<std::size_t>(*model.findLandmark("Humerus", "GH"))].p_BL_B;
  EXPECT_NEAR((infr.p_BO_B - head).norm(), 0.0055, 0.0002);
  // #1: LTDt's thorax cylinder keeps its printed axis z (a rotation after the sign fix).
  const auto& ltdt = std::get<DoubleCylinderObstacle>(element("LTDt", 2));
  EXPECT_LT((ltdt.first.R_BO.col(2) - Vec3(-0.029961, 0.927415, -0.372833)).norm(), 2e-6);
  EXPECT_NEAR(ltdt.first.R_BO(0, 0), -0.982399, 2e-6);
  EXPECT_NEAR(ltdt.first.R_BO.determinant(), 1.0, 1e-12);
  // #6: TRClg's humerus cylinder gets z = x × y.
  const auto& trclg = std::get<DoubleCylinderObstacle>(element("TRClg", 2));
  EXPECT_LT((trclg.second.R_BO.col(2) - Vec3(0.133099, 0.061723, 0.989179)).norm(), 2e-6);
  // #2, #3, #4: the printed axis z is kept.
  EXPECT_LT(
      (std::get<DoubleCylinderObstacle>(element("BICs", 2)).first.R_BO.col(2) - Vec3(-0.729622, -0.071844, -0.680066))
          .norm(),
      2e-6);
  EXPECT_LT((std::get<StubObstacle>(element("TMN", 3)).R_BO.col(2) - Vec3(-0.186940, 0.972463, 0.139172)).norm(), 2e-6);
  EXPECT_LT((std::get<DoubleCylinderObstacle>(element("LTDl", 2)).second.R_BO.col(2) -
             Vec3(0.037389, 0.978266, -0.203856).normalized())
                .norm(),
            2e-6);
  // #11: RMN and RMJt2 keep their printed diameters in the paper's configuration; the default
  // model narrows both thorax cylinders to clear the bone-pin scapula (README §5.3), RMJt2's more.
  const MusculoskeletalModel paper = loadMusculoskeletalModel("quental2012-paper");
  const auto paper_cylinder = [&](const char* seg) {
    return std::get<CylinderObstacle>(paper.segment(*paper.findSegment(seg)).path.elements.at(1));
  };
  EXPECT_DOUBLE_EQ(paper_cylinder("RMN").diameter, 0.14166);
  EXPECT_DOUBLE_EQ(paper_cylinder("RMJt2").diameter, 0.15166);
  const double rmn = std::get<CylinderObstacle>(element("RMN", 2)).diameter;
  const double rmjt2 = std::get<CylinderObstacle>(element("RMJt2", 2)).diameter;
  EXPECT_GT(rmn, 0.09);
  EXPECT_LT(rmn, 0.14166);
  EXPECT_LT(rmjt2, rmn);
  const auto& sphere = std::get<SphereObstacle>(element("BICl", 2));
  EXPECT_LT((sphere.p_BO_B - head).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(sphere.diameter, 0.0485);
  // #8: the BICl via point as printed.
  EXPECT_DOUBLE_EQ(std::get<FixedPoint>(element("BICl", 3)).p_BP_B.z(), 0.0130018);
}

TEST(QuentalMuscles, ParametersFollowTheRule) {
  const MusculoskeletalModel& mm = quental();
  double rhomboid_major = 0.0;
  for (const MuscleSegment& s : mm.segments()) {
    const MuscleParameters& p = s.parameters;
    SCOPED_TRACE(s.name);
    EXPECT_EQ(p.curves.family(), CurveFamily::kDeGroote2016);
    EXPECT_NEAR(p.pcsa, p.max_isometric_force / kDefaultSpecificTension_Pa, 1e-5 * p.pcsa);  // rule 5
    EXPECT_NEAR(p.volume, p.pcsa * p.optimal_fibre_length, 1e-5 * p.volume);
    EXPECT_DOUBLE_EQ(p.max_contraction_velocity, 10.0);  // rule 6
    EXPECT_DOUBLE_EQ(p.activation_time_constant, 0.01);
    EXPECT_DOUBLE_EQ(p.deactivation_time_constant, 0.04);
    EXPECT_GT(p.optimal_fibre_length, 0.02);
    EXPECT_GE(p.tendon_slack_length, 0.0);
    if (s.name == "RMJt2" || s.name == "RMJt3") rhomboid_major += p.max_isometric_force;
  }
  EXPECT_NEAR(rhomboid_major, 407.4, 0.1);  // rule 2: seed 001's Rhomboideus_I split in two
  EXPECT_DOUBLE_EQ(mm.segment(*mm.findSegment("SBCL")).parameters.max_isometric_force, 100.0);  // estimate
  EXPECT_DOUBLE_EQ(mm.segment(*mm.findSegment("DLTa")).parameters.max_isometric_force, 2597.8);
}

// ---- 2. the reference pose ------------------------------------------------------------------------

TEST(QuentalMuscles, ReferencePosePathsArePlausibleAndClear) {
  const MusculoskeletalModel& mm = quental();
  const Model& model = mm.skeleton();
  const std::vector<BodyFrame> frames = framesAt(model, model.referencePositions());
  std::vector<PathState> states;
  evaluateMusclePaths(mm, frames, states);
  for (int i = 0; i < mm.segmentCount(); ++i) {
    const MuscleSegment& s = mm.segment(i);
    const PathState& st = states[static_cast<std::size_t>(i)];
    SCOPED_TRACE(s.name);
    EXPECT_GE(st.length, 0.03);
    EXPECT_LE(st.length, 0.6);
    EXPECT_TRUE(st.regular()) << toString(st.worstStatus());
    for (const ObstacleState& o : st.obstacles) EXPECT_NE(o.status, ObstacleStatus::kEndPointInside);
    // Wrapping only ever lengthens the path: at least the straight line through the fixed points.
    double straight = 0.0;
    const PathPoint* previous = nullptr;
    for (const PathPoint& p : st.points)
      if (p.kind == PathPointKind::kFixed) {
        if (previous) straight += (p.p_GP_G - previous->p_GP_G).norm();
        previous = &p;
      }
    EXPECT_GE(st.length, straight - 1e-12);
    expectClear(s, clearance(s.path, st, frames), "reference pose");
    EXPECT_TRUE(muscleState(s.parameters, st.length, 0.0).ok());
  }
}

// ---- 3. the default abduction -----------------------------------------------------------------------

// The calibration motions of the parameter rule: the default abduction and the elbow range.
TEST(QuentalMuscles, NormalisedFibreLengthsStayInTheWorkingRangeOverTheAbduction) {
  const MusculoskeletalModel& mm = quental();
  const Model& model = mm.skeleton();
  ASSERT_EQ(abduction().frames(), 141);
  const motion::Motion elbow = motion::elbowRangeMotion(model, abduction().q.col(0));
  const int n = mm.segmentCount();
  std::vector<double> lo(static_cast<std::size_t>(n), 1e9), hi(static_cast<std::size_t>(n), -1e9);
  Workspace ws(model);
  std::vector<PathState> states;
  double closest = std::numeric_limits<double>::infinity();
  std::set<std::string> irregular_elbow;
  for (const motion::Motion* mp : {&abduction(), &elbow})
    for (int k = 0; k < mp->frames(); ++k) {
      const motion::Motion& m = *mp;
      ASSERT_TRUE(motion::isConsistent(m.status[static_cast<std::size_t>(k)])) << "frame " << k;
      setPositions(model, ws, m.q.col(k));
      evaluateMusclePaths(mm, ws.frames, states);
      for (int i = 0; i < n; ++i) {
        const std::size_t u = static_cast<std::size_t>(i);
        const MuscleState ms = muscleState(mm.segment(i).parameters, states[u].length, 0.0);
        ASSERT_TRUE(ms.ok()) << mm.segment(i).name << " frame " << k;
        lo[u] = std::min(lo[u], ms.norm_fibre_length);
        hi[u] = std::max(hi[u], ms.norm_fibre_length);
        if (mp == &elbow) {
          // Table 5's elbow obstacles do not hold the triceps off them at full extension: its
          // three heads cut up to 1.5 mm into their elbow cylinder below 8 deg of flexion (the
          // elbow range's first 4 frames, 2 deg apart); nothing else is irregular.
          if (!states[u].regular()) {
            irregular_elbow.insert(mm.segment(i).name + " at " + std::to_string(k));
            EXPECT_TRUE(mm.segment(i).name.rfind("TRC", 0) == 0 && k <= 3) << mm.segment(i).name << " frame " << k;
          }
          continue;
        }
        EXPECT_TRUE(states[u].regular()) << mm.segment(i).name << " frame " << k;
        const Clearance c = clearance(mm.segment(i).path, states[u], ws.frames);
        expectClear(mm.segment(i), c, "frame " + std::to_string(k));
        closest = std::min(closest, c.own);
      }
    }
  // The model's working range (models/quental2012/README.md §6): f_L ≥ 0.52 and f_PE ≤ 1.8 % F0
  // on the De Groote curves. L0 and LTs are written to 0.1 µm, hence the tolerance.
  constexpr double kModelRangeMin = 0.65, kModelRangeMax = 1.1, kWritten = 1e-5;
  std::vector<PathState> reference;
  evaluateMusclePaths(mm, framesAt(model, model.referencePositions()), reference);
  std::printf("l~ over the default abduction (141 frames) and the elbow range, min - max:\n");
  int shifted = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    std::printf("  %-6s %.3f - %.3f%s", mm.segment(i).name.c_str(), lo[u], hi[u], i % 4 == 3 ? "\n" : "");
    EXPECT_GE(lo[u], kModelRangeMin - kWritten) << mm.segment(i).name;
    EXPECT_LE(hi[u], kModelRangeMax + kWritten) << mm.segment(i).name;
    // Rule 3 (l̃ = 1 at the reference pose), or the tendon shift that puts an end on a bound.
    const double at_reference = muscleState(mm.segment(i).parameters, reference[u].length, 0.0).norm_fibre_length;
    if (std::abs(at_reference - 1.0) > 5e-6) {
      ++shifted;
      EXPECT_TRUE(std::abs(lo[u] - kModelRangeMin) < kWritten || std::abs(hi[u] - kModelRangeMax) < kWritten)
          << mm.segment(i).name << ": l~ " << at_reference << " at the reference pose, " << lo[u] << " - " << hi[u];
    }
  }
  EXPECT_EQ(shifted, 30);  // models/quental2012/README.md §6
  std::printf("\n  paths not regular over the elbow range (segment at frame; elbow flexion = 2 deg x frame):");
  for (const std::string& s : irregular_elbow) std::printf(" %s;", s.c_str());
  std::printf("\n  closest approach of a straight piece to the obstacle acting on it: %.3g m\n", closest);
}

TEST(QuentalMuscles, CollisionCheckFindsOnlyTheKnownCrossing) {
  // geometry/path_collision.hpp (FCL): every straight piece against the path's own obstacles
  // (finite stand-ins 0.6 m long for the infinite cylinders and the stub's cylinder) and the
  // default shoulder bone primitives (humeral head, humeral shaft, rib cage). The only
  // own-obstacle hit allowed is DLTs's origin inside its stub (see expectClear). Bone hits
  // are listed, not asserted: the primitives are rough shapes, and most hits are attachments
  // (an end point inside the primitive).
  if (!collisionChecksAvailable()) GTEST_SKIP() << "built without FCL";
  const MusculoskeletalModel& mm = quental();
  const Model& model = mm.skeleton();
  const std::vector<BonePrimitive> bones = shoulderBonePrimitives(model);
  Workspace ws(model);
  std::vector<std::pair<std::string, Eigen::VectorXd>> poses = {{"reference", model.referencePositions()}};
  for (int k = 0; k < abduction().frames(); k += 10)
    poses.push_back({"abduction frame " + std::to_string(k), abduction().q.col(k)});
  std::set<std::string> bone_hits;
  for (const auto& [label, q] : poses) {
    setPositions(model, ws, q);
    for (const MuscleSegment& s : mm.segments()) {
      const PathState st = evaluatePath(s.path, ws.frames);
      for (const PathIntersection& hit : findPathIntersections(s.path, st, ws.frames, bones)) {
        if (hit.target == PathIntersection::Target::kOwnObstacle) {
          EXPECT_EQ(s.name, "DLTs") << label << ": " << hit.name << " depth " << hit.depth;
          EXPECT_EQ(hit.segment, 0) << label;
          EXPECT_TRUE(hit.start_inside) << label;
        } else {
          char line[200];
          std::snprintf(line, sizeof line, "%-6s vs %-13s %s", s.name.c_str(), hit.name.c_str(),
                        hit.start_inside || hit.end_inside ? "(attachment inside)" : "(passes through)");
          bone_hits.insert(line);
        }
      }
    }
  }
  std::printf("bone-primitive hits at the reference pose and every 10th abduction frame:\n");
  for (const auto& h : bone_hits) std::printf("  %s\n", h.c_str());
}

// ---- 4. generalised force of a unit tension vs finite differences on the manifold ------------------

TEST(QuentalMuscles, UnitTensionForceMatchesCentralDifferencesOnTheManifold) {
  const MusculoskeletalModel& mm = quental();
  const Model& model = mm.skeleton();
  Workspace ws(model);
  const ProjectionResult reference = projectPositions(model, ws, model.referencePositions());
  ASSERT_TRUE(reference.converged);
  std::vector<std::pair<std::string, Eigen::VectorXd>> poses = {{"assembled reference", reference.q}};
  for (int k : {0, 35, 70, 105, 140}) poses.push_back({"abduction frame " + std::to_string(k), abduction().q.col(k)});

  const int nv = model.velocityCoordinateCount();
  const double h = 1e-4;
  ProjectionOptions tight;
  tight.tolerance_m = 1e-14;
  double worst = 0.0, worst_rel = 0.0;
  int compared = 0, skipped = 0;
  for (const auto& [label, q] : poses) {
    SCOPED_TRACE(label);
    setPositions(model, ws, q);
    constraintJacobian(model, ws);
    const Eigen::MatrixXd J(ws.jacobian);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
    const int rank = static_cast<int>((svd.singularValues().array() > 1e-10 * svd.singularValues()(0)).count());
    ASSERT_EQ(nv - rank, 8);  // the paper's 9 degrees of freedom less the conoid ligament's one
    const Eigen::MatrixXd null_space = svd.matrixV().rightCols(nv - rank);
    const std::vector<BodyFrame> frames = ws.frames;
    std::vector<PathState> states;
    evaluateMusclePaths(mm, frames, states);

    // The moved poses, projected back onto Φ = 0 (weights: the kinematic defaults).
    std::vector<std::vector<BodyFrame>> plus, minus;
    for (int d = 0; d < null_space.cols(); ++d) {
      for (int sign : {+1, -1}) {
        const Eigen::VectorXd moved = test::movedPositions(model, q, null_space.col(d), sign * h);
        const ProjectionResult p = projectPositions(model, ws, moved, defaultKinematicWeights(model), tight);
        ASSERT_TRUE(p.converged) << p.message;
        (sign > 0 ? plus : minus).push_back(framesAt(model, p.q));
      }
    }
    for (int i = 0; i < mm.segmentCount(); ++i) {
      const MuscleSegment& s = mm.segment(i);
      const PathState& st = states[static_cast<std::size_t>(i)];
      Eigen::VectorXd Q = Eigen::VectorXd::Zero(nv);
      addUnitTensionForce(st, 1.0, Q);
      // Sparsity: only the bodies of the path's points and obstacles get a block.
      std::set<int> path_bodies;
      for (const PathElement& e : s.path.elements)
        std::visit(
            [&](const auto& x) {
              using T = std::decay_t<decltype(x)>;
              if constexpr (std::is_same_v<T, DoubleCylinderObstacle>) {
                path_bodies.insert(x.first.body);
                path_bodies.insert(x.second.body);
              } else {
                path_bodies.insert(x.body);
              }
            },
            e);
      for (const BodyForceBlock& b : unitTensionForce(st)) EXPECT_TRUE(path_bodies.count(b.body)) << s.name;
      for (int b = 0; b < model.bodyCount(); ++b)
        if (!path_bodies.count(b)) EXPECT_EQ(Q.segment<6>(6 * b).norm(), 0.0) << s.name << " body " << b;
      EXPECT_LT((Q + lengthGradient(st, model.bodyCount())).norm(), 1e-15);

      for (int d = 0; d < null_space.cols(); ++d) {
        const PathState sp = evaluatePath(s.path, plus[static_cast<std::size_t>(d)]);
        const PathState sm = evaluatePath(s.path, minus[static_cast<std::size_t>(d)]);
        bool same = true;
        for (std::size_t o = 0; o < st.obstacles.size(); ++o)
          same = same && sp.obstacles[o].part_status == st.obstacles[o].part_status &&
                 sm.obstacles[o].part_status == st.obstacles[o].part_status &&
                 sp.obstacles[o].stub_contact == st.obstacles[o].stub_contact &&
                 sm.obstacles[o].stub_contact == st.obstacles[o].stub_contact;
        if (!same) {
          ++skipped;
          continue;
        }
        const double numeric = (sp.length - sm.length) / (2.0 * h);
        const double analytic = -Q.dot(null_space.col(d));  // dL = (∂L/∂v)·δv = −Q·δv
        const double error = std::abs(numeric - analytic);
        EXPECT_LE(error, 2e-8 + 1e-6 * std::abs(analytic)) << s.name << " direction " << d;
        worst = std::max(worst, error);
        worst_rel = std::max(worst_rel, error / std::max(std::abs(analytic), 1e-3));
        ++compared;
      }
    }
  }
  std::printf(
      "unit-tension force vs central differences on the manifold (h = %g, 6 poses x 8 directions x 37"
      " segments): %d compared, %d skipped (status change within h), max error %.2e m (relative %.2e)\n",
      h, compared, skipped, worst, worst_rel);
  EXPECT_GT(compared, 6 * 8 * 37 * 9 / 10);
}

// ---- 5. continuity along the abduction -----------------------------------------------------------

TEST(QuentalMuscles, LengthsAreContinuousAlongTheAbduction) {
  // The default abduction sampled at 300 Hz: the humeral elevation moves by at most 0.09° per
  // frame (minimum-jerk peak rate 25.7°/s). Between frames the length must change as its
  // derivative says (trapezoid rule): |ΔL − ½(L̇_k + L̇_{k+1})Δt| ≤ 1e-7 m. The trapezoid error of a
  // smooth path is Δt³/12·|L'''| ≈ 1e-11 m here, and a C¹ lift-off adds ≈ Δt²/8·|ΔL̈| ≈ 1e-9 m;
  // a jump in L, or a kink in L̇ of more than ≈ 6e-5 m/s, exceeds the tolerance.
  const MusculoskeletalModel& mm = quental();
  const Model& model = mm.skeleton();
  motion::AbductionOptions options;
  options.rate_hz = 300.0;
  const motion::Motion m = motion::generateAbduction(model, options);
  ASSERT_EQ(m.frames(), 2101);
  const int n = mm.segmentCount();
  Workspace ws(model);
  std::vector<PathState> states, previous;
  std::vector<double> rate(static_cast<std::size_t>(n)), previous_rate(static_cast<std::size_t>(n));
  std::vector<double> worst(static_cast<std::size_t>(n), 0.0);
  std::vector<std::string> changes;
  const auto regime = [](const PathState& s) {
    std::string r;
    for (const ObstacleState& o : s.obstacles) {
      r.append(toString(o.part_status[0]));
      if (o.kind == ObstacleKind::kDoubleCylinder) r.append("+").append(toString(o.part_status[1]));
      if (o.kind == ObstacleKind::kStub) r.append(":").append(toString(o.stub_contact));
      r.append(" ");
    }
    return r;
  };
  for (int k = 0; k < m.frames(); ++k) {
    ASSERT_TRUE(motion::isConsistent(m.status[static_cast<std::size_t>(k)]));
    setPositions(model, ws, m.q.col(k));
    setVelocities(model, ws, m.v.col(k));
    evaluateMusclePaths(mm, ws.frames, states);
    for (int i = 0; i < n; ++i) {
      const std::size_t u = static_cast<std::size_t>(i);
      rate[u] = lengtheningVelocity(states[u], ws.twists);
      ASSERT_TRUE(states[u].regular()) << mm.segment(i).name << " frame " << k;
      if (k == 0) continue;
      const double dt = m.time[k] - m.time[k - 1];
      const double error = std::abs(states[u].length - previous[u].length - 0.5 * (rate[u] + previous_rate[u]) * dt);
      worst[u] = std::max(worst[u], error);
      EXPECT_LE(error, 1e-7) << mm.segment(i).name << " between frames " << k - 1 << " and " << k;
      if (regime(states[u]) != regime(previous[u]))
        changes.push_back(mm.segment(i).name + " at t = " + std::to_string(m.time[k]) + " s: " + regime(previous[u]) +
                          "-> " + regime(states[u]));
    }
    previous = states;
    previous_rate = rate;
  }
  const double overall = *std::max_element(worst.begin(), worst.end());
  std::printf("abduction at 300 Hz (2101 frames): max |dL - trapezoid| over all segments %.2e m; %zu wrap changes:\n",
              overall, changes.size());
  for (const auto& c : changes) std::printf("  %s\n", c.c_str());
  // Every change is a lift-off or touch-down between no contact and wrapped (the statuses are
  // regular in every frame, asserted above), each at most a few times.
  EXPECT_LE(changes.size(), 20u);
}

}  // namespace
}  // namespace girdle
