// Verify(): one row per fixed position and per constraint, dispatched on the
// built-in constraint kinds' specs.
#include <cmath>
#include <limits>
#include <variant>

#include "verify/measure_context.h"
#include "verify/measures.h"
#include "verify/verify_unless_stopped.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

using internal::MeasureContext;

// The verifier's measure of each built-in kind, chosen by overload on its
// spec (a kind without one does not compile), or the constraint's own
// projection for a user's.
ConstraintViolation MeasureConstraint(const MeasureContext& ctx,
                                      const Constraint& c) {
  if (c.spec() == nullptr) return internal::MeasureByOwnProjection(ctx, c);
  return std::visit(
      [&](const auto& spec) { return internal::Measure(ctx, spec); },
      *c.spec());
}

// The worst row; a NaN violation (overflow in extreme but finite data)
// reads as violated.
void Summarize(VerificationReport* report) {
  for (ConstraintViolation& row : report->constraints) {
    if (std::isnan(row.violation)) {
      row.violation = std::numeric_limits<double>::infinity();
    }
    if (row.violation > report->worst) {
      report->worst = row.violation;
      report->worst_name = row.name;
    }
  }
}

}  // namespace

namespace internal {

std::optional<VerificationReport> VerifyUnlessStopped(
    const Problem& problem, const Trajectory& q,
    const std::function<bool()>& stopped) {
  const MeasureContext ctx(problem, q);
  VerificationReport report;
  for (int a = 0; a < problem.num_agents(); ++a) {
    if (stopped && a % kRowsPerStopCheck == 0 && stopped()) return std::nullopt;
    report.constraints.push_back(MeasureStart(ctx, a));
    if (problem.agent(a).goal) {
      report.constraints.push_back(MeasureGoal(ctx, a));
    }
  }
  for (int i = 0; i < problem.num_constraints(); ++i) {
    if (stopped && stopped()) return std::nullopt;
    const Constraint& c = problem.constraint(i);
    ConstraintViolation row = MeasureConstraint(ctx, c);
    row.name = c.name();
    row.type = c.type();
    report.constraints.push_back(std::move(row));
  }
  Summarize(&report);
  return report;
}

}  // namespace internal

VerificationReport Verify(const Problem& problem, const Trajectory& q) {
  return *internal::VerifyUnlessStopped(problem, q, {});
}

}  // namespace vigil
