// Rotator-cuff deficiency and muscle weakness: weaken.SEG=factor multiplies the segment's F0
// by the factor, and its PCSA and volume with it (a weaker muscle is a thinner one: the
// energy objective's stress term F_CE/PCSA stays that of the same fibres), keeping L0, LTs and
// the path. factor 0 and remove=SEG remove the segment: it carries no force, active or passive
// (AnalysisOptions::disabled_segments), and keeps its place, with zeros, in every result so
// that intact and deficient runs line up.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "muscles/musculoskeletal_model.hpp"

namespace girdle::variants {

/// F0, PCSA and volume × factor for every factor > 0; unknown segment names are an error
/// naming the key (weaken.SEG or remove).
MusculoskeletalModel weakenSegments(const MusculoskeletalModel& model, const std::map<std::string, double>& factors,
                                    const std::vector<std::string>& removed);

}  // namespace girdle::variants
