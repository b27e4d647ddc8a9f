// The YAML spelling of a muscle path's elements (docs/model-format.md): the `type` names and
// the field names of the fixed points and of every obstacle type, written once for the model
// reader (io/model_reader.cpp) and for the variant edits that read and change obstacles in
// the model document (variants/).
//
// Every alternative of PathElement (geometry/path_definition.hpp) has a PathElementSchema:
// a new obstacle type without one does not compile (pathElementKinds instantiates them all).
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "geometry/path_definition.hpp"

namespace girdle::schema {

// Field names; const char* so that they index yaml-cpp nodes as they are.
inline constexpr const char* kType = "type";
inline constexpr const char* kBody = "body";
inline constexpr const char* kPoint = "point";  ///< a fixed point: [x, y, z] or a landmark name
inline constexpr const char* kCentre = "centre_m";
inline constexpr const char* kAxes = "axes";
inline constexpr const char* kDiameter = "diameter_m";
/// A double cylinder's two cylinders, in wrapping order (DoubleCylinderObstacle::first, second).
inline constexpr std::array<const char*, 2> kCylinderParts = {"first", "second"};
/// The fields of each of them (a cylinder without its own `type`).
inline const std::vector<std::string_view> kCylinderPartKeys = {kBody, kCentre, kAxes, kDiameter};

inline constexpr const char* kOrigin = "origin";
inline constexpr const char* kVia = "via";
inline constexpr const char* kInsertion = "insertion";

/// kinds: the `type` values of the element; keys: every field it may have.
template <class Element>
struct PathElementSchema;

template <>
struct PathElementSchema<FixedPoint> {
  static constexpr std::array<std::string_view, 3> kinds = {kOrigin, kVia, kInsertion};
  static inline const std::vector<std::string_view> keys = {kType, kBody, kPoint};
};
template <>
struct PathElementSchema<SphereObstacle> {
  static constexpr std::array<std::string_view, 1> kinds = {"sphere"};
  static inline const std::vector<std::string_view> keys = {kType, kBody, kCentre, kDiameter};
};
template <>
struct PathElementSchema<CylinderObstacle> {
  static constexpr std::array<std::string_view, 1> kinds = {"cylinder"};
  static inline const std::vector<std::string_view> keys = {kType, kBody, kCentre, kAxes, kDiameter};
};
template <>
struct PathElementSchema<DoubleCylinderObstacle> {
  static constexpr std::array<std::string_view, 1> kinds = {"double_cylinder"};
  static inline const std::vector<std::string_view> keys = {kType, kCylinderParts[0], kCylinderParts[1]};
};
template <>
struct PathElementSchema<StubObstacle> {
  static constexpr std::array<std::string_view, 1> kinds = {"stub"};
  static inline const std::vector<std::string_view> keys = {kType, kBody, kCentre, kAxes, kDiameter};
};

/// The `type` of an obstacle (one spelling).
template <class Obstacle>
constexpr std::string_view kindName() {
  static_assert(PathElementSchema<Obstacle>::kinds.size() == 1);
  return PathElementSchema<Obstacle>::kinds[0];
}

/// Every `type` value, in PathElement's order: origin, via, insertion, sphere, ...
std::vector<std::string_view> pathElementKinds();

/// A default element of the alternative spelled `kind`, for the reader to fill; nullopt for
/// an unknown kind.
std::optional<PathElement> pathElementOfKind(std::string_view kind);

}  // namespace girdle::schema
