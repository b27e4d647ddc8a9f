#include "cli/commands.hpp"

#include "cli/new_folder_guard.hpp"

#include <map>
#include <stdexcept>

namespace girdle::cli {

namespace {
std::map<const CLI::App*, std::function<int()>>& actions() {
  static std::map<const CLI::App*, std::function<int()>> table;
  return table;
}

/// The --out path a command was given, if any.
std::string outPath(const CLI::App& app) {
  const CLI::Option* out = app.get_option_no_throw("--out");
  return out && out->count() > 0 ? out->as<std::string>() : std::string();
}

int runDeepest(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) return runDeepest(*sub);
  const auto it = actions().find(&app);
  if (it == actions().end()) throw std::runtime_error("no action for '" + app.get_name() + "'; see --help");
  // A command that stops with an error leaves no folder behind that it created for its --out
  // (solve guards its default folder itself).
  NewFolderGuard guard(outPath(app));
  const int code = it->second();
  guard.keep();
  return code;
}
}  // namespace

void registerAction(CLI::App* subcommand, std::function<int()> action) { actions()[subcommand] = std::move(action); }

int runSelected(CLI::App& app) { return runDeepest(app); }

}  // namespace girdle::cli
