#include "vigil/information_objective.h"

#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "objective/information_filter.h"
#include "objective/map_locations.h"
#include "vigil/trajectory.h"

namespace vigil {
namespace {

std::vector<double> Pack(const std::vector<Eigen::VectorXd>& locations) {
  std::vector<double> packed;
  packed.reserve(locations.size() * locations[0].size());
  for (const auto& c : locations)
    packed.insert(packed.end(), c.begin(), c.end());
  return packed;
}

const InformationOptions& Validated(const InformationOptions& options) {
  if (std::string m = options.Validate(); !m.empty()) {
    throw std::invalid_argument("InformationObjective: " + m);
  }
  return options;
}

// Workspaces for evaluations: one per concurrent caller, kept between calls
// so that repeated evaluations reuse their buffers.
struct WorkspacePool {
  std::mutex mutex;
  std::vector<std::unique_ptr<internal::InformationWorkspace>> owned;
  std::vector<internal::InformationWorkspace*> idle;  // capacity >= owned
};

// Borrows an idle workspace from the pool (or a new one) for one evaluation
// and returns it afterwards.
class BorrowedWorkspace {
 public:
  explicit BorrowedWorkspace(WorkspacePool* pool) : pool_(pool) {
    const std::lock_guard<std::mutex> lock(pool_->mutex);
    if (pool_->idle.empty()) {
      pool_->owned.push_back(
          std::make_unique<internal::InformationWorkspace>());
      pool_->idle.reserve(pool_->owned.size());  // returning cannot throw
      workspace_ = pool_->owned.back().get();
    } else {
      workspace_ = pool_->idle.back();
      pool_->idle.pop_back();
    }
  }
  ~BorrowedWorkspace() {
    const std::lock_guard<std::mutex> lock(pool_->mutex);
    pool_->idle.push_back(workspace_);
  }
  BorrowedWorkspace(const BorrowedWorkspace&) = delete;
  BorrowedWorkspace& operator=(const BorrowedWorkspace&) = delete;
  internal::InformationWorkspace* get() { return workspace_; }

 private:
  WorkspacePool* pool_;
  internal::InformationWorkspace* workspace_;
};

}  // namespace

struct InformationObjective::Impl {
  explicit Impl(const InformationOptions& options)
      : locations(internal::MapLocations(options)),
        model(options, Pack(locations), static_cast<int>(locations[0].size())) {
  }

  void CheckShape(const Trajectory& q) const {
    if (q.dimension() != model.dimension) {
      throw std::invalid_argument(
          "InformationObjective: trajectory dimension " +
          std::to_string(q.dimension()) + " differs from the map's " +
          std::to_string(model.dimension));
    }
  }

  std::vector<Eigen::VectorXd> locations;
  internal::InformationModel model;
  WorkspacePool workspaces;
};

InformationObjective::InformationObjective(InformationOptions options)
    : options_(Validated(options)), impl_(std::make_unique<Impl>(options_)) {}

InformationObjective::~InformationObjective() = default;

const std::vector<Eigen::VectorXd>& InformationObjective::locations() const {
  return impl_->locations;
}

int InformationObjective::dimension() const { return impl_->model.dimension; }

double InformationObjective::Evaluate(const Trajectory& q, double* gradient,
                                      const EvaluateOptions& options) const {
  impl_->CheckShape(q);
  BorrowedWorkspace workspace(&impl_->workspaces);
  internal::InformationFilter filter(impl_->model, q, options, workspace.get());
  if (gradient) filter.AddGradient(gradient);
  return filter.Cost();
}

void InformationObjective::AddCurvature(const Trajectory& q, double* blocks,
                                        const EvaluateOptions& options) const {
  impl_->CheckShape(q);
  BorrowedWorkspace workspace(&impl_->workspaces);
  internal::InformationFilter filter(impl_->model, q, options, workspace.get());
  filter.AddCurvature(blocks);
}

std::vector<double> InformationObjective::FinalInformation(
    const Trajectory& q, const EvaluateOptions& options) const {
  impl_->CheckShape(q);
  BorrowedWorkspace workspace(&impl_->workspaces);
  return internal::InformationFilter(impl_->model, q, options, workspace.get())
      .final_map();
}

InformationStatistics InformationObjective::Statistics(
    const Trajectory& q, const EvaluateOptions& options) const {
  impl_->CheckShape(q);
  BorrowedWorkspace workspace(&impl_->workspaces);
  return internal::InformationFilter(impl_->model, q, options, workspace.get())
      .Statistics();
}

}  // namespace vigil
