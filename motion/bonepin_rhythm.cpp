#include "motion/bonepin_rhythm.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "motion/euler_angles.hpp"

namespace girdle::motion {

namespace {

// Ludewig et al. (2009) group means (deg), [plane][angle][sample]: planes frontal, scapular,
// sagittal; angles SC y, x, z (files SC_protraction, SC_elevation, SC_rotation) and ST y, x, z
// (ST_protraction, ST_medRotation, ST_tilt); samples at 30°, 35°, …, 120° of elevation.
constexpr double kMeansDeg[Ludewig2009Rhythm::kPlanes][Ludewig2009Rhythm::kAngles][Ludewig2009Rhythm::kSamples] = {
    {
        // Frontal
        {-31.3, -32.5, -33.5, -34.7, -35.7, -36.5, -37.3, -37.9, -38.5, -39.1, -39.6, -40.1, -40.6, -41.5, -42, -42.6,
         -43, -43.4, -44},  // SC_protraction
        {-14.3, -14.7, -15.2, -15.7, -16.1, -16.5, -16.8, -17.1, -17.3, -17.5, -17.7, -17.9, -18.1, -19.1, -19.1, -19.2,
         -19.3, -19.4, -19.5},  // SC_elevation
        {3.1, 4, 4.9, 5.9, 6.9, 7.7, 8.6, 9.6, 10.7, 11.8, 13, 14.4, 15.8, 16.6, 18.2, 19.9, 21.5, 23.1,
         24.8},  // SC_rotation
        {31.2, 31.2, 31, 30.9, 30.8, 30.6, 30.5, 30.5, 30.5, 30.6, 30.6, 30.6, 30.8, 30.5, 30.5, 30.6, 30.8, 30.8,
         30.6},  // ST_protraction
        {-15.6, -17.5, -19.2, -21.1, -22.9, -24.7, -26.5, -28.2, -29.9, -31.5, -33.1, -34.8, -36.5, -38.3, -40, -41.7,
         -43.4, -44.9, -46.4},  // ST_medRotation
        {-10.2, -9.5, -8.8, -8.1, -7.4, -6.7, -6.1, -5.5, -4.8, -4.2, -3.5, -2.8, -2.1, -0.6, 0.2, 1.1, 2.1, 2.9,
         3.8},  // ST_tilt
    },
    {
        // Scapular
        {-24.6, -25.3, -26.1, -26.9, -27.6, -28.3, -29, -29.6, -30.1, -30.6, -31.1, -31.6, -32, -32.4, -32.8, -33.2,
         -33.8, -34.4, -36.3},  // SC_protraction
        {-11.5, -12.2, -12.7, -13.2, -13.6, -14, -14.4, -14.7, -15, -15.2, -15.4, -15.5, -15.5, -15.7, -15.8, -15.8,
         -15.8, -15.8, -16.9},  // SC_elevation
        {1.9, 2.6, 3.6, 4.7, 5.8, 7, 8.2, 9.4, 10.5, 11.6, 12.8, 14, 15.2, 16.5, 17.9, 19.5, 21.2, 22.9,
         24.3},  // SC_rotation
        {38.5, 38.6, 38.7, 38.7, 38.7, 38.7, 38.8, 38.8, 38.9, 38.9, 39, 39, 39, 39.1, 39.1, 39.1, 38.9, 38.6,
         37.2},  // ST_protraction
        {-15.5, -17.3, -19.1, -20.9, -22.7, -24.3, -26, -27.5, -29, -30.5, -31.8, -33.1, -34.4, -35.7, -37.1, -38.6,
         -40.1, -41.6, -43.5},  // ST_medRotation
        {-11.2, -10.5, -9.8, -9, -8.3, -7.5, -6.8, -6.1, -5.5, -4.9, -4.2, -3.6, -2.8, -2.2, -1.5, -0.7, 0.2, 1.3,
         2.7},  // ST_tilt
    },
    {
        // Sagittal
        {-20.4, -20.8, -21.3, -21.6, -21.9, -22.3, -22.7, -23.1, -23.4, -23.8, -24.1, -24.5, -24.8, -25.3, -25.9, -26.6,
         -27.6, -29.6, -31.7},  // SC_protraction
        {-10.1, -10.3, -10.5, -10.8, -11.2, -11.6, -12, -12.2, -12.5, -12.7, -13, -13.2, -13.5, -13.7, -14, -14.1,
         -14.2, -15.1, -14.5},  // SC_elevation
        {0, 0.9, 1.9, 2.8, 4, 5.3, 6.6, 7.8, 9, 10.2, 11.5, 12.8, 14.1, 15.5, 17.1, 19, 21.1, 22.8, 25},  // SC_rotation
        {44.3, 44.8, 45.2, 45.6, 46.1, 46.5, 46.7, 47, 47.2, 47.4, 47.5, 47.7, 47.8, 47.9, 47.7, 47.4, 46.8, 45.2,
         43.5},  // ST_protraction
        {-15.1, -16.6, -18.1, -19.6, -21.3, -22.9, -24.4, -25.9, -27.3, -28.7, -30.1, -31.4, -32.9, -34.3, -35.9, -37.4,
         -39.1, -41, -43.3},  // ST_medRotation
        {-10.4, -9.6, -8.7, -8, -7.2, -6.5, -5.7, -5, -4.3, -3.6, -2.8, -2.1, -1.4, -0.6, 0.2, 1.1, 2.1, 4,
         5.4},  // ST_tilt
    },
};

// The glenohumeral means (deg), [plane][angle][sample]: X-Z-Y of scapula → humerus as the data
// (GH_abduction, GH_flexion, GH_rotation); only used to give the humerus's axial rotation.
constexpr double kGlenohumeralDeg[Ludewig2009Rhythm::kPlanes][3][Ludewig2009Rhythm::kSamples] = {
    {
        // Frontal
        {-8.6, -12, -15.5, -18.9, -22.5, -26, -29.7, -33.6, -37.4, -41.4, -45.4, -49.2, -53.1, -56.9, -60.6, -64.1,
         -67.7, -71.1, -74.3},  // GH_abduction
        {-7.3, -9.2, -11, -12.6, -14, -15.2, -16.2, -17, -17.6, -18, -18.2, -18.2, -17.9, -17.2, -16.2, -15, -13.4,
         -11.5, -8.8},  // GH_flexion
        {-62.7, -63.6, -64.2, -64.4, -64.2, -63.7, -63.2, -62.5, -61.8, -60.8, -59.9, -58.9, -58.1, -58.6, -57.9, -57.3,
         -57, -57.1, -57.5},  // GH_rotation
    },
    {
        // Scapular
        {-14.1, -17.6, -20.8, -24.1, -27.4, -30.8, -34.3, -37.8, -41.2, -44.9, -48.6, -52.3, -56, -59.8, -63.5, -66.9,
         -70.3, -73.8, -76.8},                                                                      // GH_abduction
        {5.9, 6, 6, 6.1, 6.1, 6.1, 6.2, 6.1, 6.1, 5.9, 5.8, 5.8, 5.6, 5.5, 5.2, 4.9, 4.9, 5, 4.7},  // GH_flexion
        {-45.7, -47, -48.1, -49.1, -50.1, -51, -51.8, -52.7, -53.4, -54.1, -54.7, -55.3, -56, -56.6, -57.3, -57.9,
         -58.5, -59.3, -60.2},  // GH_rotation
    },
    {
        // Sagittal
        {-12.4, -15.6, -19.1, -22.5, -26.1, -29.9, -33.7, -37.6, -41.6, -45.8, -50, -54.1, -58.2, -62.1, -65.9, -69.4,
         -72.8, -75.6, -77.7},  // GH_abduction
        {22.4, 24.1, 25.6, 27, 28.1, 29, 29.7, 30.2, 30.6, 30.8, 30.7, 30.4, 29.7, 29, 28.1, 26.8, 25.3, 24,
         21.4},  // GH_flexion
        {-23.1, -25.6, -28.2, -30.5, -32.9, -35.2, -37.7, -40, -42.4, -45, -47.5, -50, -52.4, -54.7, -57, -59.1, -61.1,
         -63.4, -63.8},  // GH_rotation
    },
};

constexpr double kPlaneDeg[Ludewig2009Rhythm::kPlanes] = {0.0, Ludewig2009Rhythm::kScapularPlaneDeg, 90.0};
constexpr double kMidDeg = 75.0, kHalfRangeDeg = 45.0;  // the cubics' variable x = (e − 75°)/45° ∈ [−1, 1]

double cubicValue(const Eigen::Vector4d& c, double x) { return c[0] + x * (c[1] + x * (c[2] + x * c[3])); }
double cubicSlope(const Eigen::Vector4d& c, double x) { return c[1] + x * (2.0 * c[2] + 3.0 * x * c[3]); }
double cubicCurvature(const Eigen::Vector4d& c, double x) { return 2.0 * c[2] + 6.0 * x * c[3]; }

}  // namespace

double Ludewig2009Rhythm::publishedDeg(int plane, int angle, int k) { return kMeansDeg[plane][angle][k]; }

Ludewig2009Rhythm::Ludewig2009Rhythm() {
  Eigen::Matrix<double, kSamples, 4> X;
  for (int k = 0; k < kSamples; ++k) {
    const double x = (kFirstElevationDeg + kElevationStepDeg * k - kMidDeg) / kHalfRangeDeg;
    X.row(k) << 1.0, x, x * x, x * x * x;
  }
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, kSamples, 4>> qr(X);
  for (int p = 0; p < kPlanes; ++p) {
    for (int a = 0; a < kAngles; ++a)
      cubic_[p][a] = qr.solve(Eigen::Map<const Eigen::Matrix<double, kSamples, 1>>(kMeansDeg[p][a]));
    // The humerus in the thorax, R_TH = R_ST(Y-X-Z) R_GH(X-Z-Y), and its ISB axial rotation.
    Eigen::Matrix<double, kSamples, 1> axial;
    for (int k = 0; k < kSamples; ++k) {
      const Mat3 R_TS = eulerMatrix(EulerSequence::kYXZ, Vec3(radians(kMeansDeg[p][3][k]), radians(kMeansDeg[p][4][k]),
                                                              radians(kMeansDeg[p][5][k])));
      const Mat3 R_SH = axisRotation(0, radians(kGlenohumeralDeg[p][0][k])) *
                        axisRotation(2, radians(kGlenohumeralDeg[p][1][k])) *
                        axisRotation(1, radians(kGlenohumeralDeg[p][2][k]));
      axial[k] = degrees(eulerAngles(EulerSequence::kYXY, R_TS * R_SH)[2]);
    }
    cubic_[p][kHumerusAxialCurve] = qr.solve(axial);
  }
}

double Ludewig2009Rhythm::curveDeg(int curve, double plane_rad, double elevation_rad) const {
  const auto at_elevation = [x = (degrees(elevation_rad) - kMidDeg) / kHalfRangeDeg](const Eigen::Vector4d& c) {
    if (x >= -1.0 && x <= 1.0) return cubicValue(c, x);
    const double end = x < -1.0 ? -1.0 : 1.0, d = x - end;
    return cubicValue(c, end) + cubicSlope(c, end) * d + 0.5 * cubicCurvature(c, end) * d * d;
  };
  const double plane_deg = std::clamp(degrees(plane_rad), kPlaneDeg[0], kPlaneDeg[kPlanes - 1]);
  const int lo = plane_deg <= kPlaneDeg[1] ? 0 : 1;
  const double w = (plane_deg - kPlaneDeg[lo]) / (kPlaneDeg[lo + 1] - kPlaneDeg[lo]);
  return (1.0 - w) * at_elevation(cubic_[lo][curve]) + w * at_elevation(cubic_[lo + 1][curve]);
}

double Ludewig2009Rhythm::humerusAxial(double plane_rad, double elevation_rad) const {
  return radians(curveDeg(kHumerusAxialCurve, plane_rad, elevation_rad));
}

IsbGirdleAngles Ludewig2009Rhythm::at(double plane_rad, double elevation_rad) const {
  IsbGirdleAngles out;
  for (int a = 0; a < 3; ++a) {
    out.sc[a] = radians(curveDeg(a, plane_rad, elevation_rad));
    out.st[a] = radians(curveDeg(3 + a, plane_rad, elevation_rad));
  }
  return out;
}

}  // namespace girdle::motion
