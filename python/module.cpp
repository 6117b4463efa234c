// quadmesh: the Python module over libremesh and the evaluation (remesh, read, report, subdivide on numpy arrays), with the GIL released while the library works.
#include "convert.h"

#include "remesh/core/errors.h"
#include "remesh/evaluation/projector.h"
#include "remesh/evaluation/topology.h"
#include "remesh/io/io.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace quadmesh_py {

namespace {

/// A polygon mesh held by Python; the array properties are copies.
struct Mesh {
    remesh::PolygonMesh mesh;
};

/// The result of remesh(): the mesh, and its Table 1 row and times.
struct RemeshResult : Mesh {
    py::dict stats;
    double delta = 0.0;
    int runs = 1;
    std::vector<std::string> repairs;
};

void write_file(const Mesh& m, const std::filesystem::path& path)
{
    remesh::io::WriteOptions options;
    options.vertex_normals = !m.mesh.normals.empty();
    py::gil_scoped_release release;
    remesh::io::write_mesh(m.mesh, path.string(), options);
}

Mesh read_file(const std::filesystem::path& path)
{
    py::gil_scoped_release release;
    return Mesh{remesh::io::read_mesh(path.string())};
}

Mesh make_mesh(const py::handle& points, const py::handle& faces, const py::handle& feature_edges,
               const py::handle& face_region)
{
    Mesh m{mesh_from_python(points, faces)};
    set_feature_edges(m.mesh, feature_edges);
    set_face_region(m.mesh, face_region);
    return m;
}

py::dict stats_dict(const remesh::RemeshResult& res, const remesh::eval::Table1Row& row, double total_s)
{
    const remesh::StageTimes& t = res.times;
    py::dict stages;
    stages["segmentation_s"] = t.segmentation_s;
    stages["constraints_s"] = t.constraints_s;
    stages["parametrization_s"] = t.parametrization_s;
    stages["candidates_s"] = t.candidates_s;
    stages["selection_s"] = t.selection_s;
    stages["compose_s"] = t.compose_s;
    py::dict stats;
    stats["table1"] = table1_dict(row);
    stats["regions"] = res.segmentation.num_regions;
    stats["delta"] = res.delta;
    stats["runs"] = res.runs;
    stats["stages"] = stages;
    stats["total_s"] = total_s;
    stats["repairs"] = res.repair.messages;
    return stats;
}

RemeshResult run_remesh(const remesh::PolygonMesh& input, const py::kwargs& kwargs)
{
    std::optional<PythonProgress> progress;
    const remesh::RemeshOptions options = remesh_options(kwargs, progress);
    remesh::RemeshResult res;
    remesh::eval::Table1Row row;
    double total_s = 0.0;
    {
        py::gil_scoped_release release;
        const auto t0 = std::chrono::steady_clock::now();
        res = remesh::remesh(input, options);
        total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const remesh::eval::TopologyStats in = remesh::eval::topology_stats(input);
        row = remesh::eval::table1_row(remesh::eval::topology_stats(res.mesh), &in);
    }
    if (progress)
        progress->rethrow_if_raised();
    RemeshResult out;
    out.stats = stats_dict(res, row, total_s);
    out.delta = res.delta;
    out.runs = res.runs;
    out.repairs = res.repair.messages;
    out.mesh = std::move(res.mesh);
    return out;
}

py::dict report(const Mesh& result, const Mesh* input, const py::kwargs& kwargs)
{
    bool per_element = false;
    const remesh::eval::ReportOptions options = report_options(kwargs, per_element);
    std::string json;
    {
        py::gil_scoped_release release;
        const remesh::eval::Report r = remesh::eval::evaluate(result.mesh, input ? &input->mesh : nullptr, options);
        json = remesh::eval::to_json(r, per_element);
    }
    return py::module_::import("json").attr("loads")(json);
}

Mesh subdivide(const Mesh& cage, const py::kwargs& kwargs)
{
    const remesh::SubdivOptions options = subdiv_options(kwargs);
    py::gil_scoped_release release;
    return Mesh{remesh::subdivide(cage.mesh, options).mesh};
}

/// The cage with its control points moved so that its limit surface approximates `input` (both directions of the
/// distance: limit samples projected onto the input, the input's points pulling their nearest limit sample).
Mesh fit(const Mesh& cage, const Mesh& input, const py::kwargs& kwargs)
{
    const remesh::FitOptions options = fit_options(kwargs);
    py::gil_scoped_release release;
    const remesh::eval::SurfaceProjector projector(input.mesh);
    const std::vector<remesh::Vec3> samples = remesh::surface_points(input.mesh);
    const auto closest = [&projector](const remesh::Vec3& p) { return projector.closest_point(p); };
    return Mesh{remesh::fit_cage(cage.mesh, closest, samples, options).cage};
}

std::string describe(const py::object& self)
{
    const Mesh& m = self.cast<const Mesh&>();
    return "<quadmesh." + py::type::of(self).attr("__name__").cast<std::string>() + ": " +
           std::to_string(m.mesh.num_faces()) + " faces, " + std::to_string(m.mesh.num_vertices()) + " points>";
}

void translate_errors()
{
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const remesh::IoError& e) { // a file that cannot be read or written, or is malformed
            PyErr_SetString(PyExc_OSError, e.what());
        } catch (const remesh::Error& e) { // InvalidInput, TopologyError, SolverFailure, BudgetExceeded
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });
}

} // namespace

} // namespace quadmesh_py

PYBIND11_MODULE(quadmesh, m)
{
    using namespace quadmesh_py;
    using namespace pybind11::literals;
    m.doc() = "Quad-dominant remeshing after Marinov & Kobbelt, on numpy arrays. Errors: OSError for a file that "
              "cannot be read or written (or is malformed), ValueError for an input or option the library refuses, "
              "TypeError for an unknown option name or a value of the wrong type.";
    m.attr("__version__") = REMESH_VERSION;
    translate_errors();

    py::class_<Mesh>(m, "Mesh", "A polygon mesh: points (n, 3), faces (a list of index arrays), feature edges, regions")
        .def(py::init(&make_mesh), "points"_a, "faces"_a, "feature_edges"_a = py::none(), "face_region"_a = py::none(),
             "points: (n, 3) floats; faces: (m, k) integers or a sequence of index sequences (polygons)")
        .def_property_readonly("points", [](const Mesh& s) { return points_array(s.mesh.points); },
                               "(n, 3) float64 array (a copy)")
        .def_property_readonly("faces", [](const Mesh& s) { return faces_list(s.mesh.faces); },
                               "list of int32 arrays of vertex indices, counter-clockwise seen from outside")
        .def_property_readonly("feature_edges", [](const Mesh& s) { return edges_array(s.mesh.feature_edges); },
                               "(k, 2) int32 array: edges on sharp features (creases for subdivide)")
        .def_property_readonly("face_region", [](const Mesh& s) { return int_array(s.mesh.face_region); },
                               "int32 array: the region of each face (empty when unknown)")
        .def_property_readonly("normals", [](const Mesh& s) { return points_array(s.mesh.normals); },
                               "(n, 3) float64 array of unit vertex normals (limit normals of subdivide(limit=True); "
                               "(0, 3) when none)")
        .def("write", &write_file, "path"_a,
             "Writes the mesh (.obj .off .ply .glb .gltf .msh .vtk) through a temporary file; OSError on failure")
        .def("__repr__", &describe);

    py::class_<RemeshResult, Mesh>(m, "RemeshResult", "The mesh remesh() made, with its Table 1 row and times")
        .def_readonly("stats", &RemeshResult::stats,
                      "dict: 'table1' (the columns of `quadmesh report --json`), 'regions', 'delta', 'runs', "
                      "'stages' (seconds per stage), 'total_s', 'repairs'")
        .def_readonly("delta", &RemeshResult::delta, "the sample spacing used (chosen by faces=N)")
        .def_readonly("runs", &RemeshResult::runs, "runs of the method (more than one when faces=N corrected delta)")
        .def_readonly("repairs", &RemeshResult::repairs, "one line per repair made to the input");

    m.def("read", &read_file, "path"_a, "Reads a mesh (.obj .off .ply .stl) as it is in the file; OSError if it cannot");
    m.def(
        "remesh",
        [](const py::object& points, const py::object& triangles, const py::kwargs& kwargs) {
            return run_remesh(mesh_from_python(points, triangles), kwargs);
        },
        "points"_a, "triangles"_a,
        "remesh(points, triangles, **options) -> RemeshResult. points: (n, 3) floats; triangles: (m, 3) integers "
        "(or polygons: a sequence of index sequences). options: the fields of RemeshOptions (regions, delta, faces "
        "or target_faces, seed, threads, strict, fill_holes, w_tri, ...) and progress=callable(stage, fraction). "
        "The input is repaired first (strict=True: refused instead, ValueError).");
    m.def(
        "remesh", [](const Mesh& mesh, const py::kwargs& kwargs) { return run_remesh(mesh.mesh, kwargs); }, "mesh"_a,
        "remesh(mesh, **options) -> RemeshResult, for a Mesh (e.g. from read())");
    m.def(
        "report", [](const Mesh& result, const Mesh* input, const py::kwargs& kwargs) { return report(result, input, kwargs); },
        "result"_a, "input"_a = nullptr,
        "report(result, input=None, **options) -> dict: what `quadmesh report [INPUT] RESULT --json` prints ('table1', "
        "'topology', 'quality', with an input 'distance', 'features', 'orientation'). options: samples, seed, threads, "
        "feature_angle_deg, feature_tolerance (fraction of the diagonal), w_tri, w_pent, w_t, odd_face_offset, "
        "per_element");
    m.def("subdivide", &subdivide, "cage"_a,
          "subdivide(cage, levels=2, limit=False, creases=True, corners_at_crease_ends=True, boundary_corners=True) -> "
          "Mesh: Catmull-Clark refinement with OpenSubdiv; the cage's feature edges become creases");
    m.def("fit", &fit, "cage"_a, "input"_a,
          "fit(cage, input, sample_levels=3, iterations=25, passes=2, lambda_=0.05, input_weight=1.0, max_weighting=1.0, "
          "prevent_folds=True, min_scaled_jacobian=0.1, creases=True, ...) -> Mesh: the cage with its control points moved so that its Catmull-Clark limit "
          "surface approximates input (the fields of FitOptions; as `quadmesh subdiv --fit`)");
}
