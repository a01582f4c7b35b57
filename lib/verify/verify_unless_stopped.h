// The verifier with a stop check, for verifications inside a solve that a
// stop may cut short (the standalone Verify() always runs to the end).
#ifndef VIGIL_VERIFY_VERIFY_UNLESS_STOPPED_H_
#define VIGIL_VERIFY_VERIFY_UNLESS_STOPPED_H_

#include <functional>
#include <optional>

#include "vigil/problem.h"
#include "vigil/trajectory.h"
#include "vigil/verifier.h"

namespace vigil::internal {

// Verify(problem, q), calling `stopped` (may be empty: never) before each
// constraint and every kRowsPerStopCheck start and goal rows; nullopt as
// soon as it returns true.  A report it returns is Verify()'s, row for row.
std::optional<VerificationReport> VerifyUnlessStopped(
    const Problem& problem, const Trajectory& q,
    const std::function<bool()>& stopped);

inline constexpr int kRowsPerStopCheck = 1024;

}  // namespace vigil::internal

#endif  // VIGIL_VERIFY_VERIFY_UNLESS_STOPPED_H_
