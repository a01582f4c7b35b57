// The files one command reads and writes, checked before any work: every
// output obeys the output rule (CheckOutputTarget: new or regular files
// only, in a writable folder), no output is one of the inputs, and no two
// outputs are the same file.  Files are compared as files, not as
// spellings: ./s.json, dir/../s.json and hard or symbolic links to s.json
// are all s.json.
#ifndef VIGIL_TOOLS_VIGIL_COMMAND_FILES_H_
#define VIGIL_TOOLS_VIGIL_COMMAND_FILES_H_

#include <string>
#include <vector>

namespace vigil::cli {

class CommandFiles {
 public:
  // `role` names the file in messages ("the scenario", "--svg").
  void Input(const std::string& role, const std::string& path);
  void Output(const std::string& role, const std::string& path);
  // Throws OutputError (exit 73) on the first conflict.
  void Check() const;

 private:
  struct File {
    std::string role, path;
  };
  std::vector<File> inputs_, outputs_;
};

}  // namespace vigil::cli

#endif  // VIGIL_TOOLS_VIGIL_COMMAND_FILES_H_
