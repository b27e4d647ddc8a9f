// The de Groot & Brand (2001) scapulohumeral rhythm: clavicle and scapula orientation as
// linear functions of the humerus orientation.
//
// Reference. J.H. de Groot, R. Brand (2001), A three-dimensional regression model of the
// shoulder rhythm, Clin Biomech 16:735–743; coefficients as coded in DAS3
// `estimate_shoulder_angles.m` (shared/reference/scapulohumeral-rhythm.md §7.1). In degrees,
// with H = thoracohumeral Y-Z-Y angles (Hy plane of elevation, Hz elevation) and C, S the
// clavicle and scapula Y-Z-X angles, all in the DSEM thorax frame (euler_angles.hpp):
//     Cy = −4.983 + 0.120 Hy − 0.242 Hz + 0.851 C0y        clavicle protraction
//     Cz =  3.917 − 0.046 Hy + 0.123 Hz + 0.493 C0z        clavicle elevation
//     Sy = −1.203 + 0.140 Hy − 0.049 Hz + 0.901 S0y        scapula protraction
//     Sz =  3.095 − 0.079 Hy + 0.396 Hz + 0.414 S0z        scapula lateral (upward) rotation
//     Sx =  0.659 − 0.028 Hy + 0.184 Hz + 0.886 S0x        scapula tilt
// C0, S0: the subject's resting orientation; by default the DSEM averages
// C0 = (−28.573, 11.680, 7.482)°, S0 = (32.047, 10.669, −10.320)°. The clavicle's axial
// rotation is not regressed. The regression is linear in Hy at every elevation, although
// the plane of elevation is undefined with the arm hanging; the scapula's lateral rotation
// rises by 0.396° per degree of humeral elevation (about 1 : 2.5, close to Inman's 1 : 2).
//
// Everything here is in radians; the coefficients are applied in degrees internally.
#pragma once

#include "multibody/euler_parameters.hpp"

namespace girdle::motion {

struct RhythmRest {
  Vec3 clavicle_deg{-28.573, 11.680, 7.482};  // C0 (y, z, x)
  Vec3 scapula_deg{32.047, 10.669, -10.320};  // S0 (y, z, x)
};

/// Clavicle and scapula angles predicted by the regression (rad, sequence order a, b, c:
/// Y, Z, X). The clavicle's third angle is the rest value C0x (not regressed).
struct GirdleAngles {
  Vec3 clavicle = Vec3::Zero();
  Vec3 scapula = Vec3::Zero();
};

GirdleAngles deGrootBrand2001(double plane_rad, double elevation_rad, const RhythmRest& rest = {});

/// ∂(girdle angles)/∂(plane, elevation): the regression's slopes (dimensionless).
struct RhythmSlopes {
  Vec3 clavicle_d_plane, clavicle_d_elevation, scapula_d_plane, scapula_d_elevation;
};
RhythmSlopes deGrootBrand2001Slopes();

}  // namespace girdle::motion
