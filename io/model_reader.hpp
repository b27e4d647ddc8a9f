// Reading a girdle model file (YAML) into an immutable Model.
//
// The format is specified in docs/model-format.md. In short, a file describes bodies (mass,
// inertia about the centre of mass, reference pose: position of the centre of mass and the
// body axes as unit vectors in the global frame, landmarks in the body frame), joints
// (spherical, revolute, weld) and contacts (a body point on an ellipsoid of another body).
// Units are SI (m, kg, kg m², m/s²); keys that carry a unit say so (`mass_kg`, `position_m`).
//
// Frames. The global frame G is the model's ground. A body frame B has its origin at the
// body's centre of mass; its axes x, y, z are given in G and are the columns of R_GB, so a
// landmark p_B maps to the global frame as p_G = r_GB_G + R_GB p_B (the convention of
// Quental et al. 2012, Table 3; see models/quental2012/README.md).
//
// Errors. Every problem in a file — YAML syntax, a missing or unknown key, a value of the
// wrong type or length, a non-finite number, an unknown body or landmark, axes that are
// not orthonormal, a negative mass, a duplicate name, a joint whose two sides do not meet
// at the reference pose — is reported as a girdle::ModelError that names the element
// ("body Scapula", "joint GH"), the field ("mass_kg", "axes.y", "child_point") and the
// 1-based line in the source. Nothing else escapes these functions, and no malformed
// value is replaced by a default.
//
// Muscles. A file may also hold a `muscles:` list (docs/model-format.md §6): per segment its
// muscle (group) name, Hill parameters and obstacle-set path. readMusculoskeletalModel*
// returns the skeleton with its segments; readModel* returns the skeleton alone, but still
// reads and checks the muscles, so that a broken muscle entry is never silently ignored.
// Errors name the segment and the path element: "muscle DLTa, element 3 (stub), field
// 'diameter_m': must be non-zero ... (my.yaml line 812)".
#pragma once

#include <string>

#include "multibody/model.hpp"
#include "muscles/musculoskeletal_model.hpp"

namespace YAML {
class Node;
}

namespace girdle {

/// Reads the model file at `path`. Throws ModelError (with file and line) on any problem,
/// including a file that cannot be opened.
Model readModelFile(const std::string& path);

/// Reads a model from YAML text; `source_name` is the file name used in error messages.
Model readModelString(const std::string& yaml, const std::string& source_name);

/// Reads the skeleton and the `muscles:` list (none if the file has no such list).
MusculoskeletalModel readMusculoskeletalModelFile(const std::string& path);
MusculoskeletalModel readMusculoskeletalModelString(const std::string& yaml, const std::string& source_name);
/// The same from a parsed document (a variant's edited model, without writing it out and
/// parsing it again); lines in messages are those the nodes carry.
MusculoskeletalModel readMusculoskeletalModelNode(const YAML::Node& root, const std::string& source_name);

}  // namespace girdle
