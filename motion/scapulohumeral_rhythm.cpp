#include "motion/scapulohumeral_rhythm.hpp"

#include "motion/euler_angles.hpp"

namespace girdle::motion {

GirdleAngles deGrootBrand2001(double plane_rad, double elevation_rad, const RhythmRest& rest) {
  const double hy = degrees(plane_rad);
  const double hz = degrees(elevation_rad);
  const Vec3& c0 = rest.clavicle_deg;
  const Vec3& s0 = rest.scapula_deg;
  GirdleAngles g;
  g.clavicle[0] = radians(-4.983 + 0.120 * hy - 0.242 * hz + 0.851 * c0[0]);
  g.clavicle[1] = radians(3.917 - 0.046 * hy + 0.123 * hz + 0.493 * c0[1]);
  g.clavicle[2] = radians(c0[2]);
  g.scapula[0] = radians(-1.203 + 0.140 * hy - 0.049 * hz + 0.901 * s0[0]);
  g.scapula[1] = radians(3.095 - 0.079 * hy + 0.396 * hz + 0.414 * s0[1]);
  g.scapula[2] = radians(0.659 - 0.028 * hy + 0.184 * hz + 0.886 * s0[2]);
  return g;
}

RhythmSlopes deGrootBrand2001Slopes() {
  return {Vec3(0.120, -0.046, 0.0), Vec3(-0.242, 0.123, 0.0), Vec3(0.140, -0.079, -0.028), Vec3(-0.049, 0.396, 0.184)};
}

}  // namespace girdle::motion
