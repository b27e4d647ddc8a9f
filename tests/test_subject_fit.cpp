// Personalisation (subject/subject_fit.hpp): a subject model from the landmarks of a trial.
//  * A known answer: the quental2012 model scaled per segment, its own landmark trajectories
//    along its abduction (in a laboratory frame), fitted with the unscaled model as the base:
//    the segment factors, joint centres and scapula shape must come back.
//  * Real data: the OrthoLoad patient S8R's trial (tests/data/orthoload-s8r/) through the whole
//    pipeline, reader → marker map → subject fit → landmark-driven motion.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>

#include "io/model_reader.hpp"
#include "motion/abduction.hpp"
#include "motion/consistent_kinematics.hpp"
#include "motion/euler_angles.hpp"
#include "motion/measured_motion.hpp"
#include "multibody/assembly.hpp"
#include "multibody/kinematic_analysis.hpp"
#include "multibody/workspace.hpp"
#include "subject/subject_fit.hpp"
#include "variants/anthropometric_scaling.hpp"

#include "marker_fixtures.hpp"
#include "variants/model_document.hpp"

using namespace girdle;
using namespace girdle::motion;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? std::nan("") : v[v.size() / 2];
}

double medianRms(const MarkerMotion& m) {
  std::vector<double> v;
  for (Eigen::Index k = 0; k < m.residuals.rms_mm.size(); ++k)
    if (std::isfinite(m.residuals.rms_mm[k])) v.push_back(m.residuals.rms_mm[k]);
  return median(v);
}

std::string notes(const subject::SubjectFit& f) {
  std::string s;
  for (const auto& n : f.notes) s += "  note: " + n + "\n";
  for (const auto& sc : f.scales)
    s += "  scale " + sc.segment + " " + std::to_string(sc.factor) + ": " + sc.from + "\n";
  s += "  GH: " + f.gh_source + "\n";
  return s;
}

const subject::SegmentScale& scaleOf(const subject::SubjectFit& f, const std::string& segment) {
  for (const auto& s : f.scales)
    if (s.segment == segment) return s;
  throw std::runtime_error("no segment " + segment);
}

// ------------------------------------------------------------------ known scaling

// Per-body length factors of the synthetic subject (the thorax and rib cage share one, the
// ulna and radius one, as fitSubject's segments do).
const std::map<std::string, double> kFactors{{"Thorax", 1.10},  {"RibCage", 1.10}, {"Clavicle", 1.05},
                                             {"Scapula", 0.95}, {"Humerus", 1.08}, {"Ulna", 0.92},
                                             {"Radius", 0.92}};

/// quental2012 with the factors above: scaleDocument, bodies re-placed so that the joints meet,
/// then the reference pose seated on the constraints. With different trunk, clavicle and
/// scapula factors the scaled scapula's contact points are off the scaled ellipsoid (TS_proj
/// by 0.61 mm, the reader's tolerance is 0.05 mm), so the document is built once with a loose
/// joint tolerance, its reference pose projected onto the constraints (the least motion) and
/// the projected body poses written back; body-fixed points (every landmark distance the fit
/// measures) are not touched by that.
variants::ModelDocument scaledDocument() {
  variants::ModelDocument doc = variants::ModelDocument::load("quental2012");
  const variants::ModelDocument unscaled = doc.clone();
  variants::BodyScaleFactors f;
  f.per_body = kFactors;
  variants::scaleDocument(doc, f);
  doc.replaceBodies(unscaled, [&](const std::string& child) { return f.lengthFactor(child); });
  variants::ModelDocument loose = doc.clone();
  loose.root()["joint_tolerance_m"] = 1.0;
  const MusculoskeletalModel m = loose.build();
  const Model& sk = m.skeleton();
  Workspace ws(sk);
  const ProjectionResult p = projectPositions(sk, ws, sk.referencePositions());
  if (!p.converged) throw std::runtime_error("scaled model: reference pose not assembled: " + p.message);
  setPositions(sk, ws, p.q);
  for (int i = 0; i < sk.bodyCount(); ++i) {
    const BodyFrame& fr = ws.frames[static_cast<std::size_t>(i)];
    doc.setPosition(sk.body(i).name, fr.r_GB_G);
    YAML::Node axes = doc.body(sk.body(i).name)["axes"];
    variants::writeVec3(axes["x"], fr.R_GB.col(0));
    variants::writeVec3(axes["y"], fr.R_GB.col(1));
    variants::writeVec3(axes["z"], fr.R_GB.col(2));
  }
  return doc;
}

/// The scaled subject's landmarks along its own default abduction (141 frames, 20 Hz,
/// 13° → 109°), in a laboratory frame; built once.
const MarkerTable& scaledTrial() {
  static const MarkerTable trial = [] {
    const variants::ModelDocument doc = scaledDocument();
    const MusculoskeletalModel scaled = doc.build();  // passes the reader's checks (joints, contacts)
    const Model& sk = scaled.skeleton();
    const Motion abd = generateAbduction(sk, AbductionOptions{});
    const std::vector<std::pair<std::string, std::string>> lm{
        {"Thorax", "IJ"},  {"Thorax", "PX"},  {"Thorax", "C7"},  {"Thorax", "T8"},  {"Clavicle", "SC"},
        {"Scapula", "AC"}, {"Scapula", "TS"}, {"Scapula", "AI"}, {"Humerus", "GH"}, {"Humerus", "EL"},
        {"Humerus", "EM"}, {"Ulna", "US"},    {"Radius", "RS"}};
    const Mat3 R_lab = rotationAbout(Vec3(0.2, 1.0, -0.4), 0.7);
    return test::landmarkTable(sk, abd, lm, "scaled-subject.trc", R_lab, Vec3(0.8, 1.1, -0.3));
  }();
  return trial;
}

}  // namespace

TEST(SubjectFit, RecoversAKnownPerSegmentScaling) {
  const auto t0 = std::chrono::steady_clock::now();
  const MarkerTable& trial = scaledTrial();
  ASSERT_EQ(trial.frames(), 141);

  subject::SubjectFitOptions o;
  o.body_mass_kg = 62.0;
  const subject::SubjectFit fit = subject::fitSubject(trial, nullptr, o);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const std::map<std::string, double> expected{
      {"thorax", 1.10}, {"clavicle", 1.05}, {"scapula", 0.95}, {"humerus", 1.08}, {"forearm", 0.92}};
  std::cout << "[subject fit, known scaling] " << elapsed << " s; factors:";
  double worst = 0.0;
  for (const auto& [segment, k] : expected) {
    const subject::SegmentScale& s = scaleOf(fit, segment);
    EXPECT_TRUE(s.measured) << segment << "\n" << notes(fit);
    const double rel = std::abs(s.factor / k - 1.0);
    worst = std::max(worst, rel);
    std::cout << " " << segment << " " << s.factor << " (" << k << ")";
    EXPECT_LT(rel, 1e-3) << segment << ": " << s.factor << " for " << k << "\n" << notes(fit);
  }
  std::cout << "; largest relative error " << worst << "\n";
  EXPECT_NEAR(fit.mass_factor, 62.0 / 77.5, 1e-12);

  // Joint centres and the scapula's shape are where the subject's are: no move beyond the
  // round-off of the scale factors.
  std::cout << "[subject fit, known scaling] SC shift " << fit.sc_shift_mm << " mm, scapula reshape "
            << fit.scapula_reshape_mm << " mm, GH shift " << fit.gh_shift_mm << " mm (" << fit.gh_source
            << "), ellipsoid RMS " << 1e3 * fit.ellipsoid.rms_m << " mm over " << fit.ellipsoid.points
            << " points, semi-axes " << 1e3 * fit.ellipsoid.semi_axes.transpose() << " mm (start "
            << 1e3 * fit.ellipsoid_semi_axes0.transpose() << ")\n";
  EXPECT_LT(fit.sc_shift_mm, 0.01);
  EXPECT_LT(fit.scapula_reshape_mm, 0.01);
  EXPECT_EQ(fit.gh_source.rfind("GH marker", 0), 0u) << fit.gh_source;  // exact GH: plausible, used
  EXPECT_LT(fit.gh_shift_mm, 0.01);
  // The contact points ride on the scaled rib cage's ellipsoid (1.1 × the base's) in every frame.
  EXPECT_EQ(fit.ellipsoid.points, 2 * trial.frames());
  EXPECT_LT(fit.ellipsoid.rms_m, 1e-6);
  const variants::ModelDocument base_doc = variants::ModelDocument::load("quental2012");
  const Vec3 base_axes = variants::readVec3(base_doc.root()["contacts"][0]["ellipsoid"]["semi_axes_m"]);
  EXPECT_LT((fit.ellipsoid.semi_axes - 1.10 * base_axes).cwiseAbs().maxCoeff(), 1e-4)
      << 1e3 * fit.ellipsoid.semi_axes.transpose() << " mm vs 1.1 × " << 1e3 * base_axes.transpose() << " mm";

  // The subject model: the scaled model's segment lengths and masses.
  const MusculoskeletalModel subj = fit.model.build();
  const variants::ModelDocument& base = base_doc;
  const auto length = [](const variants::ModelDocument& d, const char* b1, const char* l1, const char* l2) {
    return (d.landmark(b1, l1) - d.landmark(b1, l2)).norm();
  };
  EXPECT_NEAR(length(fit.model, "Clavicle", "SC", "AC"), 1.05 * length(base, "Clavicle", "SC", "AC"), 1e-4);
  EXPECT_NEAR(length(fit.model, "Humerus", "GH", "HUC"), 1.08 * length(base, "Humerus", "GH", "HUC"), 1e-4);
  EXPECT_NEAR(length(fit.model, "Scapula", "AC", "AI"), 0.95 * length(base, "Scapula", "AC", "AI"), 1e-4);
  const MusculoskeletalModel base_model = base.build();
  for (const char* b : {"Clavicle", "Scapula", "Humerus", "Ulna"}) {
    const double m_subject = subj.skeleton().body(*subj.skeleton().findBody(b)).mass_kg;
    const double m_base = base_model.skeleton().body(*base_model.skeleton().findBody(b)).mass_kg;
    EXPECT_NEAR(m_subject, m_base * 62.0 / 77.5, 1e-9) << b;
  }

  // The subject model fits the trial far better than the base model.
  std::cout << "[subject fit, known scaling] median marker RMS: base " << fit.rms_before_mm << " mm, subject "
            << fit.rms_after_mm << " mm\n";
  EXPECT_GT(fit.rms_before_mm, 10.0);  // measured 16.3 mm
  EXPECT_LT(fit.rms_after_mm, 0.05);   // measured 0.0021 mm
  EXPECT_LT(fit.rms_after_mm, 0.01 * fit.rms_before_mm);
}

// Without the styloids the forearm has no landmark pair: it takes the geometric mean of the
// measured factors (and a note says so); the others are unchanged. A static trial (here the
// first 20 frames) gives the dimensions, the whole trial the ellipsoid.
TEST(SubjectFit, MissingSegmentTakesTheGeometricMeanAndAStaticTrialScales) {
  MarkerTable trial = scaledTrial();
  for (std::size_t i = 0; i < trial.markers.size(); ++i)
    if (trial.markers[i] == "US" || trial.markers[i] == "RS")
      trial.xyz.middleCols(3 * static_cast<Eigen::Index>(i), 3).setConstant(std::nan(""));
  MarkerTable static_trial = scaledTrial();
  static_trial.source = "static.trc";
  static_trial.time.conservativeResize(20);
  static_trial.xyz.conservativeResize(20, Eigen::NoChange);
  static_trial.data_rows.resize(20);
  static_trial.lines.resize(20);
  subject::SubjectFitOptions o;
  o.body_mass_kg = 77.5;
  const subject::SubjectFit fit = subject::fitSubject(trial, nullptr, o);
  const double geometric = std::pow(1.10 * 1.05 * 0.95 * 1.08, 0.25);
  const subject::SegmentScale& forearm = scaleOf(fit, "forearm");
  std::cout << "[subject fit, no styloids] forearm " << forearm.factor << " (geometric mean of the truth " << geometric
            << "); median RMS subject " << fit.rms_after_mm << " mm\n";
  EXPECT_FALSE(forearm.measured);
  EXPECT_NEAR(forearm.factor, geometric, 1e-3);
  double log_sum = 0.0;
  for (const char* seg : {"thorax", "clavicle", "scapula", "humerus"}) log_sum += std::log(scaleOf(fit, seg).factor);
  EXPECT_NEAR(forearm.factor, std::exp(log_sum / 4.0), 1e-12);
  EXPECT_NEAR(scaleOf(fit, "humerus").factor, 1.08, 1e-3);
  bool noted = false;
  for (const std::string& n : fit.notes)
    noted = noted || n.find("segment forearm: the file has none of its landmark pairs") == 0;
  EXPECT_TRUE(noted) << notes(fit);

  const subject::SubjectFit st = subject::fitSubject(scaledTrial(), &static_trial, o);
  EXPECT_EQ(st.frames_used, 20);
  for (const auto& [segment, k] : std::map<std::string, double>{
           {"thorax", 1.10}, {"clavicle", 1.05}, {"scapula", 0.95}, {"humerus", 1.08}, {"forearm", 0.92}})
    EXPECT_NEAR(scaleOf(st, segment).factor, k, 1e-3 * k) << segment;
  EXPECT_EQ(st.ellipsoid.points, 2 * scaledTrial().frames());  // the ellipsoid from the whole trial
  std::cout << "[subject fit, static trial of 20 frames] median RMS subject " << st.rms_after_mm << " mm\n";
  EXPECT_LT(st.rms_after_mm, 0.05);
}

// A GH centre fixed in the scapula but 22 mm from where the scaled model has it (a model's own
// joint centre on another scapula's shape, as the thoracoscapular model's): beyond the default
// 20 mm it is refused (the scaled model's kept, the marker at weight 0); with
// gh_max_shift_m = 25 mm it is the subject's centre.
TEST(SubjectFit, GhLimitDecidesWhetherAFarScapulaFixedCentreIsUsed) {
  MarkerTable trial = scaledTrial();
  const int ac = trial.find("AC"), ts = trial.find("TS"), ai = trial.find("AI"), gh = trial.find("GH");
  for (int k = 0; k < trial.frames(); ++k) {
    const Vec3 x = (trial.position(k, ts) - trial.position(k, ai))
                       .cross(trial.position(k, ac) - trial.position(k, ai))
                       .normalized();
    const Vec3 z = (trial.position(k, ac) - trial.position(k, ts)).normalized();
    const Vec3 d = 0.018 * x + 0.0126 * z.cross(x);  // 21.97 mm, fixed in the scapula
    trial.xyz.row(k).segment<3>(3 * gh) += d.transpose();
  }
  subject::SubjectFitOptions o;
  o.body_mass_kg = 62.0;
  const subject::SubjectFit refused = subject::fitSubject(trial, nullptr, o);
  EXPECT_EQ(refused.gh_source.rfind("scaled model (the GH marker is not used", 0), 0u) << refused.gh_source;
  EXPECT_NE(refused.gh_source.find("limits 20 and 5 mm"), std::string::npos) << refused.gh_source;
  ASSERT_EQ(refused.marker_weights.count("GH"), 1u);
  EXPECT_EQ(refused.marker_weights.at("GH"), 0.0);
  o.gh_max_shift_m = 0.025;
  const subject::SubjectFit used = subject::fitSubject(trial, nullptr, o);
  EXPECT_EQ(used.gh_source.rfind("GH marker", 0), 0u) << used.gh_source;
  EXPECT_NEAR(used.gh_shift_mm, 21.97, 0.05);
  EXPECT_EQ(used.marker_weights.count("GH"), 0u);
}

// ------------------------------------------------------------------ OrthoLoad S8R

// The S8R trial (tests/data/orthoload-s8r/README.md): empty declared columns, US2/RS2 for the
// styloids, AC as ACv = ACd, a GH estimate from the lab. The whole pipeline on the copy.
TEST(SubjectFit, OrthoLoadS8rThroughThePipeline) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string path = std::string(GIRDLE_TEST_DATA) + "/orthoload-s8r/transformed_MSffkg1.trc";
  MarkerTable trial = readMarkerFile(path);
  ASSERT_EQ(trial.frames(), 566);
  ASSERT_EQ(trial.markers.size(), 27u);
  int declared_empty = 0;
  for (const FrameIssue& i : trial.issues)
    if (i.message.find("declared but has no value in any frame") != std::string::npos) ++declared_empty;
  // EM2, EL2, US, RS, MCP2, MCP5, SCREWAA, SCREWTS, SCREWAI, ACvloc, ACdloc.
  EXPECT_EQ(declared_empty, 11);
  renameMarkers(trial, parseMarkerMap("US2=US,RS2=RS"));
  EXPECT_EQ(trial.markers.size(), 25u);  // the empty US and RS dropped

  subject::SubjectFitOptions o;
  o.body_mass_kg = 84.6;
  const subject::SubjectFit fit = subject::fitSubject(trial, nullptr, o);
  const double t_fit = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[S8R] subject fit in " << t_fit << " s:\n" << notes(fit);
  std::cout << "[S8R] SC shift " << fit.sc_shift_mm << " mm, scapula reshape " << fit.scapula_reshape_mm
            << " mm, GH shift " << fit.gh_shift_mm << " mm, ellipsoid RMS " << 1e3 * fit.ellipsoid.rms_m
            << " mm, registered " << fit.registered.size() << " markers; median RMS base " << fit.rms_before_mm
            << " mm, subject " << fit.rms_after_mm << " mm\n";
  EXPECT_NEAR(fit.mass_factor, 84.6 / 77.5, 1e-12);
  for (const subject::SegmentScale& s : fit.scales) {
    EXPECT_TRUE(s.measured) << s.segment;  // the file has a pair for every segment
    EXPECT_GT(s.factor, 0.8) << s.segment;
    EXPECT_LT(s.factor, 1.25) << s.segment;
  }
  EXPECT_TRUE(fit.ellipsoid.converged) << fit.ellipsoid.message;
  // The lab's GH estimate is 46 mm from the scaled model's GH and scatters by 10.7 mm RMS in the
  // scapula's AC–TS–AI frame: not a scapula-fixed centre, so it is not used.
  EXPECT_EQ(fit.gh_source.rfind("scaled model (the GH marker is not used", 0), 0u) << fit.gh_source;
  EXPECT_EQ(fit.gh_shift_mm, 0.0);
  // Registered: PX, C7, T8, AA, PC, ACv, ACd, EL, EM, US, RS (not IJ, SC, AC, TS, AI, GH).
  EXPECT_EQ(fit.registered.size(), 11u);
  for (const subject::RegisteredMarker& r : fit.registered)
    for (const char* skeleton : {"IJ", "SC", "AC", "TS", "AI", "GH"}) EXPECT_NE(r.name, skeleton);
  // The rejected GH marker is not fitted in this subject's trials.
  ASSERT_EQ(fit.marker_weights.count("GH"), 1u);
  EXPECT_EQ(fit.marker_weights.at("GH"), 0.0);
  // Median per-frame marker RMS (fitted markers): base 26.0 mm, subject 8.3 mm (measured).
  EXPECT_GT(fit.rms_before_mm, 20.0);
  EXPECT_LT(fit.rms_after_mm, 0.5 * fit.rms_before_mm);

  // The model file re-reads with the ordinary reader (the subject's reference pose assembled).
  const std::string text = subject::subjectModelText(fit, path);
  EXPECT_EQ(text.rfind("# Subject model written by `girdle subject fit` from ", 0), 0u);
  const Model subject_model = readModelString(text, "s8r-subject.yaml");
  EXPECT_EQ(subject_model.bodyCount(), 7);
  EXPECT_EQ(subject_model.name(), fit.model.root()["name"].as<std::string>());

  // The trial on the subject model: every frame on the constraints.
  MarkerMotionOptions ik;
  for (const auto& [name, w] : fit.marker_weights) ik.weights[name] = w;
  const MarkerMotion mm = motionFromMarkers(subject_model, trial, ik);
  const Motion& m = mm.motion;
  ASSERT_EQ(m.frames(), trial.frames());
  EXPECT_EQ(m.count(FrameStatus::kUnassembled), 0);
  EXPECT_EQ(m.count(FrameStatus::kOk) + m.count(FrameStatus::kInterpolated) + m.count(FrameStatus::kBridged),
            m.frames());
  Workspace ws(subject_model);
  double worst_residual = 0.0;
  for (int k = 0; k < m.frames(); ++k)
    worst_residual = std::max(worst_residual, checkFrame(subject_model, ws, m, k).position_m);
  const double med = medianRms(mm);
  std::vector<double> rms;
  for (Eigen::Index k = 0; k < mm.residuals.rms_mm.size(); ++k) rms.push_back(mm.residuals.rms_mm[k]);
  std::sort(rms.begin(), rms.end());
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[S8R] motion on the subject model (" << elapsed << " s in all): ok " << m.count(FrameStatus::kOk)
            << ", interpolated " << m.count(FrameStatus::kInterpolated) << ", bridged "
            << m.count(FrameStatus::kBridged) << "; marker RMS median " << med << " mm, 90th percentile "
            << rms[rms.size() * 9 / 10] << " mm, largest " << rms.back() << " mm; largest |Phi| " << worst_residual
            << " m\n";
  EXPECT_LT(worst_residual, 1e-9);
  EXPECT_NEAR(med, fit.rms_after_mm, 0.05);  // the model file is the fit's model
  EXPECT_LE(med, 10.0);                      // issue 16's bound; measured 8.27 mm on the full trial (566 frames)
}

namespace {

/// Every 5th frame of the S8R trial (10 Hz, 114 frames), US2/RS2 renamed.
MarkerTable s8rAt10Hz() {
  MarkerTable full = readMarkerFile(std::string(GIRDLE_TEST_DATA) + "/orthoload-s8r/transformed_MSffkg1.trc");
  renameMarkers(full, parseMarkerMap("US2=US,RS2=RS"));
  MarkerTable t = full;
  t.source = "transformed_MSffkg1_10Hz.trc";
  const int n = (full.frames() + 4) / 5;
  t.time.resize(n);
  t.xyz.resize(n, full.xyz.cols());
  t.data_rows.clear();
  t.lines.clear();
  for (int k = 0; k < n; ++k) {
    t.time[k] = full.time[5 * k];
    t.xyz.row(k) = full.xyz.row(5 * k);
    t.data_rows.push_back(full.data_rows[static_cast<std::size_t>(5 * k)]);
    t.lines.push_back(full.lines[static_cast<std::size_t>(5 * k)]);
  }
  return t;
}

}  // namespace

// The S8R trial sampled at 10 Hz, with a cut-off below its Nyquist frequency: the same subject.
TEST(SubjectFit, OrthoLoadS8rAt10HzWithA3HzCutOff) {
  const MarkerTable t = s8rAt10Hz();
  ASSERT_EQ(t.frames(), 114);
  subject::SubjectFitOptions o;
  o.body_mass_kg = 84.6;
  o.ik.cutoff_hz = 3.0;
  const subject::SubjectFit fit = subject::fitSubject(t, nullptr, o);
  std::cout << "[S8R, 10 Hz, 3 Hz cut-off] median RMS base " << fit.rms_before_mm << " mm, subject " << fit.rms_after_mm
            << " mm; factors";
  for (const auto& s : fit.scales) std::cout << " " << s.segment << " " << s.factor;
  std::cout << "\n";
  EXPECT_NEAR(scaleOf(fit, "humerus").factor, 0.9428, 0.005);  // the 50 Hz trial's 0.9428
  EXPECT_NEAR(scaleOf(fit, "thorax").factor, 1.1381, 0.005);   // the 50 Hz trial's 1.1381
  EXPECT_LT(fit.rms_after_mm, 12.5);
  EXPECT_LT(fit.rms_after_mm, 0.5 * fit.rms_before_mm);
}

// LIBRARY BUG (found by this test): a uniformly sampled 10 Hz trial with the default options
// (6 Hz low-pass, above its 5 Hz Nyquist frequency) ends in std::invalid_argument from
// butterworthLowPass — "the cut-off 6.000000 Hz must be positive and below half the sampling
// rate (5.000000 Hz)" — naming neither the file nor the option, and `girdle subject fit` has no
// --cutoff-hz, so such a trial cannot be personalised from the command line at all (exit 1).
// Expected: a fit (the filter skipped or its cut-off lowered, with an issue, as for non-uniform
// sampling), or at least a MotionError that names the file.
TEST(SubjectFit, TenHertzTrialWithDefaultOptionsIsFittedOrRefusedByName) {
  const MarkerTable t = s8rAt10Hz();
  subject::SubjectFitOptions o;
  o.body_mass_kg = 84.6;
  try {
    const subject::SubjectFit fit = subject::fitSubject(t, nullptr, o);
    EXPECT_LT(fit.rms_after_mm, 0.5 * fit.rms_before_mm);
  } catch (const MotionError& e) {
    EXPECT_NE(std::string(e.what()).find(t.source), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "an untyped error that names neither the file nor the option: " << e.what();
  }
}
