// libFuzzer target: SolverOptions::Validate through the scenario's
// `solver:` section (io/solver_options_fields.h).  The input is the YAML of
// that mapping.  Options must either be accepted, and then be valid, or be
// rejected with a one-line ScenarioError naming the field.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/solver_options_fields.h"
#include "vigil/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return 0;  // the scenario loader turns these into ScenarioError
  }
  const std::string file = "fuzz.yaml";
  vigil::SolverOptions options;
  try {
    vigil::internal::ReadSolverOptions(
        vigil::internal::YamlField(node, "solver", &file), &options);
  } catch (const vigil::ScenarioError& error) {
    const std::string message = error.what();
    if (message.find("solver") == std::string::npos ||
        message.find('\n') != std::string::npos) {
      std::abort();  // one line naming the field
    }
    return 0;
  }
  if (!options.Validate().empty()) std::abort();
  return 0;
}
