// The error every model-building step throws: it names the element and the field, and the
// file reader adds the file and line, so that a user can go straight to the mistake.
#pragma once

#include <string>

#include "multibody/error.hpp"

namespace girdle {

class ModelError : public Error {
 public:
  ModelError(std::string element, std::string field, std::string problem, std::string file = {}, int line = 0);

  const std::string& element() const { return element_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }

  /// The same error, located in a file (line is 1-based).
  ModelError at(const std::string& file, int line) const { return ModelError(element_, field_, problem_, file, line); }

 private:
  std::string element_, field_, problem_, file_;
  int line_;
};

}  // namespace girdle
