// The set-up shared by the IPOPT peer benchmark and its test: the generated
// problem family and IPOPT's options.
#ifndef VIGIL_BENCH_IPOPT_PEER_SETUP_H_
#define VIGIL_BENCH_IPOPT_PEER_SETUP_H_

#include <IpOptionsList.hpp>

#include "vigil/generator.h"

namespace vigil::bench {

// Feasibility both solvers must reach, metres (the verifier's measure).
inline constexpr double kPeerFeasibility = 1e-6;

// The generated family of issue "Scale and speed" (seed 2026), with zones
// and waypoints off (they have no smooth form) and meetings on.
GeneratorOptions PeerGeneratorOptions(int agents, int steps);

// IPOPT's CPU-time cap for a size, seconds: 60 at 3x40, 120 at 10x100, 300
// at 30x300, 600 at 100x1000 ($VIGIL_IPOPT_MAX_CPU_TIME overrides).
double PeerCpuLimit(int agents, int steps);

// Limited-memory Hessian; constr_viol_tol from the smallest row radius so
// that every |p - p'|^2 <= r^2 row holds to kPeerFeasibility / 2 metres;
// tol 1e-6; the CPU-time cap.  $VIGIL_IPOPT_PRINT_LEVEL (default 0),
// $VIGIL_IPOPT_MU_STRATEGY (default monotone:
// half the iterations of adaptive at 3x40) and $VIGIL_IPOPT_TOL override.
void SetPeerIpoptOptions(double smallest_radius, double cpu_limit,
                         Ipopt::OptionsList* options);

}  // namespace vigil::bench

#endif  // VIGIL_BENCH_IPOPT_PEER_SETUP_H_
