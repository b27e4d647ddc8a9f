// The `girdle` command: one subcommand per job. Each subcommand lives in its own file and
// registers itself here.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/unknown_argument.hpp"
#include "multibody/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"girdle: muscle and joint forces of the human shoulder and arm"};
  app.set_version_flag("--version", std::string("girdle ") + GIRDLE_VERSION);
  app.require_subcommand(1);
  girdle::cli::addModelCommands(app);
  girdle::cli::addMotionCommands(app);
  girdle::cli::addReferenceLengthsCommand(app);
  girdle::cli::addPathsCommand(app);
  girdle::cli::addSolveCommands(app);
  girdle::cli::addInverseDynamicsCommand(app);
  girdle::cli::addEmgCommands(app);
  girdle::cli::addReportCommand(app);
  girdle::cli::addStudyCommands(app);
  girdle::cli::addSubjectCommands(app);
  girdle::cli::addCompareCommands(app);
  girdle::cli::addViewCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // A misspelt command or option: name it and its nearest spelling; CLI11's exit code stays.
    if (dynamic_cast<const CLI::RequiredError*>(&e) || dynamic_cast<const CLI::ExtrasError*>(&e))
      if (const auto m = girdle::cli::describeUnknownArgument(app, std::vector<std::string>(argv + 1, argv + argc))) {
        std::cerr << *m << "\n";
        return e.get_exit_code();
      }
    return app.exit(e);
  }
  try {
    return girdle::cli::runSelected(app);
  } catch (const girdle::Error& e) {
    std::cerr << "girdle: " << e.kind() << ": " << e.what() << "\n";
    return e.exitCode();
  } catch (const std::exception& e) {
    std::cerr << "girdle: error: " << e.what() << "\n";
    return 1;
  }
}
