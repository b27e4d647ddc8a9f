// The 3-D view's geometry (report/view_geometry.hpp) for the default abduction: one entry per
// frame and segment, paths that decode (frame-to-frame differences) to the drawn polylines
// within the 0.1 mm rounding, bones of the six drawn bodies, the rib-cage ellipsoid and the
// glenoid, and per-frame values with the shapes checked.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "geometry/path_polyline.hpp"
#include "io/builtin_models.hpp"
#include "multibody/assembly.hpp"
#include "multibody/workspace.hpp"
#include "quental_fixtures.hpp"
#include "report/view_geometry.hpp"

using namespace girdle;

namespace {

TEST(ViewGeometry, AbductionFramesSegmentsAndDecodedPaths) {
  const MusculoskeletalModel model = loadMusculoskeletalModel("quental2012");
  const motion::Motion& mot = test::defaultAbduction();
  report::ViewValues v;
  v.activations = Eigen::MatrixXd::Constant(model.segmentCount(), mot.frames(), 0.25);
  const nlohmann::json j = report::viewGeometry(model, mot, v);
  const int n = mot.frames(), m = model.segmentCount();
  ASSERT_EQ(j["time"].size(), static_cast<std::size_t>(n));
  ASSERT_EQ(j["paths"].size(), static_cast<std::size_t>(n));
  ASSERT_EQ(j["pose"].size(), static_cast<std::size_t>(n));
  ASSERT_EQ(j["segments"].size(), static_cast<std::size_t>(m));
  EXPECT_EQ(j["activation"][n - 1][0].get<int>(), 250);  // 1e-3 units
  EXPECT_FALSE(j.contains("gh"));
  std::set<std::string> drawn;
  for (const auto& b : j["bones"]) drawn.insert(b["name"].get<std::string>());
  EXPECT_EQ(drawn, (std::set<std::string>{"Thorax", "Clavicle", "Scapula", "Humerus", "Ulna", "Radius"}));
  EXPECT_EQ(j["ellipsoids"].size(), 1u);  // two contact points, one rib cage
  ASSERT_TRUE(j.contains("glenoid"));
  EXPECT_GT(j["glenoid"]["radius"].get<int>(), 100);  // > 10 mm

  // Decode every path and compare it with the polyline at the same pose.
  Workspace ws(model.skeleton());
  std::vector<PathState> states;
  std::vector<std::vector<long long>> last(static_cast<std::size_t>(m));
  int deltas = 0;
  for (int k = 0; k < n; ++k) {
    setPositions(model.skeleton(), ws, mot.q.col(k));
    evaluateMusclePaths(model, ws.frames, states);
    for (int s = 0; s < m; ++s) {
      const auto& line = j["paths"][k][s];
      std::vector<long long> c;
      for (std::size_t i = 1; i < line.size(); ++i) c.push_back(line[i].get<long long>());
      if (line[0].get<int>() == 1) {
        ASSERT_EQ(c.size(), last[s].size());
        for (std::size_t i = 0; i < c.size(); ++i) c[i] += last[s][i];
        ++deltas;
      }
      const std::vector<Vec3> p = pathPolyline(model.segment(s).path, states[s], ws.frames);
      ASSERT_EQ(c.size(), 3 * p.size()) << model.segment(s).name << " frame " << k;
      for (std::size_t i = 0; i < p.size(); ++i)
        for (int d = 0; d < 3; ++d) EXPECT_NEAR(c[3 * i + d] * 1e-4, p[i][d], 0.51e-4);
      last[s] = c;
    }
  }
  EXPECT_GT(deltas, n * m / 2);  // most frames are stored as differences
}

TEST(ViewGeometry, RejectsValuesOfTheWrongShape) {
  const MusculoskeletalModel model = loadMusculoskeletalModel("quental2012");
  report::ViewValues v;
  v.forces_N = Eigen::MatrixXd::Zero(3, 2);
  EXPECT_THROW(report::viewGeometry(model, test::defaultAbduction(), v), std::invalid_argument);
}

}  // namespace
