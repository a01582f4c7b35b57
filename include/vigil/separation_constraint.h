// The built-in constraint SeparationConstraint; its parameters are its spec
// (vigil/constraint_spec.h).  vigil/constraints.h includes the headers of
// the kinds of paper section VI.
#ifndef VIGIL_SEPARATION_CONSTRAINT_H_
#define VIGIL_SEPARATION_CONSTRAINT_H_

#include <memory>
#include <span>
#include <string>
#include <unordered_set>
#include <vector>

#include "vigil/constraint.h"

namespace vigil {

// Every pair of agents at least `distance` apart at every step and on every
// segment (agents moving linearly and simultaneously between steps).  Terms
// exist only for pairs that a broad phase (spatial hash) finds within reach;
// UpdateTerms() appends pairs as the trajectory moves.
class SeparationConstraint
    : public internal::BuiltinConstraint<SeparableConstraint, SeparationSpec> {
 public:
  SeparationConstraint(std::string name, int dimension, double distance,
                       int num_agents, int horizon,
                       std::vector<double> max_steps);
  std::string type() const override { return "separation"; }
  void EvaluateTerm(int t, const double* x, double* d,
                    double* jacobian) const override;
  void ProjectTerm(int t, const double* v, double* z) const override;
  bool RestoreTerm(std::span<const PositionRef> stencil) override;
  std::unique_ptr<Constraint> Clone() const override;
  double distance() const { return params().distance; }
  // Pairs whose positions at a step are within this distance get terms for
  // both segments ending at that step: distance + 2 max(max_steps).
  double activation_radius() const { return activation_radius_; }

 protected:
  bool DoUpdateTerms(const Trajectory& q,
                     const TermUpdateOptions& options) override;

 private:
  // Key of the term for agents a < b on segment j -> j+1.
  unsigned long long Key(int a, int b, int segment) const;
  // Appends to new_keys_ the keys of absent terms near step `step`.
  void CollectCandidates(const Trajectory& q, int step);

  int num_agents_, horizon_;
  std::vector<double> max_steps_;
  double activation_radius_ = 0.0;
  std::unordered_set<unsigned long long> term_keys_;  // terms present
  // Scratch buffers of UpdateTerms, kept to avoid reallocation: the spatial
  // hash of one step (bucket heads, chains, cell coordinates per agent) and
  // the keys found.
  std::vector<int> bucket_head_, next_in_bucket_;
  std::vector<long long> cell_coords_;
  std::vector<unsigned long long> new_keys_;
};

}  // namespace vigil

#endif  // VIGIL_SEPARATION_CONSTRAINT_H_
