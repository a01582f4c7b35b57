// InformationOptions::Validate and the map locations.
#include <gtest/gtest.h>

#include <limits>

#include "objective/map_locations.h"
#include "vigil/information_objective.h"

namespace vigil {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

Eigen::VectorXd Vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(v.size());
  int i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

InformationOptions Valid() {
  InformationOptions o;
  o.grid = MapGrid{Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10), 1.0};
  return o;
}

TEST(InformationOptions, DefaultsWithGridAreValid) {
  EXPECT_EQ(Valid().Validate(), "");
}

TEST(InformationOptions, MessagesNameTheField) {
  struct Bad {
    void (*apply)(InformationOptions&);
    std::string expected;
  };
  const Bad cases[] = {
      {[](InformationOptions& o) { o.sigma = -1; }, "sigma = -1: must be > 0"},
      {[](InformationOptions& o) { o.gain = 0; }, "gain = 0: must be > 0"},
      {[](InformationOptions& o) { o.process_noise = -0.5; },
       "process_noise = -0.5: must be >= 0"},
      {[](InformationOptions& o) { o.softmin_temperature = 0; },
       "softmin_temperature = 0: must be > 0"},
      {[](InformationOptions& o) { o.sensor_range = -2; },
       "sensor_range = -2: must be > 0"},
      {[](InformationOptions& o) { o.weight = -1; },
       "weight = -1: must be >= 0"},
      {[](InformationOptions& o) { o.grid->spacing = 0; },
       "grid.spacing = 0: must be > 0 and finite"},
      {[](InformationOptions& o) { o.grid->max[1] = -1; },
       "grid.max[1] = -1: must be >= grid.min[1] = 0"},
      {[](InformationOptions& o) { o.grid->max = Eigen::Vector3d(1, 1, 1); },
       "grid.max: dimension 3, expected 2 (that of grid.min)"},
      {[](InformationOptions& o) { o.grid->min[0] = kNan; },
       "grid.min: not finite"},
      {[](InformationOptions& o) { o.grid->spacing = 1e-4; },
       "grid: 1.00002e+10 locations: must be <= 1e+08"},
      {[](InformationOptions& o) { o.grid.reset(); },
       "locations: empty and no grid given"},
      {[](InformationOptions& o) {
         o.locations = {Vec({0, 0})};
       },
       "locations and grid: both set; give one of them"},
      {[](InformationOptions& o) {
         o.grid.reset();
         o.locations = {Vec({0, 0}), Vec({0, 0, 0})};
       },
       "locations[1]: dimension 3, expected 2 (that of locations[0])"},
      {[](InformationOptions& o) {
         o.grid.reset();
         o.locations = {Eigen::VectorXd::Zero(4)};
       },
       "locations[0]: dimension 4: must be 2 or 3"},
      {[](InformationOptions& o) {
         o.grid.reset();
         o.locations = {Vec({0, 0}), Vec({kNan, 0})};
       },
       "locations[1]: not finite"},
  };
  for (const Bad& bad : cases) {
    InformationOptions o = Valid();
    bad.apply(o);
    EXPECT_EQ(o.Validate(), bad.expected);
    EXPECT_THROW(InformationObjective{o}, std::invalid_argument);
  }
}

TEST(InformationOptions, MessageForNanSigma) {
  InformationOptions o = Valid();
  o.sigma = kNan;
  EXPECT_EQ(o.Validate().rfind("sigma = ", 0), 0u);
}

TEST(MapLocations, GridIsInclusiveWithTolerance) {
  // 0.3 / 0.1 is 2.9999999999999996 in floating point: still 4 points.
  EXPECT_EQ(internal::GridPointCount(0.0, 0.3, 0.1), 4.0);
  EXPECT_EQ(internal::GridPointCount(0.0, 10.0, 1.0), 11.0);
  EXPECT_EQ(internal::GridPointCount(0.0, 0.95, 0.1), 10.0);
  EXPECT_EQ(internal::GridPointCount(2.0, 2.0, 0.5), 1.0);
  EXPECT_EQ(internal::GridPointCount(0.0, 1.0 - 2e-9, 1.0), 1.0);
}

TEST(MapLocations, GridOrderIsFirstCoordinateFastest) {
  InformationOptions o;
  o.grid = MapGrid{Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(2, 4, 3.5), 0.5};
  const InformationObjective objective(o);
  const auto& locs = objective.locations();
  ASSERT_EQ(locs.size(), 3u * 5u * 2u);
  for (int iz = 0; iz < 2; ++iz) {
    for (int iy = 0; iy < 5; ++iy) {
      for (int ix = 0; ix < 3; ++ix) {
        const Eigen::Vector3d c = locs[ix + 3 * (iy + 5 * iz)];
        EXPECT_EQ(c, Eigen::Vector3d(1 + 0.5 * ix, 2 + 0.5 * iy, 3 + 0.5 * iz));
      }
    }
  }
  EXPECT_EQ(objective.dimension(), 3);
}

TEST(MapLocations, ExplicitListKeepsOrder) {
  InformationOptions o;
  o.locations = {Eigen::Vector2d(5, 1), Eigen::Vector2d(-1, 2)};
  const InformationObjective objective(o);
  EXPECT_EQ(objective.locations(), o.locations);
}

}  // namespace
}  // namespace vigil
