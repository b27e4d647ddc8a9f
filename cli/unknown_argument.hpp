// What a parse error was about, in words: CLI11 answers `girdle slove` with "A subcommand is
// required" and `girdle solve --outt x` with "The following arguments were not expected".
// Walking the arguments against the command tree finds the word that was not understood and
// names it with the nearest known spelling (pipeline/nearest_name.hpp):
//   girdle: unknown command 'slove' (did you mean 'solve'?); commands: model, motion, ...
//   girdle solve: unknown option '--outt' (did you mean '--out'?); see girdle solve --help
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace girdle::cli {

/// The message for an unknown command or option among `args` (argv without the program
/// name), or nothing when every word is known (the parse error is then about something else,
/// e.g. a missing value, and CLI11's own message stands).
std::optional<std::string> describeUnknownArgument(const CLI::App& app, const std::vector<std::string>& args);

}  // namespace girdle::cli
