// The subcommands of `vigil`: each registers its options on the app and
// returns a runner that maps every failure to an exit code (exit_codes.h).
#ifndef VIGIL_TOOLS_VIGIL_COMMANDS_H_
#define VIGIL_TOOLS_VIGIL_COMMANDS_H_

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "vigil/scenario.h"

namespace vigil::cli {

using Runner = std::function<int()>;

Runner AddSolveCommand(CLI::App* app);
Runner AddVerifyCommand(CLI::App* app);
Runner AddRenderCommand(CLI::App* app);
Runner AddGenerateCommand(CLI::App* app);
Runner AddAuditCommand(CLI::App* app);

// Runs `body`; prints "vigil <command>: <message>" to stderr and returns the
// matching exit code for ScenarioError, PlanError, OutputError and others.
int Guarded(const std::string& command, const std::function<int()>& body);

// Fails with OutputError unless `path` obeys the output rule
// (CheckOutputTarget) and its folder exists and is writable, so a long
// solve does not end in an unwritable output.
void CheckWritable(const std::string& path);

// Fails with ScenarioError (exit 65) when the scenario has no observation
// model; `what` names the command or flag that needs one.
void RequireObservationModel(const Scenario& scenario, const std::string& what);

}  // namespace vigil::cli

#endif  // VIGIL_TOOLS_VIGIL_COMMANDS_H_
