// The geometry of the 3-D view (report/view_page.hpp): per frame of a motion, where every body
// is, every muscle path's drawn polyline (geometry/path_polyline.hpp), and what colours it
// (activation, force), with the GH force; once, what is fixed to the bodies (bone outlines from
// the landmarks, rib-cage ellipsoids, the glenoid frame and stability polygon). Written as
// compact JSON so that a page can hold a long motion: lengths as integers in 0.1 mm, rotations
// as integers in 1e-4, activations in 1e-3, forces in N.
//
// JSON (format "girdle-view", version 1), all arrays; "b" = a body index into "bodies":
//   time[k] (s), elevation_deg[k] (thoracohumeral elevation, when the motion has joint angles),
//   bodies[i], bones[{body, name, points: [x,y,z,...] in the body frame, closed}],
//   ellipsoids[{body, centre, axes (9, columns = principal axes, in the body frame), semi_axes}],
//   glenoid {body, head, centre, normal, e0, e90 (body frame), radius, ratios[8]} (shoulder models),
//   segments[j], muscles[j] (the muscle of segment j),
//   pose[k] = per body r (3, ground) then R_GB row by row (9),
//   paths[k][j] = [mode, x,y,z,...] of segment j's polyline (ground): mode 0, the coordinates;
//     mode 1, their differences from frame k−1 (which then has as many points),
//   activation[k][j], force[k][j] (when given), gh[k] = the humerus's load on the glenoid (N,
//   ground; when given), gh_at[k] = the GH joint centre (ground; with gh, when the model has a
//   joint "GH").
// Bone outlines: chains of ISB-named landmarks for the bodies of the Quental model (listed in
// view_geometry.cpp); another body's landmarks in model order, without contact points (names
// ending in "_proj") and axis points (PX when the body also has X): two make a line, more a loop.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "motion/motion.hpp"
#include "muscles/musculoskeletal_model.hpp"
#include "optim/glenoid_frame.hpp"
#include "optim/sharing_analysis.hpp"

namespace girdle::report {

/// What the view colours the muscles with and the GH force it draws; empty = not shown.
struct ViewValues {
  Eigen::MatrixXd activations;      ///< segments × frames, 0…1
  Eigen::MatrixXd forces_N;         ///< segments × frames (musculotendon force)
  Eigen::MatrixXd gh_on_glenoid_N;  ///< 3 × frames: the force of the humerus on the scapula, ground axes
  /// The glenoid frame of the solve; when absent and default_glenoid is set, the model's default
  /// frame is used if it has one.
  std::optional<ScapularGlenoidFrame> glenoid;
  bool default_glenoid = true;
  std::string title;  ///< shown above the view (model, motion)
};

/// The view's JSON for every frame of `motion` (poses q; frames that are not assembled are
/// drawn as they are). Throws std::invalid_argument if a matrix of `values` is not empty and
/// has the wrong shape.
nlohmann::json viewGeometry(const MusculoskeletalModel& model, const motion::Motion& motion, const ViewValues& values);

/// The humerus's force on the glenoid (3 × frames) from the reaction of joint "GH" on its body B
/// (reaction_force_N's convention: docs/conventions.md §5), or an empty matrix when the model has
/// no joint "GH" with a body "Scapula".
Eigen::MatrixXd ghLoadOnGlenoid(const Model& skeleton, const Eigen::MatrixXd& gh_reaction_on_body_b_N);

/// The values of a solve: activations, musculotendon forces, the GH force and its glenoid frame.
ViewValues solvedViewValues(const MusculoskeletalModel& model, const SharingAnalysis& analysis, std::string title);

}  // namespace girdle::report
