// The paper's experiments (section VII) as problems, with the authors' exact
// setup (the authors' saved runs are described in the fixtures' README).
#ifndef VIGIL_TESTS_SOLVER_PAPER_SCENARIOS_H_
#define VIGIL_TESTS_SOLVER_PAPER_SCENARIOS_H_

#include <memory>

#include "vigil/vigil.h"

namespace vigil::testing {

inline InformationOptions PaperInformation() {
  InformationOptions info;
  info.grid = MapGrid{Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10), 1.0};
  info.sigma = 1.0;
  info.gain = 1.0;
  info.process_noise = 0.01;
  info.softmin_temperature = 1.0;
  info.fusion = Fusion::kPerAgent;
  return info;
}

// Test 1: 3 agents, T = 40, travel 0.5, keep-in [0, 10]^2, information.
inline Problem PaperBaseline() {
  Problem problem(2, 40, 0.5);
  const Eigen::Vector2d starts[] = {{0, 0}, {10, 0}, {5, 0}};
  const Eigen::Vector2d goals[] = {{10, 10}, {4, 5}, {5, 10}};
  for (int a = 0; a < 3; ++a) {
    problem.AddAgent(
        Agent{"agent" + std::to_string(a + 1), starts[a], goals[a], {}});
  }
  problem.AddBounds("map", Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10));
  problem.AddObjectiveTerm(
      std::make_unique<InformationObjective>(PaperInformation()));
  return problem;
}

// Test 2: test 1 plus two boxes and a meeting of agents 1 and 2.
inline void AddPaperTest2(Problem* problem) {
  problem->AddZone(
      "box1", ConvexZone::Box(Eigen::Vector2d(6, -1), Eigen::Vector2d(8, 4)));
  problem->AddZone("box2", ConvexZone::Box(Eigen::Vector2d(0.5, 6),
                                           Eigen::Vector2d(2, 7.5)));
  problem->AddMeeting("meet12", 0, 1, StepWindow{22, 28}, 0.1);
}

// Test 3: test 2 plus a waypoint at (7, 7) and a meeting of agents 1 and 3.
inline void AddPaperTest3(Problem* problem) {
  problem->AddWaypoint("waypoint77", Eigen::Vector2d(7, 7), 0.1,
                       StepWindow{0, 40});
  problem->AddMeeting("meet13", 0, 2, StepWindow{33, 37}, 0.1);
}

}  // namespace vigil::testing

#endif  // VIGIL_TESTS_SOLVER_PAPER_SCENARIOS_H_
