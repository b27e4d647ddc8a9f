#include "cli/unknown_argument.hpp"

#include <cstdlib>

#include "pipeline/nearest_name.hpp"

namespace girdle::cli {

namespace {

std::vector<const CLI::App*> subcommandsOf(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App*) { return true; });
}

std::vector<std::string> subcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* s : subcommandsOf(app)) names.push_back(s->get_name());
  return names;
}

std::vector<std::string> optionNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options()) {
    for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

/// A value such as -1 or -0.5 is not an option.
bool isNumber(const std::string& word) {
  char* end = nullptr;
  std::strtod(word.c_str(), &end);
  return !word.empty() && end && *end == '\0';
}

/// "--out" of "--out=dir"; "" for a word that is not an option.
std::string optionName(const std::string& word) {
  if (word.size() < 2 || word[0] != '-' || word == "--" || isNumber(word)) return "";
  return word.substr(0, word.find('='));
}

std::optional<std::string> unknownOption(const CLI::App& app, const std::string& path, const std::string& word) {
  const std::string name = optionName(word);
  if (name.empty() || app.get_option_no_throw(name)) return std::nullopt;
  return path + ": unknown option '" + name + "'" + pipeline::didYouMean(name, optionNames(app)) + "; see " + path +
         " --help";
}

}  // namespace

std::optional<std::string> describeUnknownArgument(const CLI::App& app, const std::vector<std::string>& args) {
  const CLI::App* level = &app;
  std::string path = "girdle";
  std::size_t i = 0;
  // Down the command tree: at a level with subcommands, the first word that is not an option names one.
  while (!subcommandsOf(*level).empty()) {
    while (i < args.size() && !optionName(args[i]).empty()) {
      if (auto m = unknownOption(*level, path, args[i])) return m;
      ++i;
    }
    const std::vector<std::string> names = subcommandNames(*level);
    if (i == args.size()) return path + ": A subcommand is required: one of " + pipeline::joinNames(names);
    const CLI::App* next = nullptr;
    for (const CLI::App* s : subcommandsOf(*level))
      if (s->get_name() == args[i]) next = s;
    if (!next)
      return path + ": unknown command '" + args[i] + "'" + pipeline::didYouMean(args[i], names) +
             "; commands: " + pipeline::joinNames(names);
    level = next;
    path += " " + args[i++];
  }
  for (; i < args.size(); ++i)
    if (auto m = unknownOption(*level, path, args[i])) return m;
  return std::nullopt;
}

}  // namespace girdle::cli
