#include "trajectory_array.h"

#include <algorithm>
#include <string>

namespace vigil::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string ShapeText(int agents, int steps, int dimension) {
  return "(" + std::to_string(agents) + ", " + std::to_string(steps) + ", " +
         std::to_string(dimension) + ")";
}

Array AsTrajectoryArray(py::handle array) {
  Array a = Array::ensure(array);
  if (!a) throw py::value_error("trajectory: expected an array of numbers");
  if (a.ndim() != 3) {
    throw py::value_error(
        "trajectory: expected shape (agents, T + 1, dimension), got " +
        std::to_string(a.ndim()) + " dimensions");
  }
  return a;
}

Trajectory CopyOf(const Array& a) {
  if (a.shape(1) < 1) throw py::value_error("trajectory: no steps");
  Trajectory q(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1) - 1),
               static_cast<int>(a.shape(2)));
  std::copy(a.data(), a.data() + a.size(), q.data().begin());
  return q;
}

}  // namespace

py::array_t<double> ToArray(const Trajectory& q) {
  py::array_t<double> a({static_cast<py::ssize_t>(q.num_agents()),
                         static_cast<py::ssize_t>(q.num_steps()),
                         static_cast<py::ssize_t>(q.dimension())});
  std::copy(q.data().begin(), q.data().end(), a.mutable_data());
  return a;
}

py::array_t<double> ToArray(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()),
                             values.data());
}

Trajectory FromArray(py::handle array) {
  return CopyOf(AsTrajectoryArray(array));
}

Trajectory FromArray(py::handle array, const Problem& problem) {
  const Array a = AsTrajectoryArray(array);
  const int agents = problem.num_agents(), steps = problem.horizon() + 1;
  const int dimension = problem.dimension();
  if (a.shape(0) != agents || a.shape(1) != steps || a.shape(2) != dimension) {
    throw py::value_error(
        "trajectory: expected shape " + ShapeText(agents, steps, dimension) +
        " (agents, T + 1, dimension), got " +
        ShapeText(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)),
                  static_cast<int>(a.shape(2))));
  }
  return CopyOf(a);
}

}  // namespace vigil::python
