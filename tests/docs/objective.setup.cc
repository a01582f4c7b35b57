// docs/objective.md's examples add terms to a `problem` of 2-D agents.
vigil::Problem problem(/*dimension=*/2, /*horizon=*/20, /*max_step=*/1.0);
problem.AddAgent({"r1", Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10), {}});
