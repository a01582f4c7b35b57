#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <new>

#include "commands.h"
#include "exit_codes.h"
#include "vigil/plan.h"
#include "vigil/problem.h"
#include "vigil/scenario.h"

namespace vigil::cli {

int Guarded(const std::string& command, const std::function<int()>& body) {
  const std::string prefix = "vigil " + command + ": ";
  try {
    return body();
  } catch (const ScenarioError& error) {
    std::cerr << prefix << error.what() << "\n";
    switch (error.kind()) {
      case ScenarioError::Kind::kMissingFile:
        return kExitNoInput;
      case ScenarioError::Kind::kMemoryLimit:
        return kExitMemoryLimit;
      default:
        return kExitDataError;
    }
  } catch (const PlanError& error) {
    std::cerr << prefix << error.what() << "\n";
    return error.kind() == PlanError::Kind::kMissingFile ? kExitNoInput
                                                         : kExitDataError;
  } catch (const ProblemError& error) {
    std::cerr << prefix << error.what() << "\n";
    return kExitDataError;
  } catch (const OutputError& error) {
    std::cerr << prefix << error.what() << "\n";
    return kExitCannotCreate;
  } catch (const std::bad_alloc&) {
    std::cerr << prefix << "out of memory (nothing written)\n";
    return kExitMemoryLimit;
  } catch (const std::exception& error) {
    std::cerr << prefix << "internal error: " << error.what() << "\n";
    return kExitSoftware;
  }
}

void CheckWritable(const std::string& path) {
  CheckOutputTarget(path);
  const std::filesystem::path file(path);
  const std::filesystem::path folder =
      file.has_parent_path() ? file.parent_path() : ".";
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    throw OutputError(path + ": cannot write (no folder " + folder.string() +
                      ")");
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw OutputError(path + ": cannot write (folder " + folder.string() +
                      " is not writable)");
  }
  if (std::filesystem::is_directory(file, error)) {
    throw OutputError(path + ": cannot write (it is a folder)");
  }
}

}  // namespace vigil::cli
