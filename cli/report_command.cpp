// `girdle report DIR`: DIR/report.html, one self-contained page of plots of what
// `girdle solve` wrote in DIR (report/html_report.hpp).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "report/html_report.hpp"
#include "report/result_tables.hpp"

namespace girdle::cli {

void addReportCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* report = app.add_subcommand("report", "DIR/report.html: plots of the results `girdle solve` wrote in DIR");
  report->add_option("dir", *dir, "folder written by `girdle solve --out DIR`")->required();
  report->add_flag("--quiet", *quiet, "print nothing but errors");
  registerAction(report, [dir, quiet] {
    try {
      const auto path = report::writeReport(*dir);
      if (!*quiet) std::cout << "written to  " << path.string() << "\n";
      return 0;
    } catch (const report::ReportError& e) {
      // One line, no stack of context: the message names the folder or file.
      std::cerr << "girdle report: " << e.what() << "\n";
      return 1;
    }
  });
}

}  // namespace girdle::cli
