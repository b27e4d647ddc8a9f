#include "cli/commands.hpp"

#include <filesystem>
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
  // A command that stops with an error leaves nothing behind: an output it created (its --out
  // did not exist before) is removed. A result with failed frames returns, and is kept.
  const std::string out = outPath(app);
  std::error_code ec;
  const bool existed = out.empty() || std::filesystem::exists(out, ec);
  try {
    return it->second();
  } catch (...) {
    if (!existed) std::filesystem::remove_all(out, ec);
    throw;
  }
}
}  // namespace

void registerAction(CLI::App* subcommand, std::function<int()> action) { actions()[subcommand] = std::move(action); }

int runSelected(CLI::App& app) { return runDeepest(app); }

}  // namespace girdle::cli
