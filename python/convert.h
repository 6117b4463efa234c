// The Python module's conversions: numpy arrays and Python sequences to and from remesh::PolygonMesh, and keyword arguments to options structs.
#pragma once

#include "remesh/compose/pipeline.h"
#include "remesh/core/mesh.h"
#include "remesh/evaluation/report.h"
#include "remesh/subdiv/fit.h"
#include "remesh/subdiv/subdiv.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace quadmesh_py {

namespace py = pybind11;

/// A mesh from Python: points an (n, 3) array of floats; faces an (m, k) integer array (k >= 3) or a sequence of
/// integer sequences (polygons). Throws ValueError naming the first bad shape, face or index, TypeError for
/// what is no array of numbers.
remesh::PolygonMesh mesh_from_python(const py::handle& points, const py::handle& faces);

/// Optional per-mesh arrays: feature edges ((k, 2) integers, indices checked) and region labels (one per face).
void set_feature_edges(remesh::PolygonMesh& mesh, const py::handle& edges);
void set_face_region(remesh::PolygonMesh& mesh, const py::handle& labels);

py::array_t<double> points_array(const std::vector<remesh::Vec3>& points); ///< (n, 3) float64
py::list faces_list(const std::vector<std::vector<int>>& faces);           ///< one int32 array per face
py::array_t<int> edges_array(const std::vector<std::array<int, 2>>& edges); ///< (k, 2) int32
py::array_t<int> int_array(const std::vector<int>& values);                 ///< (m,) int32

/// The Table 1 row as a dict, named as `quadmesh report --json` names its "table1" (None for an unknown input).
py::dict table1_dict(const remesh::eval::Table1Row& row);

/// A progress callable of Python handed to the library: called with the GIL held; the first exception it raises is
/// kept (and later calls skipped) until rethrow_if_raised(), which the caller runs once the library returned.
class PythonProgress {
public:
    explicit PythonProgress(py::object callable);
    remesh::ProgressCallback callback();
    void rethrow_if_raised();

private:
    struct State {
        py::object callable;
        std::optional<py::error_already_set> error;
    };
    std::shared_ptr<State> state_;
};

/// remesh() keyword arguments: the fields of RemeshOptions by name (energy and repair fields unprefixed, `faces`
/// for target_faces). Throws TypeError for an unknown name, listing the valid ones, or a value of the wrong type.
remesh::RemeshOptions remesh_options(const py::kwargs& kwargs, std::optional<PythonProgress>& progress);

/// report() keyword arguments: the fields of eval::ReportOptions (energy fields unprefixed) and per_element.
remesh::eval::ReportOptions report_options(const py::kwargs& kwargs, bool& per_element);

/// subdivide() keyword arguments: the fields of SubdivOptions and CreaseOptions.
remesh::SubdivOptions subdiv_options(const py::kwargs& kwargs);

/// fit() keyword arguments: the fields of FitOptions and CreaseOptions.
remesh::FitOptions fit_options(const py::kwargs& kwargs);

} // namespace quadmesh_py
