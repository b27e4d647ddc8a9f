#include "variants/muscle_strength.hpp"

#include "variants/variant_spec.hpp"

namespace girdle::variants {

MusculoskeletalModel weakenSegments(const MusculoskeletalModel& model, const std::map<std::string, double>& factors,
                                    const std::vector<std::string>& removed) {
  for (const std::string& s : removed)
    if (!model.findSegment(s))
      throw VariantError("remove", "model " + model.name() + " has no muscle segment '" + s + "'");
  std::vector<MuscleSegment> segs = model.segments();
  for (const auto& [name, f] : factors) {
    const auto i = model.findSegment(name);
    if (!i) throw VariantError("weaken." + name, "model " + model.name() + " has no muscle segment '" + name + "'");
    if (f == 0.0) continue;  // removed: see removedSegments()
    MuscleParameters& p = segs[static_cast<std::size_t>(*i)].parameters;
    p.max_isometric_force *= f;
    p.pcsa *= f;
    p.volume *= f;
  }
  return MusculoskeletalModel(model.skeleton(), std::move(segs));
}

}  // namespace girdle::variants
