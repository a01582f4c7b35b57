// Runs the built `vigil` binary: `audit` exit codes and output, `solve
// --secure` on the shipped patrol scenario (checked by the audit AND the
// verifier), and `render --audit`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vigil {
namespace {

namespace fs = std::filesystem;

const std::string kPatrol =
    std::string(VIGIL_SOURCE_DIR) + "/scenarios/security/patrol.yaml";

// No observation model.
constexpr char kPlain[] = R"(format: vigil-scenario/1
name: plain
dimension: 2
horizon: 6
max_step: 1.0
agents:
  - {name: a, start: [0, 0], goal: [4, 0]}
)";

class SecurityCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "vigil-sec-XXXXXX");
    dir_ = ::mkdtemp(pattern.data());
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Path(const std::string& name) const {
    return (dir_ / name).string();
  }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }
  static std::string Read(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  int Run(const std::vector<std::string>& args) {
    std::string command = "'" VIGIL_CLI "'";
    for (const std::string& arg : args) command += " '" + arg + "'";
    command += " >'" + Path("stdout") + "' 2>'" + Path("stderr") + "'";
    const int status = std::system(command.c_str());
    out_ = Read(Path("stdout"));
    err_ = Read(Path("stderr"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
  std::string out_, err_;
};

TEST_F(SecurityCli, PlainSolveIsInsecureAndAuditSaysWhy) {
  ASSERT_EQ(Run({"solve", kPatrol, "-o", Path("p.json")}), 0) << err_;
  EXPECT_NE(out_.find("audit: insecure"), std::string::npos) << out_;
  const auto plan = nlohmann::json::parse(Read(Path("p.json")));
  EXPECT_EQ(plan["audit"]["verdict"], "insecure");
  EXPECT_FALSE(plan["audit"]["breaches"].empty());

  EXPECT_EQ(Run({"audit", kPatrol, Path("p.json")}), 3) << err_;
  EXPECT_EQ(out_.rfind("audit: insecure: ", 0), 0u) << out_;
  EXPECT_NE(out_.find("vault"), std::string::npos) << out_;
  EXPECT_NE(out_.find("courier"), std::string::npos) << out_;

  EXPECT_EQ(Run({"audit", kPatrol, Path("p.json"), "--json"}), 3) << err_;
  const auto json = nlohmann::json::parse(out_);
  EXPECT_EQ(json["verdict"], "insecure");
  EXPECT_EQ(json["breaches"][0]["zone"], "vault");
  EXPECT_EQ(json["observed_steps"][0]["steps"], nlohmann::json::array({0, 20}));
  // The plan file's section is the same report.
  EXPECT_EQ(json, plan["audit"]);
}

TEST_F(SecurityCli, SecureSolvePassesTheAuditAndTheVerifier) {
  ASSERT_EQ(Run({"solve", kPatrol, "-o", Path("s.json"), "--secure", "--svg",
                 Path("s.svg")}),
            0)
      << out_ << err_;
  EXPECT_EQ(out_.rfind("secure after ", 0), 0u) << out_;
  EXPECT_NE(out_.find("secure/1: courier and guard"), std::string::npos)
      << out_;
  const auto plan = nlohmann::json::parse(Read(Path("s.json")));
  EXPECT_EQ(plan["status"], "CONVERGED");
  EXPECT_EQ(plan["audit"]["verdict"], "secure");
  ASSERT_FALSE(plan["secure_meetings"].empty());
  EXPECT_EQ(plan["secure_meetings"][0]["name"], "secure/1");
  // The added meetings are part of the solved problem's violations table.
  bool listed = false;
  for (const auto& row : plan["violations"]["constraints"]) {
    listed |= row["name"] == "secure/1";
  }
  EXPECT_TRUE(listed);

  EXPECT_EQ(Run({"audit", kPatrol, Path("s.json")}), 0) << out_ << err_;
  EXPECT_EQ(out_.rfind("audit: secure\n", 0), 0u) << out_;
  EXPECT_EQ(Run({"verify", kPatrol, Path("s.json")}), 0) << out_ << err_;

  // The figure shows the added meetings.
  EXPECT_NE(Read(Path("s.svg")).find("secure/1 @"), std::string::npos);
  ASSERT_EQ(Run({"render", kPatrol, Path("s.json"), "-o", Path("r.svg")}), 0)
      << err_;
  EXPECT_NE(Read(Path("r.svg")).find("secure/1 @"), std::string::npos);
}

TEST_F(SecurityCli, BudgetSpentExitsThreeWithThePlanWritten) {
  EXPECT_EQ(Run({"solve", kPatrol, "-o", Path("b.json"), "--secure",
                 "--secure-budget", "1"}),
            3)
      << out_ << err_;
  EXPECT_NE(out_.find("NOT secure (budget of 1 meetings spent)"),
            std::string::npos)
      << out_;
  const auto plan = nlohmann::json::parse(Read(Path("b.json")));
  EXPECT_EQ(plan["audit"]["verdict"], "insecure");
  EXPECT_EQ(plan["secure_meetings"].size(), 1u);
  EXPECT_EQ(Run({"audit", kPatrol, Path("b.json")}), 3);
}

TEST_F(SecurityCli, RenderAuditDrawsTheReachSets) {
  ASSERT_EQ(Run({"solve", kPatrol, "-o", Path("p.json")}), 0) << err_;
  ASSERT_EQ(
      Run({"render", kPatrol, Path("p.json"), "--audit", "-o", Path("a.svg")}),
      0)
      << err_;
  const std::string svg = Read(Path("a.svg"));
  EXPECT_NE(svg.find("<ellipse class=\"reach-set\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"protected-zone\""), std::string::npos);
  // Without --audit: the zone is marked, no reach set.
  ASSERT_EQ(Run({"render", kPatrol, Path("p.json"), "-o", Path("n.svg")}), 0);
  const std::string plain = Read(Path("n.svg"));
  EXPECT_EQ(plain.find("reach-set"), std::string::npos);
  EXPECT_NE(plain.find("class=\"protected-zone\""), std::string::npos);
}

TEST_F(SecurityCli, BadInputGetsTheUsualErrors) {
  const std::string plain = Write("plain.yaml", kPlain);
  ASSERT_EQ(Run({"solve", plain, "-o", Path("p.json")}), 0) << err_;
  EXPECT_EQ(out_.find("audit:"), std::string::npos) << out_;
  // No observation model: data error naming the file.
  EXPECT_EQ(Run({"audit", plain, Path("p.json")}), 65);
  EXPECT_EQ(err_.find('\n'), err_.size() - 1) << err_;  // one line
  EXPECT_NE(err_.find("vigil audit: " + plain + ": audit needs an observation"),
            std::string::npos)
      << err_;
  EXPECT_EQ(Run({"solve", plain, "-o", Path("q.json"), "--secure"}), 65);
  EXPECT_FALSE(fs::exists(Path("q.json")));
  EXPECT_EQ(
      Run({"render", plain, Path("p.json"), "--audit", "-o", Path("x.svg")}),
      65);
  // The plan of another scenario does not fit the patrol.
  EXPECT_EQ(Run({"audit", kPatrol, Path("p.json")}), 65);
  EXPECT_NE(err_.find("p.json"), std::string::npos) << err_;
  // Missing files, usage errors.
  EXPECT_EQ(Run({"audit", kPatrol, Path("none.json")}), 66);
  EXPECT_EQ(Run({"audit", Path("none.yaml"), Path("p.json")}), 66);
  EXPECT_EQ(Run({"audit", kPatrol}), 64);
  EXPECT_EQ(
      Run({"solve", kPatrol, "-o", Path("q.json"), "--secure-budget", "2"}),
      64);  // needs --secure
  EXPECT_EQ(Run({"solve", kPatrol, "-o", Path("q.json"), "--secure",
                 "--secure-budget", "-1"}),
            64);
}

TEST_F(SecurityCli, SecureMethodOption) {
  // Default (both): one-step meetings, and the reach sets it locked are
  // constraints of the solved problem.
  ASSERT_EQ(Run({"solve", kPatrol, "-o", Path("b.json"), "--secure"}), 0)
      << out_ << err_;
  EXPECT_NE(out_.find("reach-set constraint"), std::string::npos) << out_;
  auto plan = nlohmann::json::parse(Read(Path("b.json")));
  EXPECT_EQ(plan["audit"]["verdict"], "secure");
  for (const auto& m : plan["secure_meetings"]) {
    EXPECT_EQ(m["window"][0], m["window"][1]) << m;
  }
  bool reach_listed = false;
  for (const auto& row : plan["violations"]["constraints"]) {
    reach_listed |=
        row["name"].get<std::string>().rfind("secure/reach/", 0) == 0;
  }
  EXPECT_TRUE(reach_listed);
  EXPECT_EQ(Run({"verify", kPatrol, Path("b.json")}), 0) << out_ << err_;

  // meetings: 3-step windows, no reach sets.
  ASSERT_EQ(Run({"solve", kPatrol, "-o", Path("m.json"), "--secure",
                 "--secure-method", "meetings"}),
            0)
      << out_ << err_;
  EXPECT_EQ(out_.find("reach-set constraint"), std::string::npos) << out_;
  plan = nlohmann::json::parse(Read(Path("m.json")));
  ASSERT_FALSE(plan["secure_meetings"].empty());
  EXPECT_EQ(plan["secure_meetings"][0]["window"][1].get<int>() -
                plan["secure_meetings"][0]["window"][0].get<int>(),
            2);

  // reach: patrol's only scheduled gap is the whole mission: the solve
  // cannot keep it clear, exit 1 with the plan written.
  EXPECT_EQ(Run({"solve", kPatrol, "-o", Path("r.json"), "--secure",
                 "--secure-method", "reach"}),
            1)
      << out_ << err_;
  EXPECT_NE(out_.find("NOT secure (solve did not converge"), std::string::npos)
      << out_;
  EXPECT_TRUE(fs::exists(Path("r.json")));

  EXPECT_EQ(Run({"solve", kPatrol, "-o", Path("x.json"), "--secure",
                 "--secure-method", "bogus"}),
            64);
  EXPECT_EQ(
      Run({"solve", kPatrol, "-o", Path("x.json"), "--secure-method", "both"}),
      64);  // needs --secure
}

TEST_F(SecurityCli, EscortIsSecureFromTheScenarioAlone) {
  const std::string escort =
      std::string(VIGIL_SOURCE_DIR) + "/scenarios/security/escort.yaml";
  ASSERT_EQ(Run({"solve", escort, "-o", Path("e.json")}), 0) << out_ << err_;
  EXPECT_NE(out_.find("audit: secure"), std::string::npos) << out_;
  EXPECT_EQ(Run({"audit", escort, Path("e.json")}), 0) << out_ << err_;
  EXPECT_EQ(Run({"verify", escort, Path("e.json")}), 0) << out_ << err_;
}

}  // namespace
}  // namespace vigil
