// Reading OpenSim XML: where a node is (file and line, for messages), its numbers, and the
// list of elements girdle does not import, collected over the whole file so that one run
// names all of them (osim_reader.cpp throws the list at the end).
#pragma once

#include <pugixml.hpp>
#include <string>
#include <vector>

#include "multibody/body_frame.hpp"
#include "multibody/model_error.hpp"

namespace girdle::osim {

class Source {
 public:
  Source(std::string name, const std::string& text);

  int line(const pugi::xml_node& n) const;
  /// A malformed file: stops reading at once.
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& element, const std::string& field,
                         const std::string& problem) const;
  /// A well-formed element girdle does not import: noted, and reading goes on.
  void unsupported(const pugi::xml_node& n, const std::string& element, const std::string& field,
                   const std::string& problem) const;
  /// Throws one ModelError listing every unsupported element, if there is any.
  void throwIfUnsupported() const;
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::vector<std::ptrdiff_t> newlines_;
  mutable std::vector<std::string> unsupported_;
  mutable int first_unsupported_line_ = 0;
};

/// "CustomJoint elbow" for messages.
std::string elementName(const pugi::xml_node& n);

/// The numbers of child `field` of `owner` (named `element` in messages); `count` of them, or
/// `fallback` when absent (nullptr: required).
std::vector<double> numbersOf(const Source& src, const pugi::xml_node& owner, const std::string& element,
                              const char* field, std::size_t count, const std::vector<double>* fallback);
/// The same, `owner` named by elementName.
std::vector<double> numbersOf(const Source& src, const pugi::xml_node& owner, const char* field, std::size_t count,
                              const std::vector<double>* fallback);
Vec3 vec3Of(const Source& src, const pugi::xml_node& owner, const char* field, bool required = false);
double numberOf(const Source& src, const pugi::xml_node& owner, const char* field, double fallback);
bool boolOf(const Source& src, const pugi::xml_node& owner, const char* field);

/// The last component of an OpenSim path or socket ("/bodyset/r_humerus" → "r_humerus").
std::string lastComponent(const std::string& path);

}  // namespace girdle::osim
