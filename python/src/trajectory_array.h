// Trajectories as numpy arrays of shape (agents, T + 1, dimension), float64:
// the same agent-major, step, coordinate layout as vigil::Trajectory.
#ifndef VIGIL_PYTHON_TRAJECTORY_ARRAY_H_
#define VIGIL_PYTHON_TRAJECTORY_ARRAY_H_

#include <pybind11/numpy.h>

#include <vector>

#include "vigil/problem.h"
#include "vigil/trajectory.h"

namespace vigil::python {

namespace py = pybind11;

// A new array holding a copy of q.
py::array_t<double> ToArray(const Trajectory& q);
// A copy of `array` (anything numpy converts to float64) as a trajectory of
// `problem`'s shape.  Raises ValueError naming both shapes on a mismatch.
Trajectory FromArray(py::handle array, const Problem& problem);
// A copy of `array` of any shape (agents, T + 1, dimension).
Trajectory FromArray(py::handle array);
// A 1-D float64 array copy of `values`.
py::array_t<double> ToArray(const std::vector<double>& values);

}  // namespace vigil::python

#endif  // VIGIL_PYTHON_TRAJECTORY_ARRAY_H_
