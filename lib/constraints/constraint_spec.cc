// The Validate() rules of the built-in constraint specs.
#include "vigil/constraint_spec.h"

#include <cmath>
#include <sstream>

namespace vigil {
namespace {

std::ostream& operator<<(std::ostream& out, const Eigen::VectorXd& v) {
  out << "[";
  for (int i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  return out << "]";
}

std::ostream& operator<<(std::ostream& out, StepWindow w) {
  return out << "[" << w.first << ", " << w.last << "]";
}

std::ostream& operator<<(std::ostream& out, const std::array<int, 2>& a) {
  return out << "[" << a[0] << ", " << a[1] << "]";
}

// Keeps the first failed rule as "field = value: rule".
class RuleCheck {
 public:
  template <class T>
  RuleCheck& Require(bool ok, const char* field, const T& value,
                     const char* rule) {
    if (ok || !message_.empty()) return *this;
    std::ostringstream out;
    out << field << " = " << value << ": " << rule;
    message_ = out.str();
    return *this;
  }
  std::string message() const { return message_; }

 private:
  std::string message_;
};

bool Positive(double x) { return std::isfinite(x) && x > 0.0; }
bool NonNegative(double x) { return std::isfinite(x) && x >= 0.0; }
bool Ordered(StepWindow w) { return 0 <= w.first && w.first <= w.last; }

constexpr const char* kPositive = "must be finite and > 0";
constexpr const char* kNonNegative = "must be finite and >= 0";
constexpr const char* kWindow = "must satisfy 0 <= first <= last";
constexpr const char* kAgent = "must be an agent index >= 0";

}  // namespace

std::string TravelBoundSpec::Validate() const {
  return RuleCheck()
      .Require(agent >= 0, "agent", agent, kAgent)
      .Require(Positive(max_step), "max_step", max_step, kPositive)
      .message();
}

std::string ZoneSpec::Validate() const {
  return RuleCheck()
      .Require(NonNegative(options.margin), "margin", options.margin,
               kNonNegative)
      .Require(options.all_terms_up_to >= ZoneOptions::kBroadPhase,
               "all_terms_up_to", options.all_terms_up_to,
               "must be >= -1 (ZoneOptions::kBroadPhase)")
      .message();
}

std::string WaypointSpec::Validate() const {
  RuleCheck check;
  check.Require(point.allFinite(), "point", point, "must be finite")
      .Require(NonNegative(radius), "radius", radius, kNonNegative)
      .Require(Ordered(window), "window", window, kWindow);
  for (const int a : agents) check.Require(a >= 0, "agents", a, kAgent);
  return check.message();
}

std::string MeetingSpec::Validate() const {
  return RuleCheck()
      .Require(agents[0] >= 0 && agents[1] >= 0, "agents", agents, kAgent)
      .Require(agents[0] != agents[1], "agents", agents,
               "an agent cannot meet itself")
      .Require(Ordered(window), "window", window, kWindow)
      .Require(NonNegative(distance), "distance", distance, kNonNegative)
      .message();
}

std::string BoundsSpec::Validate() const {
  return RuleCheck()
      .Require(min.allFinite(), "min", min, "must be finite")
      .Require(max.allFinite(), "max", max, "must be finite")
      .Require(max.size() == min.size(), "max", max,
               "must have as many coordinates as min")
      .Require(max.size() != min.size() || (min.array() <= max.array()).all(),
               "max", max, "must be >= min in every coordinate")
      .message();
}

std::string SeparationSpec::Validate() const {
  return RuleCheck()
      .Require(Positive(distance), "distance", distance, kPositive)
      .message();
}

std::string ReachSetSpec::Validate() const {
  return RuleCheck()
      .Require(agent >= 0, "agent", agent, kAgent)
      .Require(step_from >= 0, "step_from", step_from, "must be >= 0")
      .Require(step_to > step_from, "step_to", step_to, "must be > step_from")
      .Require(Positive(max_step), "max_step", max_step, kPositive)
      .Require(NonNegative(margin), "margin", margin, kNonNegative)
      .message();
}

std::string Validate(const ConstraintSpec& spec) {
  return std::visit([](const auto& s) { return s.Validate(); }, spec);
}

}  // namespace vigil
