#include "app/cli.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <map>
#include <memory>

#include "app/mpi_launch.hpp"
#include "core/command.hpp"
#include "core/error.hpp"
#include "core/job.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"
#include "core/version.hpp"

namespace carena {

int main_entry(int argc, char** argv) {
  CLI::App app{
      "carena: ship maneuvering CFD (URANS/DDES, overset, 6DOF, propellers) and system-based "
      "maneuvering"};
  app.set_version_flag("--version", std::string("carena ") + kVersion);
  app.require_subcommand(1);
  std::string level = "info";
  app.add_option("--log-level", level, "console log level: trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.footer("Jobs a case can name in [case] job: " + join(JobRegistry::instance().names(), ", "));

  std::map<std::string, CommandAction> actions;
  for (const auto& [name, entry] : CommandRegistry::instance().entries()) {
    CLI::App* sub = app.add_subcommand(name, entry.help);
    actions[name] = entry.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  set_log_level(level);
  try {
    join_mpi_run_if_launched();
    for (const auto& [name, action] : actions) {
      if (app.got_subcommand(name)) return action();
    }
  } catch (const InputError& e) {
    log().error("{}", e.what());
    return end_mpi_run_on_error(2);
  } catch (const NumericalError& e) {
    log().error("numerical failure: {}", e.what());
    return end_mpi_run_on_error(3);
  } catch (const std::exception& e) {
    log().error("{}", e.what());
    return end_mpi_run_on_error(1);
  }
  return 0;
}

}  // namespace carena
