// OpenSim's arm26 static optimisation, shared by the peer tests of its muscle classes
// (tests/test_opensim_arm26_so.cpp: Thelen2003Muscle; tests/test_opensim_arm26_so_millard.cpp:
// Millard2012EquilibriumMuscle). Data and origin: tests/data/opensim-arm26/README.md.
//
// OpenSim's problem (peer README): at each frame minimise Σ a² with a in [min_control,
// max_control], subject to the equations of motion with each muscle's force a · F̂,
// F̂ = F0 f_L f_V cos α at the rigid-tendon fibre state, passive force excluded, no
// reserves; frames 0.25 to 0.75 s of the IK motion filtered at 6 Hz
// (motion/opensim_motion.hpp). girdle solves the same problem with its sharing solver,
// per frame and as one NLP over all frames (without activation-dynamics coupling the two
// are the same problem, so both must match). Comparison: OpenSim's per-column RMS (N − 1).
//
// A muscle class other than the file's is made as OpenSim's test makes it: Object::renameType
// turns every <Thelen2003Muscle> of the file into that class, which keeps the properties both
// classes have and takes its own defaults for the rest; here the element names of the file's
// text are rewritten the same way, and the reader supplies the defaults.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/osim_muscle_reader.hpp"
#include "io/storage.hpp"
#include "motion/opensim_motion.hpp"
#include "opensim_compare.hpp"
#include "optim/sharing_analysis.hpp"

namespace girdle::test {

inline const std::string kArm26Dir = std::string(GIRDLE_TEST_DATA) + "/opensim-arm26/";

/// arm26.osim with every Thelen2003Muscle element renamed to `muscle_class`.
inline std::string arm26WithMuscleClass(const std::string& muscle_class) {
  std::ifstream in(kArm26Dir + "arm26.osim");
  std::ostringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string from = "Thelen2003Muscle";
  for (auto at = xml.find(from); at != std::string::npos; at = xml.find(from, at + muscle_class.size()))
    xml.replace(at, from.size(), muscle_class);
  return xml;
}

struct Arm26 {
  std::string muscle_class;
  OsimModel osim = readOsimFile(kArm26Dir + "arm26.osim");
  MusculoskeletalModel model;
  motion::Motion motion = motion::openSimCoordinateMotion(osim, readStorage(kArm26Dir + "arm26_InverseKinematics.mot"),
                                                          {6.0, 0.25, 0.75}, "arm26_InverseKinematics.mot");

  explicit Arm26(const std::string& cls) : muscle_class(cls), model(osim.model, segments(cls, osim)) {}

  static std::vector<MuscleSegment> segments(const std::string& cls, const OsimModel& osim) {
    std::vector<std::string> warnings;
    return readOsimMuscles(arm26WithMuscleClass(cls), "arm26.osim as " + cls, osim, {}, warnings);
  }
};

inline AnalysisOptions openSimStaticOptimisation(SharingMode mode) {
  AnalysisOptions o;
  o.mode = mode;
  o.objective = ObjectiveKind::kActivationPower;  // exponent 2
  o.coupling = false;
  o.stability = false;
  o.reserves = false;
  o.passive = false;
  return o;
}

inline Table resultTable(const SharingAnalysis& a, const Eigen::MatrixXd& by_frame) {
  Table t;
  t.labels = {"time"};
  t.labels.insert(t.labels.end(), a.segment_names.begin(), a.segment_names.end());
  t.data.resize(a.frames(), static_cast<Eigen::Index>(t.labels.size()));
  t.data.col(0) = a.time;
  t.data.rightCols(by_frame.rows()) = by_frame.transpose();
  return t;
}

struct WorstRms {
  double activation = 0.0, force = 0.0;
};

/// Solves OpenSim's static optimisation of `arm` (with `model`'s muscles) and compares it with
/// std_<class>_arm26_StaticOptimization_{activation,force}.sto; checks each column against the
/// tolerances when `check` is set, and returns the worst column RMS.
inline WorstRms checkArm26AgainstOpenSim(const Arm26& arm, const MusculoskeletalModel& model, SharingMode mode,
                                         const std::string& name, double activation_tolerance, double force_tolerance,
                                         bool check = true) {
  EXPECT_EQ(arm.motion.frames(), 61);  // k = 90 ... 150 of OpenSim's grid
  EXPECT_NEAR(arm.motion.time[0], 0.2499997, 1e-6);
  const SharingAnalysis a = analyseSharing(model, arm.motion, openSimStaticOptimisation(mode));
  EXPECT_TRUE(a.failed_frames.empty()) << name << ": " << a.failed_frames.size() << " frames failed";
  EXPECT_LT(a.summary.max_equation_residual, 1e-6);
  const Table act = resultTable(a, a.solution.activations), force = resultTable(a, a.forces.tendon);
  const std::string stem = "std_" + arm.muscle_class + "_arm26_StaticOptimization_";
  writeStorage(::testing::TempDir() + "girdle_arm26_so_" + arm.muscle_class + "_" + name + "_activation.sto", act,
               "Static Optimization");
  const auto act_rms = compareWithStandard(act, readStorage(kArm26Dir + stem + "activation.sto"));
  const auto force_rms = compareWithStandard(force, readStorage(kArm26Dir + stem + "force.sto"));
  if (!check) {
    WorstRms w;
    for (const ColumnRms& c : act_rms) w.activation = std::max(w.activation, c.rms);
    for (const ColumnRms& c : force_rms) w.force = std::max(w.force, c.rms);
    return w;
  }
  return {reportAndCheck(stem + "activation.sto (" + name + ")", act_rms, activation_tolerance),
          reportAndCheck(stem + "force.sto (" + name + ")", force_rms, force_tolerance)};
}

}  // namespace girdle::test
