// libFuzzer target: ParseScenario on arbitrary text.  A scenario must either
// load or be rejected with a ScenarioError (one line naming the field); a
// loaded one must give a problem whose straight-line start the verifier can
// measure without a NaN.  Anything else (a crash, another exception, a
// sanitizer report) is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vigil/scenario.h"
#include "vigil/verifier.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    vigil::Scenario scenario = vigil::ParseScenario(text, "fuzz.yaml");
    const vigil::Problem& problem = scenario.problem;
    // Keep the verification cheap: the fuzzer is after the loader.
    const double positions =
        static_cast<double>(problem.num_agents()) * (problem.horizon() + 1);
    if (positions > 1e5) return 0;
    const vigil::Trajectory q = problem.StraightLine();
    const vigil::VerificationReport report = vigil::Verify(problem, q);
    if (std::isnan(report.worst)) std::abort();
    if (!scenario.solver.Validate().empty()) std::abort();
  } catch (const vigil::ScenarioError& error) {
    const std::string message = error.what();
    if (message.empty() || message.find('\n') != std::string::npos) {
      std::abort();  // messages are one non-empty line
    }
  }
  return 0;
}
