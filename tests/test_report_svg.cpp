// The report's SVG primitives: escaping, scales, ticks, polyline coordinates, and the plots
// built from them (one <svg> each, no NaN written, names escaped).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include "optim/joint_stability.hpp"
#include "report/glenoid_plot.hpp"
#include "report/html_report.hpp"
#include "report/interval_chart.hpp"
#include "report/result_tables.hpp"
#include "report/svg_plot.hpp"

using namespace girdle::report;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

// Every number inside points="..." and x/y/cx/cy attributes parses as a finite number.
void expectFiniteCoordinates(const std::string& svg) {
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("NaN"), std::string::npos);
  const std::regex attr(R"((?:\bx1|\by1|\bx2|\by2|\bx|\by|\bcx|\bcy|\bpoints)="([^"]*)\")");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), attr); it != std::sregex_iterator(); ++it) {
    std::string v = (*it)[1];
    for (char& c : v)
      if (c == ',') c = ' ';
    std::istringstream s(v);
    double d;
    while (s >> d) EXPECT_TRUE(std::isfinite(d)) << (*it)[0];
  }
}

}  // namespace

TEST(ReportSvg, EscapesMarkupInNames) {
  EXPECT_EQ(escapeXml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(escapeXml("DLTa"), "DLTa");
  PlotOptions o;
  o.title = "<script>alert(1)</script>";
  const std::string svg = linePlot(o, {{"m&n", {0, 1}, {0, 1}, "", false}, {"x\"y", {0, 1}, {1, 0}, "", false}});
  EXPECT_EQ(svg.find("<script>"), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;"), std::string::npos);
  EXPECT_NE(svg.find("m&amp;n"), std::string::npos);
  EXPECT_NE(svg.find("x&quot;y"), std::string::npos);
}

TEST(ReportSvg, LinearScaleMapsEndsAndFlipsForScreenY) {
  const LinearScale s{0.0, 10.0, 50.0, 250.0};
  EXPECT_DOUBLE_EQ(s(0.0), 50.0);
  EXPECT_DOUBLE_EQ(s(10.0), 250.0);
  EXPECT_DOUBLE_EQ(s(2.5), 100.0);
  const LinearScale y{0.0, 1.0, 200.0, 20.0};  // data up = pixels up
  EXPECT_DOUBLE_EQ(y(1.0), 20.0);
  EXPECT_DOUBLE_EQ(y(0.25), 155.0);
  const LinearScale flat{3.0, 3.0, 0.0, 100.0};
  EXPECT_DOUBLE_EQ(flat(3.0), 50.0);
  EXPECT_DOUBLE_EQ(flat(7.0), 50.0);
}

TEST(ReportSvg, NiceTicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(niceTicks(0.0, 7.0, 5), (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7}));
  const auto unit = niceTicks(0.0, 1.0, 5);
  ASSERT_EQ(unit.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(unit[k], 0.2 * k, 1e-12);
  const auto t = niceTicks(0.0, 0.3, 3);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t[3], 0.3);
  EXPECT_EQ(niceTicks(-1.0, 1.0, 4), (std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0}));
  EXPECT_EQ(niceTicks(5.0, 5.0), std::vector<double>{5.0});
  EXPECT_TRUE(niceTicks(kNaN, 1.0).empty());
  EXPECT_EQ(niceTicks(937.0, 0.0, 4), (std::vector<double>{0, 200, 400, 600, 800}));
  const auto d = niceDomain(0.0, 937.0, 5);
  EXPECT_DOUBLE_EQ(d.first, 0.0);
  EXPECT_DOUBLE_EQ(d.second, 1000.0);
  const auto flat = niceDomain(0.0, 0.0);
  EXPECT_LT(flat.first, 0.0);
  EXPECT_GT(flat.second, 0.0);
}

TEST(ReportSvg, FormatsNumbersWithoutNaN) {
  EXPECT_EQ(plotNumber(12.5), "12.5");
  EXPECT_EQ(plotNumber(-0.0), "0");
  EXPECT_EQ(plotNumber(1e-15), "0");
  EXPECT_EQ(plotNumber(kNaN), "0");
  EXPECT_EQ(plotNumber(123.456789, 6), "123.457");
}

TEST(ReportSvg, PolylineCoordinatesAndBreaksAtNaN) {
  const LinearScale sx{0.0, 2.0, 0.0, 200.0}, sy{0.0, 1.0, 100.0, 0.0};
  auto runs = polylinePoints({0.0, 1.0, 2.0}, {0.0, 0.5, 1.0}, sx, sy);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0], "0,100 100,50 200,0");
  runs = polylinePoints({0.0, 0.5, 1.0, 1.5, 2.0}, {0.0, 0.25, kNaN, 0.75, 1.0}, sx, sy);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0], "0,100 50,75");
  EXPECT_EQ(runs[1], "150,25 200,0");
  EXPECT_TRUE(polylinePoints({kNaN}, {1.0}, sx, sy).empty());
}

TEST(ReportSvg, LinePlotIsOneSvgWithLabelsAndFiniteCoordinates) {
  PlotOptions o;
  o.title = "Deltoid";
  o.x_label = "time (s)";
  o.y_label = "force (N)";
  o.y_from_zero = true;
  const std::string svg =
      linePlot(o, {{"DLTa", {0, 1, 2, 3}, {0, 5, kNaN, 2}, "", false},
                   {"DLTs", {0, 1, 2, 3}, {1, 1, 1, std::numeric_limits<double>::infinity()}, "", true}});
  EXPECT_EQ(count(svg, "<svg"), 1);
  EXPECT_EQ(count(svg, "</svg>"), 1);
  EXPECT_NE(svg.find("time (s)"), std::string::npos);
  EXPECT_NE(svg.find("force (N)"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 3);  // DLTa broken at the NaN into two runs, DLTs one
  expectFiniteCoordinates(svg);
  // An empty plot is still a valid, finite plot.
  expectFiniteCoordinates(linePlot(o, {}));
}

TEST(ReportSvg, GlenoidPlotHasThePolygonAndOnePointPerFiniteFrame) {
  const std::vector<GlenoidPoint> pts = {{0.0, 0.1, 0.0}, {0.5, 0.2, -0.1}, {1.0, kNaN, kNaN}, {1.5, -0.3, 0.2}};
  const std::string svg = glenoidPlot(girdle::kLippittMatsenRatios, pts, "(anterior)", "(posterior)");
  EXPECT_EQ(count(svg, "<svg"), 1);
  EXPECT_EQ(count(svg, "<polygon"), 1);
  EXPECT_EQ(count(svg, "<circle"), 3);
  EXPECT_NE(svg.find("180° inferior"), std::string::npos);
  EXPECT_NE(svg.find("0°: 0.51"), std::string::npos);
  expectFiniteCoordinates(svg);
  // The 0° vertex (superior, r = 0.51) is straight above the centre.
  const std::regex poly("<polygon points=\"([0-9.]+),([0-9.]+) ");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, poly));
  EXPECT_NEAR(std::stod(m[1]), 220.0, 1e-6);  // centre of a 440-wide plot
  EXPECT_LT(std::stod(m[2]), 24 + 340 / 2.0);
}

TEST(ReportSvg, IntervalChartDrawsEveryInterval) {
  const std::string svg = intervalChart(
      {{"Deltoid <a>", {{1.0, 2.0}, {3.0, 4.0}}, {{1.2, 2.5}}, "80 % agreement"}, {"Pec", {}, {{0.0, 7.0}}, ""}}, 0.0,
      7.0);
  EXPECT_EQ(count(svg, "<svg"), 1);
  EXPECT_EQ(count(svg, "<rect") - 2, 4);  // two legend swatches + 4 bars
  EXPECT_NE(svg.find("Deltoid &lt;a&gt;"), std::string::npos);
  expectFiniteCoordinates(svg);
}

TEST(ReportTables, ReadsNanAndNamesTheBadLine) {
  const auto dir = std::filesystem::temp_directory_path() / "girdle_report_tables";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ok.csv") << "time,a,b\n0,1,nan\n0.5,2,-inf\n";
  const ResultTable t = readResultTable((dir / "ok.csv").string());
  EXPECT_EQ(t.labels, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(t.time.size(), 2u);
  EXPECT_TRUE(std::isnan(t.columns[1][0]));
  EXPECT_EQ(*t.find("b"), 1u);
  std::ofstream(dir / "bad.csv") << "time,a\n0,1\n0.5,x\n";
  try {
    readResultTable((dir / "bad.csv").string());
    FAIL() << "expected a ReportError";
  } catch (const ReportError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readResultTable((dir / "none.csv").string()), ReportError);
  // A folder without the solve's files: a ReportError naming the missing file, no report left behind.
  EXPECT_THROW(writeReport(dir), ReportError);
  try {
    buildReport(dir);
  } catch (const ReportError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "report.html"));
  EXPECT_THROW(buildReport(dir / "does-not-exist"), ReportError);
  std::filesystem::remove_all(dir);
}
