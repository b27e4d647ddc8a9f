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
/// `girdle model reference-lengths` (needs addModelCommands first) and `girdle paths`.
void addReferenceLengthsCommand(CLI::App& app);
void addPathsCommand(CLI::App& app);
void addSolveCommands(CLI::App& app);
/// `girdle id` (motion/inverse_dynamics_run.hpp).
void addInverseDynamicsCommand(CLI::App& app);
void addEmgCommands(CLI::App& app);
/// `girdle report DIR` (report/html_report.hpp).
void addReportCommand(CLI::App& app);
/// `girdle study plan|run|merge|slurm|sensitivity` (study/).
void addStudyCommands(CLI::App& app);
/// `girdle subject fit` (subject/subject_fit.hpp).
void addSubjectCommands(CLI::App& app);
/// `girdle view INPUT --out FILE` (report/view_page.hpp).
void addViewCommand(CLI::App& app);
/// `girdle compare loads` (report/load_comparison.hpp).
void addCompareCommands(CLI::App& app);

}  // namespace girdle::cli
