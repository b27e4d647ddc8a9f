// Personalisation: a model of one subject from the ISB landmarks of a trial (or of a static
// trial), as the paper's pipeline starts (Quental et al. 2012, section 2.3).
//
// Steps (landmark positions in the ISB thorax frame of the file's IJ, PX, C7, T8; a distance
// is the median over the frames that have both points, so a few bad frames do not move it):
//  1. Segment scale factors, measured distance over the base model's (sum over the pairs the
//     file has):
//       thorax   (Thorax, RibCage)  IJ–PX, IJ–C7, IJ–T8, PX–C7, PX–T8, C7–T8
//       clavicle                    SC–AC
//       scapula                     AC–TS, AC–AI, TS–AI
//       humerus                     GH–EJC
//       forearm  (Ulna, Radius)     EJC–SJC
//     AC is the file's AC or the midpoint of ACv and ACd; EJC the midpoint of EL and EM (or an
//     EJC marker); SJC the midpoint of US and RS (the model's at its reference pose). A segment
//     whose points the file lacks takes the geometric mean of the others (noted).
//  2. Scaling (variants/anthropometric_scaling.hpp, per body): masses × M/M0, inertia × k s²,
//     every point fixed to a body × its factor, bodies re-placed so that the joints meet.
//  3. Joint centres and the scapula's shape: the SC joint's thorax point at the median measured
//     SC; the scapula's TS and AI at the subject's AC–TS–AI triangle (median over the frames,
//     laid onto the model's triangle frame), each contact point keeping its offset from its
//     landmark. GH centre: where the file has a GH marker, the scapula's GH landmark is set to its median
//     position in the scapula's AC–TS–AI triangle frame (origin AC, z from TS to AC, x normal
//     to the plane), and the humerus follows, provided the marker is a plausible scapula-fixed
//     centre: within 20 mm (gh_max_shift_m) of the scaled model's GH and scattering by at most
//     5 mm RMS in that frame. Otherwise (and without a GH marker) the scaled model's GH is kept, and the note
//     says why (no regression is applied).
//  4. The rib-cage ellipsoid refitted (geometry/ellipsoid_fit.hpp, the scaled ellipsoid as
//     start and prior) to where the scapula's contact points are over the trial: per frame, the
//     model's contact points carried by the measured AC–TS–AI triangle.
//  5. Muscles: L0, LTs and volume × the ratio of path lengths at the reference pose (the
//     model's rule, models/quental2012/README.md §6; F0 and PCSA unchanged).
//  6. Marker registration: an inverse-kinematics pass of the trial on the scaled model; every
//     measured marker that is not one of the landmarks that define the skeleton (IJ, SC, AC,
//     TS, AI, GH) and whose body is known (isbMarkerBodies, and ACv, ACd on the scapula) gets
//     its median position in that body's frame as a landmark (estimated landmarks such as AA,
//     EL, EM are replaced by the subject's own).
//  7. Muscles again: the working-range rule (muscles/working_range.hpp: l̃ within [0.65, 1.1])
//     over the subject's calibration motions — the model's own (default abduction, elbow range,
//     on the subject model) and the trial itself — so that no muscle the subject uses is
//     stretched into large passive forces by the motion it is analysed in.
//  8. Marker RMS (median over frames of the per-frame RMS of the fitted markers) of the base
//     model and of the subject model on the trial, with `marker_weights` (a rejected GH marker
//     is not fitted).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "geometry/ellipsoid_fit.hpp"
#include "motion/measured_input.hpp"
#include "motion/measured_motion.hpp"
#include "variants/model_document.hpp"

namespace girdle::subject {

struct SubjectFitOptions {
  std::string base_model = "quental2012";
  double body_mass_kg = 0.0;        // required (> 0)
  double base_body_mass_kg = 77.5;  // M0 of the base model (the analysis default)
  /// A GH marker farther than this from the scaled model's GH (in the scapula's AC-TS-AI
  /// frame) is not taken as the centre (step 3); a model's own joint centre, exactly fixed in
  /// the scapula but of another scapula's shape, may need more.
  double gh_max_shift_m = 0.020;
  motion::MarkerMotionOptions ik;  // for the inverse-kinematics passes
  EllipsoidFitOptions ellipsoid;
};

struct SegmentScale {
  std::string segment;
  std::vector<std::string> bodies;
  double factor = 1.0;
  std::string from;  // the distances used, or how it was filled in
  bool measured = false;
};

struct RegisteredMarker {
  std::string name, body;
  Vec3 p_B = Vec3::Zero();
  int frames = 0;
  bool replaced_estimate = false;
};

struct SubjectFit {
  explicit SubjectFit(variants::ModelDocument m) : model(std::move(m)) {}
  variants::ModelDocument model;
  std::vector<SegmentScale> scales;
  double mass_factor = 1.0;
  std::string gh_source;
  double gh_shift_mm = 0.0;
  double sc_shift_mm = 0.0;         // SC joint moved to the measured SC
  double scapula_reshape_mm = 0.0;  // largest move of TS or AI to the subject's triangle
  EllipsoidFit ellipsoid;           // in the ellipsoid's frame
  Vec3 ellipsoid_centre0 = Vec3::Zero(), ellipsoid_semi_axes0 = Vec3::Zero();
  std::vector<RegisteredMarker> registered;
  std::vector<std::string> muscles_adjusted;  // by the working-range rule, with l~ before and after
  double rms_before_mm = 0.0, rms_after_mm = 0.0;
  int frames_used = 0;
  std::vector<std::string> notes;                // every missing landmark and what was done instead
  std::map<std::string, double> marker_weights;  // to use for this subject's trials (e.g. GH 0)
};

SubjectFit fitSubject(const motion::MarkerTable& trial, const motion::MarkerTable* static_trial,
                      const SubjectFitOptions& options);

/// The model file text: a provenance header, then the document.
std::string subjectModelText(const SubjectFit& fit, const std::string& trial_source);

}  // namespace girdle::subject
