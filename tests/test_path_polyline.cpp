// The drawn polyline of a muscle path (geometry/path_polyline.hpp) against the path itself, for
// all 37 segments of the Quental model along the default abduction: it starts at the origin,
// ends at the insertion, passes through every PathState point in order, and its length is the
// path's length (the arcs sampled finely enough converge to the helices and great circles the
// length is made of; an arc turned the wrong way round an obstacle would be far off).
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/path_polyline.hpp"
#include "io/builtin_models.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"
#include "muscles/musculoskeletal_model.hpp"
#include "quental_fixtures.hpp"

using namespace girdle;

namespace {

double polylineLength(const std::vector<Vec3>& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

TEST(PathPolyline, FollowsEveryQuentalPathAlongTheAbduction) {
  const MusculoskeletalModel model = loadMusculoskeletalModel("quental2012");
  const motion::Motion& mot = test::defaultAbduction();
  Workspace ws(model.skeleton());
  std::vector<PathState> states;
  int checked = 0, wrapped = 0;
  for (int k = 0; k < mot.frames(); k += 10) {
    setPositions(model.skeleton(), ws, mot.q.col(k));
    evaluateMusclePaths(model, ws.frames, states);
    for (int s = 0; s < model.segmentCount(); ++s) {
      const PathState& st = states[s];
      const std::string where = model.segment(s).name + " frame " + std::to_string(k);
      const std::vector<Vec3> fine = pathPolyline(model.segment(s).path, st, ws.frames, 0.005);
      ASSERT_GE(fine.size(), st.points.size()) << where;
      EXPECT_LT((fine.front() - st.points.front().p_GP_G).norm(), 1e-12) << where;
      EXPECT_LT((fine.back() - st.points.back().p_GP_G).norm(), 1e-12) << where;
      // Every PathState point appears, in order.
      std::size_t at = 0;
      for (const PathPoint& p : st.points) {
        while (at < fine.size() && (fine[at] - p.p_GP_G).norm() > 1e-12) ++at;
        EXPECT_LT(at, fine.size()) << where << ": a path point is missing";
      }
      if (!st.regular()) continue;  // an end point inside an obstacle: the length has its own rule
      ++checked;
      if (fine.size() > st.points.size()) ++wrapped;
      EXPECT_NEAR(polylineLength(fine), st.length, 1e-5 * st.length) << where;
      // The default sampling (10° steps) is a little shorter, never longer, than the path.
      const double coarse = polylineLength(pathPolyline(model.segment(s).path, st, ws.frames));
      EXPECT_LE(coarse, st.length * (1.0 + 1e-12)) << where;
      EXPECT_GT(coarse, st.length * 0.995) << where;
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_GT(wrapped, 50);  // the check covers arcs, not only straight paths
}

}  // namespace
