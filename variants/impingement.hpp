// Impingement of a reverse prosthesis along a motion (FCL distance queries): the minimum
// distance, per frame, between the humeral component and the scapular bone below and behind
// the glenosphere. Inferior impingement of the cup rim on the scapular neck and the inferior
// glenoid pillar is what causes scapular notching after reverse arthroplasty.
//
// Solids (body frames; c the COR, a the cup axis out of the opening, R the cup radius, d the
// cup depth, θ = arccos(1 − d/R) its rim half-angle; lengths in mm are estimates of a
// Grammont-type implant and bone, not measurements: docs/variants.md §6):
//   humeral cup        cylinder about a from the rim plane (c − (R − d) a) to c − (R + 3) a,
//                      radius R sin θ + 3 (the polyethylene rim and its 3 mm wall);
//   humeral stem neck  cylinder of radius 8 mm about a, 15 mm long, below the cup;
//   scapular neck      cylinder of radius 12 mm about the glenoid normal x, from 2 mm to 17 mm
//                      medial of the native glenoid face centre g = c_native − R_head x;
//   inferior glenoid pillar  capsule of radius 7 mm, 35 mm long, from 3 mm medial of the
//                      inferior glenoid rim (g − 17 mm y) towards the inferior angle AI.
// Distances are FCL's (GJK), 0 when the solids overlap (the frame is then an impingement).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "motion/motion.hpp"
#include "muscles/musculoskeletal_model.hpp"
#include "variants/reverse_arthroplasty.hpp"

namespace girdle::variants {

struct ImpingementSeries {
  Eigen::VectorXd time;             ///< s
  Eigen::VectorXd elevation_deg;    ///< thoracohumeral elevation (NaN without joint angles)
  Eigen::MatrixXd distance_m;       ///< 4 × frames: cup–neck, cup–pillar, stem–neck, stem–pillar
  Eigen::VectorXd min_distance_m;   ///< per frame
  std::vector<int> contact_frames;  ///< frames with min distance 0
  static const std::vector<std::string>& pairNames();
};

ImpingementSeries reverseImpingement(const MusculoskeletalModel& model, const ReverseJoint& joint,
                                     const motion::Motion& motion);
void writeImpingement(const ImpingementSeries& s, const std::filesystem::path& csv);
nlohmann::json impingementSummary(const ImpingementSeries& s);

}  // namespace girdle::variants
