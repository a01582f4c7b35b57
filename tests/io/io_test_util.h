// Helpers shared by the io tests: a small valid scenario and a scratch
// folder removed at the end of each test.
#ifndef VIGIL_TESTS_IO_IO_TEST_UTIL_H_
#define VIGIL_TESTS_IO_IO_TEST_UTIL_H_

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace vigil::testing {

// Two agents on a 10-step horizon; tests append or replace lines.
inline constexpr char kBaseScenario[] = R"(format: vigil-scenario/1
name: base
dimension: 2
horizon: 10
max_step: 1.5
agents:
  - {name: r1, start: [0, 0], goal: [5, 5]}
  - {name: r2, start: [5, 0]}
)";

class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "vigil-io-XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path Write(const std::string& name,
                              const std::string& text) const {
    const auto file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }
  int CountEntries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e :
         std::filesystem::directory_iterator(path_)) {
      ++n;
    }
    return n;
  }

 private:
  std::filesystem::path path_;
};

// The base scenario with `extra` appended.
inline std::string Plus(const std::string& extra) {
  return std::string(kBaseScenario) + extra;
}

// The base scenario with its first `from` replaced by `to` (empty when
// `from` is not there, which the caller's test then fails on).
inline std::string With(const std::string& from, const std::string& to) {
  std::string text = kBaseScenario;
  const size_t at = text.find(from);
  if (at == std::string::npos) return "";
  return text.replace(at, from.size(), to);
}

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_IO_IO_TEST_UTIL_H_
