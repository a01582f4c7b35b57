// ConvexZone.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "vigil/geometry.h"

namespace vigil::python {

void BindGeometry(py::module_& m) {
  py::class_<ConvexZone>(m, "ConvexZone",
                         "A convex zone {p : n_k . p < b_k for all k}, with "
                         "unit normals n_k.")
      .def_static("box", &ConvexZone::Box, py::arg("min"), py::arg("max"),
                  "Axis-aligned box min < p < max (2-D or 3-D).")
      .def_static("polygon", &ConvexZone::Polygon, py::arg("vertices"),
                  "2-D convex polygon; vertices in any order.")
      .def_static("halfspaces", &ConvexZone::Halfspaces, py::arg("normals"),
                  py::arg("offsets"),
                  "Intersection of the half-spaces n_k . p < b_k.")
      .def_property_readonly("dimension", &ConvexZone::dimension, "2 or 3")
      .def_property_readonly("num_faces", &ConvexZone::num_faces,
                             "Half-spaces.")
      .def_property_readonly("normals", &ConvexZone::normals,
                             "Unit face normals.")
      .def_property_readonly("offsets", &ConvexZone::offsets,
                             "Face offsets b_k (for the unit normals).")
      .def("depth", &ConvexZone::Depth, py::arg("point"),
           "min_k (b_k - n_k . p): the distance to the boundary inside (> 0).")
      .def("contains", &ConvexZone::Contains, py::arg("point"))
      .def("inflated", &ConvexZone::Inflated, py::arg("margin"),
           "The zone grown by `margin` on every face.")
      .def("polygon_vertices", &ConvexZone::PolygonVertices,
           "2-D: the vertices counter-clockwise (clipped to a large box when "
           "unbounded).")
      .def("__repr__", [](const ConvexZone& zone) {
        return "<vigil.ConvexZone " + std::to_string(zone.dimension()) +
               "-D, " + std::to_string(zone.num_faces()) + " faces>";
      });
}

}  // namespace vigil::python
