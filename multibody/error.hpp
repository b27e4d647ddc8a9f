// The base of every error girdle throws on purpose: bad input, a model that cannot be built,
// a study that cannot run. It carries how a command reports it, so that the CLI's main and
// the Python module map errors in one place each: main prints "girdle: KIND: MESSAGE" and
// exits with exitCode(); Python raises girdle.Error (a ValueError) or its subclass.
#pragma once

#include <stdexcept>
#include <string>

namespace girdle {

/// Exit statuses of the `girdle` command.
enum class ExitCode : int {
  kOk = 0,
  kError = 1,         ///< bad input or options, a motion or problem that cannot be made
  kBadFile = 2,       ///< a model or study file that cannot be read or built
  kFailedFrames = 3,  ///< a solve that ran, with frames that have no result
};

class Error : public std::runtime_error {
 public:
  /// kind: how the CLI labels it ("model error"); exit_code: the command's exit status.
  explicit Error(const std::string& message, const char* kind = "error", ExitCode exit_code = ExitCode::kError)
      : std::runtime_error(message), kind_(kind), exit_code_(exit_code) {}
  const char* kind() const noexcept { return kind_; }
  int exitCode() const noexcept { return static_cast<int>(exit_code_); }

 private:
  const char* kind_;
  ExitCode exit_code_;
};

}  // namespace girdle
