// A model variant: a documented edit of a base model (and, for the rhythm and the hand load,
// of the motion), given as KEY=VALUE pairs (`girdle solve --set KEY=VALUE`, a YAML variant
// file, Python `solve(variant={...})`). docs/variants.md lists every key with its unit,
// range, default and source.
//
// Keys (units in the name):
//   weaken.SEG=factor            F0 (and PCSA, volume) of segment SEG × factor; 0 removes it
//   remove=SEG1,SEG2             the segments carry no force (as `--disable`)
//   hand_load_kg                 point mass held at the hand
//   height_m, body_mass_kg       anthropometric scaling (seed 002, Table I)
//   rhythm_scale                 scapular (girdle) contribution of the built-in motion × k
//   ahi_mm                       acromiohumeral interval (seed 002; definition in docs/variants.md)
//   head_radius_mm, head_offset_mm   anatomical prosthesis: humeral head radius and medial offset
//   rsa=grammont | none          reverse shoulder arthroplasty preset
//   rsa.medialise_mm, rsa.distalise_mm, rsa.glenosphere_radius_mm, rsa.cup_radius_mm,
//   rsa.cup_depth_mm, rsa.neck_shaft_deg    the reverse prosthesis' geometry
//
// Parsing checks each value on its own (a number, finite, within the key's range); check()
// checks the combination (e.g. the cup deeper than its radius, an anatomical head together
// with a reverse prosthesis). Every error is a VariantError whose message starts with the
// key: "variant key 'rsa.cup_depth_mm': must be in (0, 40] mm, got -3".
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#include "multibody/error.hpp"

namespace girdle::variants {

class VariantError : public Error {
 public:
  VariantError(std::string key, const std::string& problem);
  /// The key(s) the error is about ("rsa.cup_depth_mm", or "head_radius_mm, rsa").
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// The reverse prosthesis (all lengths in mm, angles in degrees). Defaults: the `grammont`
/// preset; sources and confidence in docs/variants.md §5.
struct ReverseArthroplastySpec {
  double medialise_mm = 20.0;           ///< COR moved medially (along −glenoid normal, scapula frame)
  double distalise_mm = 10.0;           ///< COR moved inferiorly (along −scapula y)
  double glenosphere_radius_mm = 18.0;  ///< 36 mm glenosphere
  double cup_radius_mm = 18.0;          ///< humeral cup's spherical radius (= glenosphere radius)
  double cup_depth_mm = 6.0;            ///< depth of the cup from its rim plane
  double neck_shaft_deg = 155.0;        ///< angle between the cup axis and the distal humeral shaft
};

struct VariantSpec {
  std::map<std::string, double> weaken;  ///< segment → F0 factor (0 = removed)
  std::vector<std::string> remove;       ///< removed segments
  std::optional<double> hand_load_kg;
  std::optional<double> height_m;
  std::optional<double> body_mass_kg;
  std::optional<double> rhythm_scale;
  std::optional<double> ahi_mm;
  std::optional<double> head_radius_mm;
  std::optional<double> head_offset_mm;
  std::optional<ReverseArthroplastySpec> rsa;
  /// Every KEY=VALUE in the order given (later ones override earlier ones), for the record.
  std::vector<std::pair<std::string, std::string>> assignments;

  bool empty() const { return assignments.empty(); }
  /// "rsa=grammont rsa.medialise_mm=25" (the effective assignments, in order).
  std::string describe() const;
  /// Segments that carry no force: remove= and weaken.SEG=0.
  std::vector<std::string> removedSegments() const;
};

/// Applies one assignment to `spec` (throws VariantError naming the key).
void setVariantKey(VariantSpec& spec, const std::string& key, const std::string& value);
/// "KEY=VALUE" → setVariantKey; a missing '=' is a VariantError naming the text.
void setVariantAssignment(VariantSpec& spec, const std::string& key_equals_value);
/// Reads a YAML variant file (a map; nested maps give dotted keys, `rsa: {medialise_mm: 25}`
/// is `rsa.medialise_mm=25`, and `preset: grammont` inside `rsa:` is `rsa=grammont`; a list
/// gives a comma-separated value) into `spec`. Errors name the file, line and key.
void readVariantFile(VariantSpec& spec, const std::string& path);
/// The assignments of `variant` as a flat key → value text map (Python's variant={...}).
void setVariantMap(VariantSpec& spec, const std::vector<std::pair<std::string, std::string>>& key_values);

/// Checks the combination of keys; throws VariantError naming the keys involved.
void check(const VariantSpec& spec);

/// The documented keys, for messages and docs ("weaken.SEG" stands for the family).
const std::vector<std::string>& variantKeys();
/// Each key with one line on what it sets and its accepted range (for `--help`), in the
/// order of variantKeys().
const std::vector<std::pair<std::string, std::string>>& variantKeyHelp();

}  // namespace girdle::variants
