// vigil: multi-agent trajectory planning from the command line.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "commands.h"
#include "exit_codes.h"
#include "vigil/version.h"

int main(int argc, char** argv) {
  using namespace vigil::cli;
  CLI::App app(
      "Plans trajectories for teams of robots under observation schedules "
      "(generalised ADMM).\nScenario format: docs/scenario-format.md; "
      "commands: docs/cli.md.",
      "vigil");
  app.set_version_flag("--version", std::string("vigil ") + vigil::Version());
  app.require_subcommand(1);
  const Runner solve = AddSolveCommand(&app);
  const Runner verify = AddVerifyCommand(&app);
  const Runner render = AddRenderCommand(&app);
  const Runner generate = AddGenerateCommand(&app);
  const Runner audit = AddAuditCommand(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);  // prints help, version or the error
    return code == 0 ? kExitOk : kExitUsage;
  }
  if (app.got_subcommand("solve")) return solve();
  if (app.got_subcommand("verify")) return verify();
  if (app.got_subcommand("generate")) return generate();
  if (app.got_subcommand("audit")) return audit();
  return render();
}
