#include "vigil/information_objective.h"

#include <stdexcept>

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
  internal::InformationFilter filter(impl_->model, q, options.num_threads);
  if (gradient) filter.AddGradient(gradient);
  return filter.Cost();
}

void InformationObjective::AddCurvature(const Trajectory& q, double* blocks,
                                        const EvaluateOptions& options) const {
  impl_->CheckShape(q);
  internal::InformationFilter filter(impl_->model, q, options.num_threads);
  filter.AddCurvature(blocks);
}

std::vector<double> InformationObjective::FinalInformation(
    const Trajectory& q, const EvaluateOptions& options) const {
  impl_->CheckShape(q);
  return internal::InformationFilter(impl_->model, q, options.num_threads)
      .final_map();
}

InformationStatistics InformationObjective::Statistics(
    const Trajectory& q, const EvaluateOptions& options) const {
  impl_->CheckShape(q);
  return internal::InformationFilter(impl_->model, q, options.num_threads)
      .Statistics();
}

}  // namespace vigil
