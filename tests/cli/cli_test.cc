// Runs the built `vigil` binary on small scenarios: exit codes, files
// written (or not), and a SIGINT during a solve.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "vigil/solver.h"
#include "vigil/version.h"

namespace vigil {
namespace {

namespace fs = std::filesystem;

// Two agents, nothing in the way: converges quickly.
constexpr char kEasy[] = R"(format: vigil-scenario/1
name: easy
dimension: 2
horizon: 8
max_step: 1.0
agents:
  - {name: a, start: [0, 0], goal: [4, 0]}
  - {name: b, start: [0, 2], goal: [4, 2]}
bounds: {min: [-1, -1], max: [5, 3]}
)";

// The agents cannot meet: 10 m apart at the meeting step with 0.5 m steps.
constexpr char kInfeasible[] = R"(format: vigil-scenario/1
name: apart
dimension: 2
horizon: 4
max_step: 0.5
agents:
  - {name: a, start: [0, 0], goal: [0, 1]}
  - {name: b, start: [10, 0], goal: [10, 1]}
meetings:
  - {name: m, agents: [a, b], window: [2, 2], distance: 0.1}
solver: {max_iterations: 300}
)";

// A map over a larger team so that a solve lasts: the SIGINT test.
constexpr char kLong[] = R"(format: vigil-scenario/1
name: long
dimension: 2
horizon: 60
max_step: 0.5
agents:
  - {name: a, start: [0, 0], goal: [10, 10]}
  - {name: b, start: [10, 0], goal: [0, 10]}
  - {name: c, start: [5, 0], goal: [5, 10]}
map: {grid: {min: [0, 0], max: [10, 10], spacing: 0.5}, fusion: joint}
bounds: {min: [0, 0], max: [10, 10]}
solver: {max_iterations: 1000000, primal_tolerance_abs: 1.0e-300,
         primal_tolerance_rel: 1.0e-300, dual_tolerance_abs: 1.0e-300,
         dual_tolerance_rel: 1.0e-300, detect_infeasibility: false}
)";

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "vigil-cli-XXXXXX");
    dir_ = ::mkdtemp(pattern.data());
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Path(const std::string& name) const { return dir_ / name; }
  fs::path Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }
  static std::string Read(const fs::path& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  // Runs vigil with `args`; stdout and stderr go to out_ and err_.
  int Run(const std::vector<std::string>& args) {
    std::string command = "'" VIGIL_CLI "'";
    for (const std::string& arg : args) command += " '" + arg + "'";
    command += " >'" + Path("stdout").string() + "' 2>'" +
               Path("stderr").string() + "'";
    const int status = std::system(command.c_str());
    out_ = Read(Path("stdout"));
    err_ = Read(Path("stderr"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  nlohmann::json ReadJson(const fs::path& path) const {
    return nlohmann::json::parse(Read(path));
  }

  fs::path dir_;
  std::string out_, err_;
};

TEST_F(Cli, VersionAndHelp) {
  EXPECT_EQ(Run({"--version"}), 0);
  EXPECT_NE(out_.find(std::string("vigil ") + Version()), std::string::npos);
  EXPECT_EQ(Run({"--help"}), 0);
  const std::string help = out_;
  for (const char* command : {"solve", "verify", "render"}) {
    EXPECT_NE(help.find(command), std::string::npos) << command;
    EXPECT_EQ(Run({command, "--help"}), 0) << command;
    EXPECT_NE(out_.find("Usage"), std::string::npos) << out_;
  }
}

TEST_F(Cli, UsageErrorsExit64) {
  EXPECT_EQ(Run({}), 64);
  EXPECT_EQ(Run({"fly"}), 64);
  EXPECT_EQ(Run({"solve", Write("s.yaml", kEasy).string()}), 64);  // no -o
  EXPECT_EQ(Run({"solve", "s.yaml", "-o", "p.json", "--threads", "0"}), 64);
  EXPECT_EQ(Run({"solve", "s.yaml", "-o", "p.json", "--bogus"}), 64);
  EXPECT_EQ(Run({"verify", "s.yaml"}), 64);
  EXPECT_FALSE(fs::exists(Path("p.json")));
}

TEST_F(Cli, SolveVerifyRender) {
  const auto scenario = Write("easy.yaml", kEasy);
  ASSERT_EQ(
      Run({"solve", scenario.string(), "-o", Path("p.json").string(), "--svg",
           Path("p.svg").string(), "--csv", Path("p.csv").string()}),
      0)
      << err_;
  EXPECT_FALSE(out_.empty());  // the one-line summary
  const auto plan = ReadJson(Path("p.json"));
  EXPECT_EQ(plan["format"], "vigil-plan/1");
  EXPECT_EQ(plan["scenario"], "easy");
  EXPECT_EQ(plan["status"], ToString(SolverStatus::kConverged));
  EXPECT_EQ(plan["agents"].size(), 2u);
  EXPECT_EQ(plan["agents"][0]["positions"].size(), 9u);
  EXPECT_EQ(plan["agents"][0]["positions"][8],
            nlohmann::json::array({4.0, 0.0}));
  EXPECT_LE(plan["violations"]["worst"].get<double>(), 1e-6);
  EXPECT_TRUE(plan.contains("timing"));
  const std::string csv = Read(Path("p.csv"));
  EXPECT_EQ(csv.rfind("agent,step,t,x,y\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 9);
  const std::string svg = Read(Path("p.svg"));
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);

  EXPECT_EQ(Run({"verify", scenario.string(), Path("p.json").string()}), 0)
      << out_ << err_;
  EXPECT_NE(out_.find("travel/a"), std::string::npos) << out_;

  EXPECT_EQ(Run({"render", scenario.string(), Path("p.json").string(), "-o",
                 Path("r.svg").string(), "--animate"}),
            0)
      << err_;
  EXPECT_NE(Read(Path("r.svg")).find("<animate"), std::string::npos);
}

TEST_F(Cli, VerifyFailsOnViolatedPlan) {
  const auto scenario = Write("easy.yaml", kEasy);
  ASSERT_EQ(Run({"solve", scenario.string(), "-o", Path("p.json").string()}), 0)
      << err_;
  // Move one free position out of the keep-in box and 3 m from its path.
  auto plan = ReadJson(Path("p.json"));
  plan["agents"][0]["positions"][4] = {2.0, -3.0};
  Write("bad.json", plan.dump());
  EXPECT_EQ(Run({"verify", scenario.string(), Path("bad.json").string()}), 2);
  EXPECT_NE(out_.find("bounds"), std::string::npos) << out_;
  // A generous tolerance accepts it.
  EXPECT_EQ(Run({"verify", scenario.string(), Path("bad.json").string(),
                 "--tolerance", "100"}),
            0);
}

TEST_F(Cli, NotConvergedStillWritesThePlan) {
  const auto scenario = Write("long.yaml", kLong);
  EXPECT_EQ(Run({"solve", scenario.string(), "-o", Path("p.json").string(),
                 "--max-iterations", "2"}),
            1)
      << err_;
  const auto plan = ReadJson(Path("p.json"));
  EXPECT_EQ(plan["status"], ToString(SolverStatus::kMaxIterations));
  EXPECT_EQ(plan["iterations"], 2);
  EXPECT_TRUE(plan.contains("information"));
}

// A small map with a meeting: both methods converge, along different
// iterates.
constexpr char kMapWithMeeting[] = R"(format: vigil-scenario/1
name: map-meeting
dimension: 2
horizon: 16
max_step: 0.6
agents:
  - {name: a, start: [0, 0], goal: [4, 4]}
  - {name: b, start: [4, 0], goal: [0, 4]}
map: {grid: {min: [0, 0], max: [4, 4], spacing: 1.0}}
bounds: {min: [0, 0], max: [4, 4]}
meetings:
  - {name: m, agents: [a, b], window: [6, 10], distance: 0.3}
)";

// A box across both straight lines: the set-up has a repair to do.
constexpr char kThroughABox[] = R"(format: vigil-scenario/1
name: box
dimension: 2
horizon: 20
max_step: 0.8
agents:
  - {name: a, start: [0, 0], goal: [10, 0]}
  - {name: b, start: [0, 0.5], goal: [10, 0.5]}
obstacles:
  - {name: box, box: {min: [4, -1], max: [6, 1.5]}}
bounds: {min: [-1, -4], max: [11, 5]}
)";

// A limit spent before the solve starts (it counts from the command's
// start) stops the solve at its first check: exit 1, a complete plan of
// the start with status time_limit, which `vigil verify` reads.
TEST_F(Cli, TimeLimitSpentBeforeTheSolveStillWritesThePlan) {
  const auto scenario = Write("box.yaml", kThroughABox);
  const std::string plan = Path("p.json").string();
  ASSERT_EQ(
      Run({"solve", scenario.string(), "-o", plan, "--time-limit", "1e-9"}), 1)
      << err_;
  const auto json = ReadJson(plan);
  EXPECT_EQ(json["status"], ToString(SolverStatus::kTimeLimit));
  EXPECT_EQ(json["iterations"], 0);
  ASSERT_EQ(json["agents"].size(), 2u);
  for (const auto& agent : json["agents"]) {
    ASSERT_EQ(agent["positions"].size(), 21u);
    for (const auto& p : agent["positions"]) {
      ASSERT_EQ(p.size(), 2u);
      EXPECT_TRUE(p[0].is_number() && p[1].is_number());
    }
  }
  EXPECT_EQ(json["agents"][0]["positions"][20],
            nlohmann::json::array({10.0, 0.0}));
  // The straight line through the box: the verifier says violated (2),
  // not unreadable.
  EXPECT_EQ(Run({"verify", scenario.string(), plan}), 2) << out_ << err_;
}

// --method overrides the scenario's solver.method: the solve equals the
// one of a scenario that sets that method itself.
TEST_F(Cli, MethodOverridesTheScenario) {
  const std::string base = kMapWithMeeting;
  const auto admm = Write("admm.yaml", base + "solver: {method: admm}\n");
  const auto al =
      Write("al.yaml", base + "solver: {method: augmented_lagrangian}\n");
  const auto solve = [&](const fs::path& scenario,
                         std::vector<std::string> extra, const char* plan) {
    std::vector<std::string> args = {"solve", scenario.string(), "-o",
                                     Path(plan).string(), "--straight-line"};
    args.insert(args.end(), extra.begin(), extra.end());
    EXPECT_EQ(Run(args), 0) << err_;
    return ReadJson(Path(plan));
  };
  const auto own_al = solve(al, {}, "al.json");
  const auto own_admm = solve(admm, {}, "admm.json");
  const auto to_al =
      solve(admm, {"--method", "augmented_lagrangian"}, "1.json");
  const auto to_admm = solve(al, {"--method", "admm"}, "2.json");
  EXPECT_EQ(to_al["agents"], own_al["agents"]);
  EXPECT_EQ(to_al["iterations"], own_al["iterations"]);
  EXPECT_EQ(to_admm["agents"], own_admm["agents"]);
  EXPECT_EQ(to_admm["iterations"], own_admm["iterations"]);
  EXPECT_NE(own_al["agents"], own_admm["agents"]);
  EXPECT_EQ(Run({"solve", al.string(), "-o", Path("3.json").string(),
                 "--method", "newton"}),
            64);
  EXPECT_FALSE(fs::exists(Path("3.json")));
}

TEST_F(Cli, MaxMemoryRefusesWithoutWriting) {
  const auto scenario = Write("long.yaml", kLong);
  // Refused by the loader, from the sizes alone.
  EXPECT_EQ(Run({"solve", scenario.string(), "-o", Path("p.json").string(),
                 "--max-memory", "2kib"}),
            69);
  EXPECT_FALSE(fs::exists(Path("p.json")));
  // Within the sizes' floor, refused by the solver's whole estimate.
  EXPECT_EQ(Run({"solve", scenario.string(), "-o", Path("p.json").string(),
                 "--max-memory", "200kib"}),
            69);
  EXPECT_FALSE(fs::exists(Path("p.json")));
  EXPECT_NE(err_.find("max_memory_bytes = 204800"), std::string::npos) << err_;
  EXPECT_EQ(Run({"solve", scenario.string(), "-o", Path("p.json").string(),
                 "--max-memory", "lots"}),
            64);
  EXPECT_EQ(Run({"solve", scenario.string(), "-o", Path("p.json").string(),
                 "--max-memory", "4GiB", "--max-iterations", "2"}),
            1)
      << err_;
  EXPECT_TRUE(fs::exists(Path("p.json")));
}

TEST_F(Cli, InfeasibleExitsOneAndVerifyFails) {
  const auto scenario = Write("apart.yaml", kInfeasible);
  EXPECT_EQ(Run({"solve", scenario.string(), "-o", Path("p.json").string()}), 1)
      << err_;
  const auto plan = ReadJson(Path("p.json"));
  EXPECT_NE(plan["status"], ToString(SolverStatus::kConverged));
  if (plan["status"] == ToString(SolverStatus::kInfeasible)) {
    EXPECT_FALSE(plan["infeasible"].empty());
  }
  EXPECT_EQ(Run({"verify", scenario.string(), Path("p.json").string()}), 2);
}

TEST_F(Cli, BadInputsAndOutputs) {
  const auto bad = Write("bad.yaml", std::string(kEasy) + "horizn: 3\n");
  EXPECT_EQ(Run({"solve", bad.string(), "-o", Path("p.json").string()}), 65);
  EXPECT_NE(err_.find("bad.yaml:"), std::string::npos) << err_;
  EXPECT_NE(err_.find("horizn"), std::string::npos) << err_;
  EXPECT_EQ(
      Run({"solve", Path("none.yaml").string(), "-o", Path("p.json").string()}),
      66);
  const auto easy = Write("easy.yaml", kEasy);
  EXPECT_EQ(Run({"solve", easy.string(), "-o",
                 Path("no/such/folder/p.json").string()}),
            73);
  EXPECT_EQ(Run({"solve", easy.string(), "-o", Path("p.json").string(), "--svg",
                 Path("no/such/f.svg").string()}),
            73);
  EXPECT_FALSE(fs::exists(Path("p.json")));  // checked before solving
  EXPECT_EQ(Run({"verify", easy.string(), Path("none.json").string()}), 66);
  Write("broken.json", "{\"format\": \"vigil-plan/1\", ");
  EXPECT_EQ(Run({"verify", easy.string(), Path("broken.json").string()}), 65);
  EXPECT_EQ(Run({"render", easy.string(), Path("broken.json").string(), "-o",
                 Path("f.svg").string()}),
            65);
  EXPECT_FALSE(fs::exists(Path("f.svg")));
  // Only the files this test wrote are there: no temporaries left.
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
        << entry.path();
  }
}

TEST_F(Cli, WarmStartsFromScenarioOrCommandLine) {
  const auto first = Write("easy.yaml", kEasy);
  ASSERT_EQ(Run({"solve", first.string(), "-o", Path("first.json").string()}),
            0);
  // initial.plan is relative to the scenario file.
  const auto second = Write(
      "second.yaml", std::string(kEasy) + "initial: {plan: first.json}\n");
  EXPECT_EQ(
      Run({"solve", second.string(), "-o", Path("second.json").string(), "-v"}),
      0)
      << err_;
  // Same constraints as the first solve: its ADMM state is reused too.
  EXPECT_NE(err_.find("positions and solver state"), std::string::npos) << err_;
  // A missing initial plan says how to proceed; --straight-line ignores it.
  fs::remove(Path("first.json"));
  EXPECT_EQ(Run({"solve", second.string(), "-o", Path("x.json").string()}), 66);
  EXPECT_NE(err_.find("--initial"), std::string::npos) << err_;
  EXPECT_EQ(Run({"solve", second.string(), "-o", Path("x.json").string(),
                 "--straight-line"}),
            0);
  EXPECT_EQ(Run({"solve", second.string(), "-o", Path("y.json").string(),
                 "--initial", Path("second.json").string()}),
            0);
  EXPECT_EQ(Run({"solve", second.string(), "-o", Path("y.json").string(),
                 "--initial", Path("x.json").string(), "--straight-line"}),
            64);
}

// Kills the child on the way out unless it was reaped: a failed assertion
// must not leave a solver running.
struct ChildGuard {
  pid_t pid;
  bool reaped = false;
  ~ChildGuard() {
    if (!reaped) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
};

class CliSignal : public Cli, public ::testing::WithParamInterface<int> {};

TEST_P(CliSignal, StopsAtAnIterationAndWritesThePlan) {
  const auto scenario = Write("long.yaml", kLong);
  const std::string plan = Path("p.json").string();
  const std::string err = Path("stderr").string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (!std::freopen(err.c_str(), "w", stderr) ||
        !std::freopen("/dev/null", "w", stdout)) {
      ::_exit(126);
    }
    ::execl(VIGIL_CLI, VIGIL_CLI, "solve", scenario.c_str(), "-o", plan.c_str(),
            "-v", "--time-limit", "120", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ChildGuard guard{child};
  // Wait until the solver has printed iterations, then signal.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int status = 0;
  for (;;) {
    ASSERT_EQ(::waitpid(child, &status, WNOHANG), 0)
        << "vigil ended early: " << Read(err);
    const std::string log = Read(err);
    if (std::count(log.begin(), log.end(), '\n') >= 4 ||
        std::chrono::steady_clock::now() > deadline) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(::kill(child, GetParam()), 0);
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  guard.reaped = true;
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const auto json = ReadJson(plan);
  EXPECT_EQ(json["status"], ToString(SolverStatus::kUserStop));
  EXPECT_GE(json["iterations"].get<int>(), 1);
  EXPECT_NE(Read(err).find("stopped by signal"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Cli, CliSignal, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return info.param == SIGINT ? "Sigint" : "Sigterm";
                         });

}  // namespace
}  // namespace vigil

namespace vigil {
namespace {

TEST_F(Cli, GenerateWritesAReproducibleLoadableScenario) {
  const std::string a = Path("a.yaml").string(), b = Path("b.yaml").string();
  ASSERT_EQ(Run({"generate", "--agents", "6", "--steps", "30", "--seed", "4",
                 "-o", a}),
            0)
      << err_;
  ASSERT_EQ(Run({"generate", "--agents", "6", "--steps", "30", "--seed", "4",
                 "-o", b}),
            0);
  EXPECT_EQ(Read(a), Read(b));
  EXPECT_NE(Read(a).find("format: vigil-scenario/1"), std::string::npos);
  // The generated file is accepted by the other commands: verify its
  // straight-line solve output exists after a short solve.
  EXPECT_NE(
      Run({"solve", a, "-o", Path("p.json").string(), "--max-iterations", "2"}),
      65)
      << err_;
  EXPECT_TRUE(fs::exists(Path("p.json")));
  EXPECT_EQ(Run({"generate", "--agents", "0", "--steps", "30", "-o",
                 Path("c.yaml").string()}),
            64);
  EXPECT_NE(err_.find("agents"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Path("c.yaml")));
  EXPECT_EQ(Run({"generate", "--agents", "3", "--steps", "30", "-o",
                 Path("no/such/folder/c.yaml").string()}),
            73);
}

// No output replaces an input, and no two outputs are one file, however
// the path is spelt: ./x, d/../x, a hard link or a symbolic link.
TEST_F(Cli, OutputsNeverReplaceInputsOrEachOther) {
  const auto scenario = Write("s.yaml", kEasy);
  const std::string original = Read(scenario);
  ASSERT_EQ(Run({"solve", scenario.string(), "-o", Path("p.json").string()}),
            0);
  const std::string plan = Read(Path("p.json"));
  fs::create_directory(Path("d"));
  fs::create_hard_link(scenario, Path("hard.yaml"));
  fs::create_symlink(scenario, Path("soft.yaml"));
  const std::string s = scenario.string(), p = Path("p.json").string();
  const std::string spelt_p = (dir_ / "d" / ".." / "p.json").string();
  const std::vector<std::vector<std::string>> clobbering = {
      {"solve", s, "-o", s},
      {"solve", s, "-o", (dir_ / "." / "s.yaml").string()},
      {"solve", s, "-o", (dir_ / "d" / ".." / "s.yaml").string()},
      {"solve", s, "-o", Path("hard.yaml").string()},
      {"solve", Path("soft.yaml").string(), "-o", s},
      {"solve", s, "-o", Path("q.json").string(), "--svg", s},
      {"solve", s, "-o", Path("q.json").string(), "--csv", s},
      {"solve", s, "-o", p, "--svg", spelt_p},
      {"solve", s, "-o", p, "--csv", p},
      {"solve", s, "-o", Path("n.json").string(), "--svg",
       (dir_ / "d" / ".." / "n.json").string()},  // two new files, one path
      {"solve", s, "-o", p, "--initial", spelt_p},
      {"render", s, p, "-o", p},
      {"render", s, p, "-o", spelt_p},
      {"render", s, p, "-o", s},
  };
  for (const auto& args : clobbering) {
    EXPECT_EQ(Run(args), 73) << args[3] << " " << err_;
  }
  EXPECT_EQ(Read(scenario), original);
  EXPECT_EQ(Read(Path("p.json")), plan);
  EXPECT_FALSE(fs::exists(Path("q.json")));
  EXPECT_FALSE(fs::exists(Path("n.json")));
}

// The output rule: regular files only.  Devices, FIFOs, symbolic links and
// an empty name are refused before solving; the special file stays.
TEST_F(Cli, OutputsAreRegularFilesOnly) {
  const auto scenario = Write("s.yaml", kEasy);
  ASSERT_EQ(::mkfifo(Path("fifo").c_str(), 0600), 0);
  Write("real.json", "keep");
  fs::create_symlink(Path("real.json"), Path("link.json"));
  std::vector<std::string> targets = {Path("fifo").string(),
                                      Path("link.json").string(), "", dir_};
  for (const char* device : {"/dev/null", "/dev/full", "/dev/stdout"}) {
    if (fs::exists(device)) targets.push_back(device);
  }
  for (const std::string& target : targets) {
    EXPECT_EQ(Run({"solve", scenario.string(), "-o", target}), 73) << target;
    EXPECT_TRUE(out_.empty()) << target << ": solved anyway";
    EXPECT_EQ(Run({"solve", scenario.string(), "-o", Path("p.json").string(),
                   "--svg", target}),
              73)
        << target;
    EXPECT_EQ(Run({"generate", "--agents", "2", "--steps", "5", "-o", target}),
              73)
        << target;
  }
  EXPECT_TRUE(fs::is_fifo(Path("fifo")));
  EXPECT_TRUE(fs::is_symlink(Path("link.json")));
  EXPECT_EQ(Read(Path("real.json")), "keep");
  if (fs::exists("/dev/null")) {
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
  }
  EXPECT_FALSE(fs::exists(Path("p.json")));
}

// Inputs that are not regular files are refused (66) without blocking.
TEST_F(Cli, InputsAreRegularFilesOnly) {
  ASSERT_EQ(::mkfifo(Path("fifo.yaml").c_str(), 0600), 0);
  for (const std::string& input : {Path("fifo.yaml").string(), dir_.string()}) {
    EXPECT_EQ(Run({"solve", input, "-o", Path("p.json").string()}), 66)
        << input;
  }
}

// Numeric options: no wrap-around, no NaN, no unbounded counts; the usage
// error (64) comes before any work and its message stays short.
TEST_F(Cli, OptionValuesAreCheckedAndBounded) {
  const auto s = Write("s.yaml", kEasy).string();
  const std::string p = Path("p.json").string();
  const std::vector<std::vector<std::string>> usage = {
      {"solve", s, "-o", p, "--max-memory", "-1"},
      {"solve", s, "-o", p, "--max-memory", "-18446744073709551615"},
      {"solve", s, "-o", p, "--max-memory", "18446744073709551617"},
      {"solve", s, "-o", p, "--max-memory", "0"},
      {"solve", s, "-o", p, "--max-memory", "1e400"},
      {"solve", s, "-o", p, "--threads", "10000"},
      {"solve", s, "-o", p, "--threads", "-1"},
      {"solve", s, "-o", p, "--time-limit", "nan"},
      {"solve", s, "-o", p, "--time-limit", "inf"},
      {"solve", s, "-o", p, "--time-limit", "-1"},
      {"solve", s, "-o", p, "--max-iterations", "1e999"},
      {"verify", s, p, "--tolerance", "nan"},
      {"verify", s, p, "--tolerance", "-1"},
      {"generate", "--agents", "1000000000", "--steps", "10", "-o", p},
      {"generate", "--agents", "10", "--steps", "1000000000", "-o", p},
  };
  for (const auto& args : usage) {
    EXPECT_EQ(Run(args), 64) << args[args.size() - 2] << " " << args.back();
    EXPECT_LT(err_.size(), 400u) << err_;
  }
  EXPECT_FALSE(fs::exists(Path("p.json")));
  EXPECT_EQ(
      Run({"solve", s, "-o", p, "--threads", "2", "--max-memory", "1.5GiB"}), 0)
      << err_;
}

// Sizes are refused from the file's numbers, before allocating for them:
// the horizon cap (65) and the memory they need (69), quickly.
TEST_F(Cli, HugeSizesAreRefusedBeforeAllocation) {
  const std::string one_agent =
      "format: vigil-scenario/1\ndimension: 2\nmax_step: 1\n"
      "agents: [{name: a, start: [0, 0]}]\n";
  const auto huge = Write("huge.yaml", one_agent + "horizon: 1000000000\n");
  EXPECT_EQ(Run({"solve", huge.string(), "-o", Path("p.json").string()}), 65);
  EXPECT_EQ(Run({"solve", huge.string(), "-o", Path("p.json").string(),
                 "--max-memory", "1GiB"}),
            65);
  const auto large = Write("large.yaml", one_agent + "horizon: 1000000\n");
  EXPECT_EQ(Run({"solve", large.string(), "-o", Path("p.json").string(),
                 "--max-memory", "100MiB"}),
            69);
  const auto grid =
      Write("grid.yaml",
            one_agent +
                "horizon: 10\n"
                "map: {grid: {min: [0, 0], max: [9999, 9999], spacing: 1}}\n");
  EXPECT_EQ(Run({"solve", grid.string(), "-o", Path("p.json").string(),
                 "--max-memory", "1000000000"}),
            69);
  EXPECT_FALSE(fs::exists(Path("p.json")));
}

// A warm start whose solver state cannot be used is said on stderr; the
// exit code is that of the solve.
TEST_F(Cli, IgnoredWarmStartStateIsReported) {
  const auto scenario = Write("s.yaml", kEasy);
  ASSERT_EQ(
      Run({"solve", scenario.string(), "-o", Path("first.json").string()}), 0);
  ASSERT_EQ(Run({"solve", scenario.string(), "-o", Path("warm.json").string(),
                 "--initial", Path("first.json").string()}),
            0);
  EXPECT_EQ(err_.find("warning"), std::string::npos) << err_;
  // A state the solver refuses (one penalty too many) and a state whose
  // layout does not match: both are dropped, neither silently.
  nlohmann::json extra = ReadJson(Path("first.json"));
  ASSERT_TRUE(extra.contains("solver_state"));
  extra["solver_state"]["rho"].push_back(1.0);
  Write("extra.json", extra.dump());
  nlohmann::json renamed = ReadJson(Path("first.json"));
  renamed["solver_state"]["layout"][0]["name"] = "other";
  Write("renamed.json", renamed.dump());
  for (const char* initial : {"extra.json", "renamed.json"}) {
    EXPECT_EQ(Run({"solve", scenario.string(), "-o", Path("x.json").string(),
                   "--initial", Path(initial).string()}),
              0)
        << initial;
    EXPECT_NE(err_.find("warning"), std::string::npos) << initial << err_;
  }
}

// Names cannot carry terminal controls into verify's table.
TEST_F(Cli, VerifyPrintsNoControlCharacters) {
  const auto scenario = Write("s.yaml", kEasy);
  ASSERT_EQ(Run({"solve", scenario.string(), "-o", Path("p.json").string()}),
            0);
  const auto escape =
      Write("e.yaml", std::string(kEasy) +
                          "waypoints: [{name: \"w\\e[2J\", point: "
                          "[2, 0], radius: 1}]\n");
  EXPECT_EQ(Run({"verify", escape.string(), Path("p.json").string()}), 65);
  EXPECT_EQ(err_.find('\x1b'), std::string::npos);
  EXPECT_EQ(Run({"verify", scenario.string(), Path("p.json").string()}), 0);
  EXPECT_EQ(out_.find('\x1b'), std::string::npos);
}

}  // namespace
}  // namespace vigil
