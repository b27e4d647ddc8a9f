// The model file as an editable document: every variant edit works on the YAML tree of the
// base model (docs/model-format.md), and the edited tree is read back by the ordinary model
// reader, so a variant model passes exactly the checks a hand-written file passes (joints that
// meet at the reference pose, orthonormal axes, valid muscle paths and parameters).
//
// Points are in the frame of their body (m), as in the file. A point given in the file as a
// landmark name is not a number here: it follows its landmark.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

#include "multibody/euler_parameters.hpp"
#include "muscles/musculoskeletal_model.hpp"

namespace girdle::variants {

class ModelDocument {
 public:
  /// A built-in model's text or a model file (as loadMusculoskeletalModel takes them).
  static ModelDocument load(const std::string& path_or_name);
  ModelDocument(YAML::Node root, std::string source_name);

  YAML::Node& root() { return root_; }
  const YAML::Node& root() const { return root_; }
  const std::string& sourceName() const { return source_; }

  YAML::Node body(const std::string& name) const;  ///< throws std::runtime_error if absent
  bool hasLandmark(const std::string& body, const std::string& name) const;
  Vec3 landmark(const std::string& body, const std::string& name) const;
  void setLandmark(const std::string& body, const std::string& name, const Vec3& p_B);
  Vec3 position(const std::string& body) const;
  void setPosition(const std::string& body, const Vec3& r_G);
  /// R_GB: the file's axes as columns.
  Mat3 rotation(const std::string& body) const;
  /// The bodies of `skeleton` (read from this document) at the document's poses: the file's
  /// positions and axes as they are, with unit Euler parameters so that path code
  /// (geometry/body_poses.hpp) takes the axes without re-normalising them.
  std::vector<BodyFrame> bodyFrames(const Model& skeleton) const;

  /// A joint side's point in its body frame (a landmark name or a vector in the file).
  Vec3 jointPoint(const YAML::Node& joint, const std::string& key) const;

  /// Every numeric point fixed to a body: landmarks, muscle path points and obstacle centres,
  /// and ellipsoid centres. `fn(body, point)` may change the point.
  void forEachPoint(const std::function<void(const std::string& body, Vec3& p_B)>& fn);
  /// Every obstacle (double cylinders give two): fn(segment, body, centre_B, |radius|); fn may
  /// change centre and radius (the sign of the diameter, the wrapping sense, is kept).
  void forEachObstacle(const std::function<void(const std::string& segment, const std::string& body, Vec3& centre_B,
                                                double& radius)>& fn);

  /// Re-places every body of the tree at the reference pose so that each joint's two sides
  /// meet again after body-frame points changed (`before`: the document before the edit):
  /// bodies are visited from the root through the joints; a child moves by its parent's
  /// displacement plus the change of the joint's points, so an unchanged joint leaves its
  /// child in place; a weld keeps the child's offset from the parent times `weld_scale(child)`.
  /// Orientations are kept.
  void replaceBodies(const ModelDocument& before, const std::function<double(const std::string& child)>& weld_scale);

  /// A deep copy (YAML nodes are shared references otherwise).
  ModelDocument clone() const { return ModelDocument(YAML::Clone(root_), source_); }
  /// A deep copy of the bodies and joints only: what `replaceBodies` reads of its `before`
  /// (the muscles are most of the document, and a clone costs about as much as a parse).
  ModelDocument cloneSkeleton() const;

  std::string emit() const;
  /// Reads the edited document back (model reader: all its checks).
  MusculoskeletalModel build() const;
  /// The model as loaded, before any edit (the variant's base, without a second parse).
  MusculoskeletalModel buildUnedited() const;

 private:
  YAML::Node root_;
  std::string source_;
};

Vec3 readVec3(const YAML::Node& n);
void writeVec3(YAML::Node n, const Vec3& v);

}  // namespace girdle::variants
