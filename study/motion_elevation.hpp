// The humeral (thoracohumeral) elevation of each frame of a study's motion, for outputs asked
// "at 30°, 50°, 70°, 90° of elevation" (seed 002). It is taken from the base model and motion
// once, at plan time: the abduction prescribes the humerus against the thorax, so variants of
// anthropometry, rhythm or the joint change the girdle's share of it, not the elevation itself.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace girdle::study {

struct ElevationCurve {
  std::vector<double> time_s, elevation_deg;
  /// The time at which the elevation first reaches `deg` (linear between frames), or nullopt
  /// if the motion never reaches it.
  std::optional<double> timeAt(double deg) const;
};

/// "abduction" or a motion file, with the model (built-in name or path). Throws the motion's
/// or model's error; nullopt if the model is not a shoulder the angles can be computed for.
std::optional<ElevationCurve> humeralElevation(const std::string& model, const std::string& motion);

}  // namespace girdle::study
