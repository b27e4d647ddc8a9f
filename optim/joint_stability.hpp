// Joint-stability geometry of the sharing problem: the glenoid frame, the glenohumeral
// stability polygon (Lippitt & Matsen 1993, as used by Dickerson 2007 and Quental 2012,
// Fig. 5) and the scapulothoracic compression of a point-on-ellipsoid contact.
// Nothing here knows the optimiser: these are the rows the sharing problem adds
// (stability_constraints.hpp) and the margins the post-processing reports.
//
// Theory (docs/sharing-problem.md §4, docs/conventions.md §3–5).
//
// Glenohumeral reaction. The GH joint is a spherical joint with 3 velocity-space rows,
// Φ = r_A + A_A s'_A − r_B − A_B s'_B (global components). The generalised force it applies
// to body X is −Φ_{k,X}ᵀ λ, so its force on body B is +λ and on body A −λ (global frame).
// The force of the glenoid on the humerus is therefore
//     R = σ λ_GH,   σ = +1 if the humerus is body B (the child: the Quental model), −1 if A.
// The load of the humeral head on the glenoid is L = −R.
//
// Glenoid frame (global components, one per frame since the scapula moves):
//   n   unit normal of the glenoid plane pointing from the glenoid towards the humeral head;
//   e0  the 0° direction: superior, in the glenoid plane (e0 is made ⟂ n and unit here);
//   e90 = sense · (n × e0): the angle θ increases right-handedly about n for sense = +1.
// For a right shoulder in the ISB thorax frame (n ≈ +Z lateral, e0 ≈ +Y superior),
// n × e0 ≈ −X: with sense = +1, 90° is posterior and 270° anterior. The reference could
// not say which of 90°/270° is anterior; their ratios differ by 1 % (29 % vs 30 %).
// 180° is inferior.
//
// Compression c = R·n = −L·n (N, > 0 when the head presses into the glenoid). The shear is
// the tangential part of the load on the glenoid, s = L − (L·n) n: the direction in which
// the head is pushed, i.e. the direction of possible dislocation, which is what a
// directional stability ratio (maximal shear in direction θ per unit compression) refers to.
// The ratio vector x = s/c has components (x·e0, x·e90) in the glenoid plane.
//
// Stability polygon. The 8 limits r_d at θ_d = 45° d (d = 0…7) are the vertices
// V_d = r_d (cos θ_d, sin θ_d) of a polygon in the ratio plane; between two directions the
// limit is interpolated linearly along the chord V_d V_{d+1}. With the Lippitt & Matsen
// ratios the polygon is convex (checked in the constructor for any ratios given), and
// the admissible set {x : τ_d·x ≤ th_d, d = 0…7} is that polygon, with τ_d the outward unit
// normal of edge d and th_d > 0 its distance from the origin. Multiplying by c ≥ 0 gives
// rows that are linear in λ:
//     τ_d·s − th_d c ≤ 0   ⟺   −σ (τ_d + th_d n)·λ_GH ≤ 0        (τ_d in 3-D: τx e0 + τy e90)
//     compression:  c ≥ c_min  ⟺   −σ n·λ_GH ≤ −c_min.
// (The polygon rows alone already imply c ≥ 0, since the τ_d positively span the plane.)
// The chords lie inside the curve r(θ) interpolated in angle, so the polygon is slightly
// conservative between the 8 measured directions.
//
// Scapulothoracic contact. The point-on-ellipsoid constraint has one multiplier λ_ST; the
// reaction on the scapula is −λ ρ A M d, along the outward normal of the rib-cage ellipsoid,
// of magnitude |λ| ρ|A M d|. λ < 0 means compression (admissible). With the force per unit
// multiplier s = ρ |M d| (N per unit λ, from the builder at each frame) the compression is
//     N = −s λ   (N)   and the constraint N ≥ N_min is the bound λ ≤ −N_min / s.
//
// Components for comparison with instrumented implants. The OrthoLoad / Bergmann shoulder
// implants report the GH contact force in a right-handed glenoid frame X forward, Y up, Z
// lateral; in their data compression appears as Fz < 0 (reference/invivo-orthoload-s8r: about
// −1300 N at the peak), i.e. the vector points medially, into the glenoid: it is the load of
// the head on the glenoid, L = −R. The state gives L in (e90, e0, n) = (X anterior, Y superior,
// Z lateral) of the reporting frame (the spec's `glenoid`, or `reporting_glenoid` when set: the
// scapula's glenoid frame under a reverse prosthesis, whose `glenoid` is the cup frame), so
// Z = −c for the anatomical joint, and the angle of L from the inward normal −n (0° = pure
// compression, 90° = pure shear; atan(|s|/c) while compressed).
//
// Units: forces N; ratios dimensionless; angles in rad inside, _deg at the edges.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "multibody/euler_parameters.hpp"

namespace girdle {

/// Lippitt & Matsen (1993) directional shear/compression limits at 0°, 45°, …, 315°
/// (reference/quental2012/gh_stability.csv; paper Fig. 5).
inline constexpr std::array<double, 8> kLippittMatsenRatios = {0.51, 0.33, 0.29, 0.40, 0.56, 0.43, 0.30, 0.35};

/// The glenoid plane at one frame, global components (see the header comment).
struct GlenoidFrame {
  Vec3 normal_G = Vec3::UnitZ();          ///< n: from the glenoid towards the humeral head
  Vec3 zero_direction_G = Vec3::UnitY();  ///< e0: 0° (superior); made ⟂ n and unit
  int sense = +1;                         ///< +1: θ right-handed about n; −1: the reverse

  /// Orthonormalised frame; throws std::invalid_argument if n is zero/non-finite, e0 is
  /// parallel to n, or sense is not ±1.
  GlenoidFrame orthonormalised() const;
  /// e90 = sense · (n × e0) (of the orthonormalised frame).
  Vec3 ninetyDirection_G() const;
  /// The unit direction at angle θ in the glenoid plane: cos θ e0 + sin θ e90.
  Vec3 direction_G(double theta_rad) const;
};

/// The convex polygon of admissible shear/compression ratios in the glenoid plane.
class StabilityPolygon {
 public:
  /// Vertices r_d at θ_d = 45° d. Throws std::invalid_argument if a ratio is not positive
  /// and finite or the polygon is not strictly convex.
  explicit StabilityPolygon(const std::array<double, 8>& ratios = kLippittMatsenRatios);

  const std::array<double, 8>& ratios() const { return ratios_; }
  /// Outward unit normal (in (e0, e90) components) of edge d, from vertex d to d+1.
  const Eigen::Vector2d& edgeNormal(int d) const { return normals_.at(d); }
  /// Distance th_d of edge d from the origin (ratio units).
  double edgeDistance(int d) const { return distances_.at(d); }
  /// The polygon's radius in direction θ: the admissible ratio limit interpolated along
  /// the chords.
  double limitAt(double theta_rad) const;
  /// min_d (th_d − τ_d·x): > 0 inside, 0 on the boundary, < 0 outside (ratio units).
  double margin(const Eigen::Vector2d& ratio) const;
  /// The edge that attains the margin.
  int closestEdge(const Eigen::Vector2d& ratio) const;

 private:
  std::array<double, 8> ratios_;
  std::array<Eigen::Vector2d, 8> normals_;
  std::array<double, 8> distances_;
};

/// The reverse (inverted) glenohumeral joint of a reverse shoulder arthroplasty: the concave
/// member is the humeral cup, so the admissible set is a cone fixed to the humerus about the
/// cup axis (reference/validation-data.md §8, docs/variants.md §5). For a spherical cup of
/// radius R and depth d (from its rim plane) the rim is seen from the centre of rotation at
/// θ = arccos(1 − d/R); the joint force on the humerus must stay within θ of the axis that
/// points from the cup opening into the cup (−cup_axis), i.e. shear/compression ≤ tan θ.
struct ReverseGlenohumeralStability {
  std::string humerus_body = "Humerus";
  Vec3 cup_axis_B = Vec3::UnitY();  ///< unit, humerus frame: out of the cup opening, towards the glenosphere
  double half_angle_rad = 0.0;      ///< θ_cup, in (0, π/2]
};

/// θ_cup = arccos(1 − d/R) (rad); throws std::invalid_argument unless 0 < d ≤ R.
double cupRimHalfAngle(double cup_radius, double cup_depth);
/// The regular octagon inscribed in the circle of radius tan θ: the linear rows of the cone
/// (8 directions, like the anatomical polygon). Between the vertices it is conservative by at
/// most 1 − cos 22.5° = 7.6 % of the limit ratio.
StabilityPolygon reverseConePolygon(double half_angle_rad);

/// Where the GH multipliers sit and how to read them.
struct GlenohumeralStabilitySpec {
  std::string name = "GH";
  int multiplier_offset = -1;   ///< first of the 3 GH multipliers within λ (row offset of the joint in Φ_v)
  double reaction_sign = +1.0;  ///< σ: force of the glenoid on the humerus = σ λ_GH
  GlenoidFrame glenoid{};
  /// The frame of the reported load components (GlenohumeralState::load_on_glenoid_N);
  /// empty: `glenoid`. Set when `glenoid` is not the scapula's glenoid (a reverse prosthesis).
  std::optional<GlenoidFrame> reporting_glenoid;
  StabilityPolygon polygon{};
  double min_compression_N = 0.0;  ///< c ≥ this (N)
};

/// σ for a spherical GH joint: +1 if the humerus is the joint's body B (child), −1 if A.
double glenohumeralReactionSign(bool humerus_is_body_b);

/// The GH force at one frame seen in the glenoid frame.
struct GlenohumeralState {
  Vec3 force_on_humerus_G = Vec3::Zero();           ///< R = σ λ_GH (N)
  double compression_N = 0.0;                       ///< c = R·n
  double shear_N = 0.0;                             ///< |s|
  Eigen::Vector2d ratio = Eigen::Vector2d::Zero();  ///< s/c in (e0, e90) components
  double ratio_magnitude = 0.0;                     ///< |s|/c
  double direction_deg = 0.0;                       ///< θ of s in [0, 360) (0 when s = 0)
  double limit_ratio = 0.0;                         ///< polygon radius in that direction
  double margin = 0.0;                              ///< polygon margin of s/c (> 0 inside); −∞ if c ≤ 0
  double utilisation = 0.0;                         ///< |s/c| / limit (≤ 1 admissible); +∞ if c ≤ 0
  /// L = −R in the reporting frame: (L·e90, L·e0, L·n) = (X anterior, Y superior, Z lateral)
  /// for the anatomical glenoid (N), as the OrthoLoad implants report the contact force.
  Vec3 load_on_glenoid_N = Vec3::Zero();
  /// Angle between L and the inward normal −n of the reporting frame, in [0, 180] (0 when L = 0).
  double load_angle_from_normal_deg = 0.0;
};

/// Evaluates the GH force of multipliers λ (the whole λ vector of the frame).
GlenohumeralState glenohumeralState(const GlenohumeralStabilitySpec& spec,
                                    const Eigen::Ref<const Eigen::VectorXd>& lambda);

/// One scapulothoracic contact point (a point-on-ellipsoid constraint).
struct ScapulothoracicContactSpec {
  std::string name = "ST";
  int multiplier_row = -1;                 ///< its multiplier within λ (row offset in Φ_v)
  double force_per_unit_multiplier = 1.0;  ///< s = ρ|M d| > 0: |reaction| = s |λ| (N per unit λ)
  double min_compression_N = 0.0;          ///< N ≥ this
};

/// Compression N = −s λ (N; > 0 admissible).
inline double scapulothoracicCompression(const ScapulothoracicContactSpec& spec, double lambda) {
  return -spec.force_per_unit_multiplier * lambda;
}

}  // namespace girdle
