// Registration of the command-line subcommands.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace girdle::cli {

/// Each subcommand registers the function that runs it.
void registerAction(CLI::App* subcommand, std::function<int()> action);
/// Runs the action of the subcommand that was parsed.
int runSelected(CLI::App& app);

void addModelCommands(CLI::App& app);
void addMotionCommands(CLI::App&);

}  // namespace girdle::cli
