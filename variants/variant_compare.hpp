// How a variant changed each muscle segment's path against the base model: length and
// moment arm, frame by frame on the same prescribed motion (the built-in abduction made with
// the same options for both models, or the same motion file), written by `girdle solve` as
// variant_paths.csv (one row per segment) and summarised in summary.json.
//
// Moment arm. The elevation moment arm of segment i at frame k is r = −dL/dθ, θ the
// thoracohumeral elevation of the motion (Hz, DSEM Y-Z-Y angles), by central differences
// over the frames (one-sided at the ends). It is the moment arm the segment has about the
// elevation that the motion actually performs, scapular motion included (virtual work: a
// tension F does F·r of work per radian of elevation); r > 0 elevates the arm. Motions
// without joint angles give no moment arms (NaN, and the summary says so).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motion/abduction.hpp"
#include "motion/motion.hpp"
#include "muscles/musculoskeletal_model.hpp"

namespace girdle::variants {

struct PathComparison {
  std::vector<std::string> segments, muscles;
  Eigen::VectorXd elevation_deg;                                    ///< frames (of the variant motion)
  Eigen::MatrixXd length_base, length_variant;                      ///< segments × frames (m)
  Eigen::MatrixXd arm_base, arm_variant;                            ///< segments × frames (m)
  Eigen::VectorXd reference_length_base, reference_length_variant;  ///< at the reference pose (m)
  bool has_moment_arms = false;
};

/// Lengths along `variant_motion` (variant model) and along the base model's motion made the
/// same way (`motion` = "abduction" with `abduction`, else the motion file).
/// The same with the base model's motion given (any built-in motion made on its skeleton).
PathComparison comparePaths(const MusculoskeletalModel& base, const MusculoskeletalModel& variant,
                            motion::Motion base_motion, const motion::Motion& variant_motion);
PathComparison comparePaths(const MusculoskeletalModel& base, const MusculoskeletalModel& variant,
                            const std::string& motion, const motion::AbductionOptions& abduction,
                            const motion::Motion& variant_motion);

/// Per segment: segment, muscle, reference length base/variant/change (mm), mean length over
/// the motion base/variant/change (mm), mean elevation moment arm base/variant/change (mm) and
/// the moment arms at 30°, 60° and 90° of elevation (nearest frame, if the motion reaches it).
void writePathComparison(const PathComparison& c, const std::filesystem::path& csv);
nlohmann::json pathComparisonSummary(const PathComparison& c);

/// Elevation moment arms (segments × frames, m) of lengths (segments × frames) along θ (rad).
Eigen::MatrixXd elevationMomentArms(const Eigen::MatrixXd& lengths, const Eigen::VectorXd& elevation_rad);

}  // namespace girdle::variants
