// Exit codes of the vigil command (sysexits.h values for the errors).
#ifndef VIGIL_TOOLS_VIGIL_EXIT_CODES_H_
#define VIGIL_TOOLS_VIGIL_EXIT_CODES_H_

namespace vigil::cli {

enum ExitCode : int {
  kExitOk = 0,             // solve converged; verify: every constraint holds
  kExitNotConverged = 1,   // solve stopped otherwise (plan still written)
  kExitViolated = 2,       // verify: some constraint is violated
  kExitInsecure = 3,       // audit, solve --secure: a protected zone is
                           // reachable unseen (solve: converged, plan written)
  kExitUsage = 64,         // bad command line
  kExitDataError = 65,     // bad scenario or plan content
  kExitNoInput = 66,       // scenario or plan file missing
  kExitMemoryLimit = 69,   // solve: needs more than --max-memory (nothing
                           // written)
  kExitSoftware = 70,      // unexpected internal error
  kExitCannotCreate = 73,  // an output file cannot be written
};

}  // namespace vigil::cli

#endif  // VIGIL_TOOLS_VIGIL_EXIT_CODES_H_
