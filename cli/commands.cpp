#include "cli/commands.hpp"

#include <map>
#include <stdexcept>

namespace girdle::cli {

namespace {
std::map<const CLI::App*, std::function<int()>>& actions() {
  static std::map<const CLI::App*, std::function<int()>> table;
  return table;
}

int runDeepest(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) return runDeepest(*sub);
  const auto it = actions().find(&app);
  if (it == actions().end()) throw std::runtime_error("no action for '" + app.get_name() + "'; see --help");
  return it->second();
}
}  // namespace

void registerAction(CLI::App* subcommand, std::function<int()> action) { actions()[subcommand] = std::move(action); }

int runSelected(CLI::App& app) { return runDeepest(app); }

}  // namespace girdle::cli
