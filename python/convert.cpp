// The Python module's conversions: numpy arrays and Python sequences to and from remesh::PolygonMesh, and keyword arguments to options structs.
#include "convert.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <limits>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace quadmesh_py {

namespace {

/// The integers of a 1- or 2-dimensional integer array, as a C-contiguous int64 array; empty if `a` is none.
py::array_t<long long, py::array::c_style | py::array::forcecast> integer_array(const py::handle& a, const char* what)
{
    py::array arr = py::array::ensure(a);
    if (!arr)
        return {};
    const char kind = arr.dtype().kind();
    if (arr.size() > 0 && kind != 'i' && kind != 'u')
        throw py::type_error(std::string(what) + " must hold integers, got an array of dtype " +
                             py::str(arr.dtype()).cast<std::string>());
    return py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(arr);
}

/// The vertex indices begin[0, count) of the element `what`, each checked against the point count.
std::vector<int> indices_from(const long long* begin, std::size_t count, const std::string& what, std::size_t points)
{
    std::vector<int> f(count);
    for (std::size_t k = 0; k < count; ++k) {
        const long long v = begin[k];
        if (v < 0 || static_cast<unsigned long long>(v) >= points)
            throw py::value_error(what + " has the vertex index " + std::to_string(v) + ", out of range for " +
                                  std::to_string(points) + " points");
        f[k] = static_cast<int>(v);
    }
    return f;
}

std::vector<int> face_from(const long long* begin, std::size_t count, std::size_t face, std::size_t points)
{
    const std::string what = "face " + std::to_string(face);
    if (count < 3)
        throw py::value_error(what + " has " + std::to_string(count) + " vertices; a face needs 3 or more");
    return indices_from(begin, count, what, points);
}

std::vector<std::vector<int>> faces_from(const py::handle& faces, std::size_t points)
{
    std::vector<std::vector<int>> out;
    const py::array as_array = py::array::ensure(faces);
    if (as_array && as_array.ndim() == 2) { // an (m, k) array: m faces of k vertices
        const auto table = integer_array(as_array, "faces");
        const std::size_t m = static_cast<std::size_t>(table.shape(0)), k = static_cast<std::size_t>(table.shape(1));
        out.reserve(m);
        for (std::size_t i = 0; i < m; ++i)
            out.push_back(face_from(table.data() + i * k, k, i, points));
        return out;
    }
    if (!py::isinstance<py::sequence>(faces) || py::isinstance<py::str>(faces))
        throw py::type_error("faces must be an (m, k) integer array or a sequence of integer sequences");
    for (const py::handle& item : py::reinterpret_borrow<py::sequence>(faces)) { // polygons of any size
        const auto face = integer_array(item, "each face");
        if (!face || face.ndim() != 1)
            throw py::type_error("face " + std::to_string(out.size()) + " is no sequence of integers");
        out.push_back(face_from(face.data(), static_cast<std::size_t>(face.size()), out.size(), points));
    }
    return out;
}

template <typename T>
std::string type_name()
{
    if constexpr (std::is_same_v<T, bool>)
        return "bool";
    else if constexpr (std::is_integral_v<T>)
        return "int";
    else if constexpr (std::is_floating_point_v<T>)
        return "float";
    else
        return "a sequence of int";
}

/// target = value, or TypeError naming the option and the type it takes.
template <typename T>
void assign(T& target, const py::handle& value, const std::string& name)
{
    if constexpr (std::is_same_v<T, bool>) {
        if (!py::isinstance<py::bool_>(value) && !py::isinstance(value, py::module_::import("numpy").attr("bool_")))
            throw py::type_error("option '" + name + "' takes a bool, got " + py::str(py::type::of(value)).cast<std::string>());
    }
    try {
        if constexpr (std::is_same_v<T, std::optional<std::vector<int>>>) {
            if (value.is_none())
                target.reset();
            else
                target = value.cast<std::vector<int>>();
        } else {
            target = value.cast<T>();
        }
    } catch (const py::cast_error&) {
        throw py::type_error("option '" + name + "' takes " + type_name<T>() + ", got " +
                             py::str(py::type::of(value)).cast<std::string>());
    }
}

template <typename Options>
using Setter = std::function<void(Options&, const py::handle&, const std::string&)>;

template <typename Options>
using OptionTable = std::vector<std::pair<std::string, Setter<Options>>>;

/// The setter of the field that `get` returns a reference to.
template <typename Options, typename Get>
Setter<Options> field(Get get)
{
    return [get](Options& o, const py::handle& v, const std::string& name) { assign(get(o), v, name); };
}

/// Applies the keyword arguments through the table; `extra` names the keywords the caller handles itself.
template <typename Options>
void apply(const OptionTable<Options>& table, const py::kwargs& kwargs, Options& options, const char* function,
           const std::vector<std::string>& extra)
{
    for (const auto& [key, value] : kwargs) {
        const std::string name = py::str(key).cast<std::string>();
        if (std::find(extra.begin(), extra.end(), name) != extra.end())
            continue;
        const auto it = std::find_if(table.begin(), table.end(), [&name](const auto& e) { return e.first == name; });
        if (it == table.end()) {
            std::vector<std::string> names = extra;
            for (const auto& e : table)
                names.push_back(e.first);
            std::sort(names.begin(), names.end());
            std::string list;
            for (const std::string& n : names)
                list += (list.empty() ? "" : ", ") + n;
            throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" + name +
                                 "'; the options are: " + list);
        }
        it->second(options, value, name);
    }
}

/// The fields RemeshOptions and ReportOptions share: the seed, the threads and E(f)'s weights.
template <typename O>
OptionTable<O> with_shared_fields(OptionTable<O> table)
{
    table.insert(table.end(), {
        {"seed", field<O>([](O& o) -> auto& { return o.seed; })},
        {"threads", field<O>([](O& o) -> auto& { return o.threads; })},
        {"w_tri", field<O>([](O& o) -> auto& { return o.energy.w_tri; })},
        {"w_pent", field<O>([](O& o) -> auto& { return o.energy.w_pent; })},
        {"w_t", field<O>([](O& o) -> auto& { return o.energy.w_t; })},
        {"odd_face_offset", field<O>([](O& o) -> auto& { return o.energy.odd_face_offset; })},
    });
    return table;
}

using RO = remesh::RemeshOptions;
const OptionTable<RO>& remesh_table()
{
    static const OptionTable<RO> table = with_shared_fields<RO>({
        {"regions", field<RO>([](RO& o) -> auto& { return o.regions; })},
        {"delta", field<RO>([](RO& o) -> auto& { return o.delta; })},
        {"target_faces", field<RO>([](RO& o) -> auto& { return o.target_faces; })},
        {"faces", field<RO>([](RO& o) -> auto& { return o.target_faces; })},
        {"quads_only", field<RO>([](RO& o) -> auto& { return o.quads_only; })},
        {"psi_deg", field<RO>([](RO& o) -> auto& { return o.psi_deg; })},
        {"selection_time_budget_s", field<RO>([](RO& o) -> auto& { return o.selection_time_budget_s; })},
        {"anneal_rounds", field<RO>([](RO& o) -> auto& { return o.experimental.anneal_rounds; })},
        {"feature_angle_deg", field<RO>([](RO& o) -> auto& { return o.feature_angle_deg; })},
        {"corner_window_fraction", field<RO>([](RO& o) -> auto& { return o.experimental.corner_window_fraction; })},
        {"min_corner_window_fraction", field<RO>([](RO& o) -> auto& { return o.experimental.min_corner_window_fraction; })},
        {"arc_fit_fraction", field<RO>([](RO& o) -> auto& { return o.experimental.arc_fit_fraction; })},
        {"paper_spacing", field<RO>([](RO& o) -> auto& { return o.experimental.paper_spacing; })},
        {"pair_irregular_faces", field<RO>([](RO& o) -> auto& { return o.experimental.pair_irregular_faces; })},
        {"pair_across_regions", field<RO>([](RO& o) -> auto& { return o.experimental.pair_across_regions; })},
        {"reduce_defects", field<RO>([](RO& o) -> auto& { return o.experimental.reduce_defects; })},
        {"defect_surface_tolerance", field<RO>([](RO& o) -> auto& { return o.experimental.defect_surface_tolerance; })},
        {"defect_prefer_quads", field<RO>([](RO& o) -> auto& { return o.experimental.defect_prefer_quads; })},
        {"max_angle_distortion", field<RO>([](RO& o) -> auto& { return o.experimental.max_angle_distortion; })},
        {"max_flatness_splits", field<RO>([](RO& o) -> auto& { return o.experimental.max_flatness_splits; })},
        {"max_refine_rounds", field<RO>([](RO& o) -> auto& { return o.experimental.max_refine_rounds; })},
        {"max_distance_fraction", field<RO>([](RO& o) -> auto& { return o.experimental.max_distance_fraction; })},
        {"collapse_fraction", field<RO>([](RO& o) -> auto& { return o.experimental.collapse_fraction; })},
        {"segmentation", field<RO>([](RO& o) -> auto& { return o.segmentation; })},
        {"refine_segmentation", field<RO>([](RO& o) -> auto& { return o.refine_segmentation; })},
        {"smooth_boundaries", field<RO>([](RO& o) -> auto& { return o.vsa.smooth_boundaries; })},
        {"coarse_above", field<RO>([](RO& o) -> auto& { return o.vsa.coarse_above; })},
        {"strict", field<RO>([](RO& o) -> auto& { return o.repair.strict; })},
        {"fill_holes", field<RO>([](RO& o) -> auto& { return o.repair.fill_holes; })},
        {"min_component_area", field<RO>([](RO& o) -> auto& { return o.repair.min_component_area; })},
        {"stitch_borders", field<RO>([](RO& o) -> auto& { return o.repair.stitch_borders; })},
    });
    return table;
}

using EO = remesh::eval::ReportOptions;
const OptionTable<EO>& report_table()
{
    static const OptionTable<EO> table = with_shared_fields<EO>({
        {"samples", field<EO>([](EO& o) -> auto& { return o.samples; })},
        {"feature_angle_deg", field<EO>([](EO& o) -> auto& { return o.feature_angle_deg; })},
        {"feature_tolerance", field<EO>([](EO& o) -> auto& { return o.feature_tolerance; })},
    });
    return table;
}

/// The fields of CreaseOptions (`sharp` of SubdivOptions and FitOptions).
template <typename O>
OptionTable<O> with_crease_fields(OptionTable<O> table)
{
    table.insert(table.end(), {
        {"creases", field<O>([](O& o) -> auto& { return o.sharp.creases; })},
        {"corners_at_crease_ends", field<O>([](O& o) -> auto& { return o.sharp.corners_at_crease_ends; })},
        {"boundary_corners", field<O>([](O& o) -> auto& { return o.sharp.boundary_corners; })},
    });
    return table;
}

using SO = remesh::SubdivOptions;
const OptionTable<SO>& subdiv_table()
{
    static const OptionTable<SO> table = with_crease_fields<SO>({
        {"levels", field<SO>([](SO& o) -> auto& { return o.levels; })},
        {"limit", field<SO>([](SO& o) -> auto& { return o.limit; })},
    });
    return table;
}

using FO = remesh::FitOptions;
const OptionTable<FO>& fit_table()
{
    static const OptionTable<FO> table = with_crease_fields<FO>({
        {"sample_levels", field<FO>([](FO& o) -> auto& { return o.sample_levels; })},
        {"iterations", field<FO>([](FO& o) -> auto& { return o.iterations; })},
        {"passes", field<FO>([](FO& o) -> auto& { return o.passes; })},
        {"lambda_", field<FO>([](FO& o) -> auto& { return o.lambda; })},
        {"tolerance", field<FO>([](FO& o) -> auto& { return o.tolerance; })},
        {"input_weight", field<FO>([](FO& o) -> auto& { return o.input_weight; })},
        {"max_weighting", field<FO>([](FO& o) -> auto& { return o.max_weighting; })},
        {"prevent_folds", field<FO>([](FO& o) -> auto& { return o.prevent_folds; })},
        {"min_scaled_jacobian", field<FO>([](FO& o) -> auto& { return o.min_scaled_jacobian; })},
    });
    return table;
}

} // namespace

remesh::PolygonMesh mesh_from_python(const py::handle& points, const py::handle& faces)
{
    const auto p = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
    if (!p)
        throw py::type_error("points must be an (n, 3) array of numbers");
    if (p.ndim() != 2 || p.shape(1) != 3)
        throw py::value_error("points must be an (n, 3) array, got shape " +
                              py::str(py::tuple(py::cast(std::vector<py::ssize_t>(p.shape(), p.shape() + p.ndim()))))
                                  .cast<std::string>());
    remesh::PolygonMesh mesh;
    const std::size_t n = static_cast<std::size_t>(p.shape(0));
    mesh.points.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        mesh.points.emplace_back(p.data()[3 * i], p.data()[3 * i + 1], p.data()[3 * i + 2]);
    mesh.faces = faces_from(faces, n);
    return mesh;
}

void set_feature_edges(remesh::PolygonMesh& mesh, const py::handle& edges)
{
    if (edges.is_none())
        return;
    const auto e = integer_array(edges, "feature_edges");
    if (!e || (!(e.ndim() == 2 && e.shape(1) == 2) && e.size() != 0))
        throw py::value_error("feature_edges must be a (k, 2) integer array");
    mesh.feature_edges.clear();
    for (py::ssize_t i = 0; e.ndim() == 2 && i < e.shape(0); ++i) {
        const std::vector<int> ab = indices_from(e.data() + 2 * i, 2, "feature edge " + std::to_string(i), mesh.points.size());
        mesh.feature_edges.push_back({ab[0], ab[1]});
    }
}

void set_face_region(remesh::PolygonMesh& mesh, const py::handle& labels)
{
    if (labels.is_none())
        return;
    const auto l = integer_array(labels, "face_region");
    if (!l || l.ndim() != 1 || static_cast<std::size_t>(l.size()) != mesh.faces.size())
        throw py::value_error("face_region must be an integer array of one label per face (" +
                              std::to_string(mesh.faces.size()) + ")");
    mesh.face_region.assign(l.data(), l.data() + l.size());
}

py::array_t<double> points_array(const std::vector<remesh::Vec3>& points)
{
    py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
    double* out = a.mutable_data();
    for (const remesh::Vec3& p : points) {
        *out++ = p.x();
        *out++ = p.y();
        *out++ = p.z();
    }
    return a;
}

py::list faces_list(const std::vector<std::vector<int>>& faces)
{
    py::list list(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i)
        list[i] = int_array(faces[i]);
    return list;
}

py::array_t<int> edges_array(const std::vector<std::array<int, 2>>& edges)
{
    py::array_t<int> a({static_cast<py::ssize_t>(edges.size()), py::ssize_t{2}});
    int* out = a.mutable_data();
    for (const auto& e : edges) {
        *out++ = e[0];
        *out++ = e[1];
    }
    return a;
}

py::array_t<int> int_array(const std::vector<int>& values)
{
    return py::array_t<int>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::dict table1_dict(const remesh::eval::Table1Row& row)
{
    py::dict d;
    for (const auto& [name, value] : remesh::eval::table1_columns(row))
        d[py::str(name)] = std::visit(
            [](const auto& v) -> py::object {
                if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::monostate>)
                    return py::none();
                else
                    return py::cast(v);
            },
            value);
    return d;
}

PythonProgress::PythonProgress(py::object callable) : state_(std::make_shared<State>())
{
    if (!PyCallable_Check(callable.ptr()))
        throw py::type_error("progress must be callable as progress(stage: str, fraction: float)");
    state_->callable = std::move(callable);
}

remesh::ProgressCallback PythonProgress::callback()
{
    return [state = state_](std::string_view stage, double fraction) {
        py::gil_scoped_acquire gil;
        if (state->error)
            return;
        try {
            state->callable(std::string(stage), fraction);
        } catch (py::error_already_set& e) {
            state->error = std::move(e);
        }
    };
}

void PythonProgress::rethrow_if_raised()
{
    if (state_->error) {
        py::error_already_set e = std::move(*state_->error);
        state_->error.reset();
        throw e;
    }
}

remesh::RemeshOptions remesh_options(const py::kwargs& kwargs, std::optional<PythonProgress>& progress)
{
    remesh::RemeshOptions options;
    apply(remesh_table(), kwargs, options, "remesh", {"progress"});
    if (kwargs.contains("progress") && !kwargs["progress"].is_none()) {
        progress.emplace(py::reinterpret_borrow<py::object>(kwargs["progress"]));
        options.progress = progress->callback();
    }
    return options;
}

remesh::eval::ReportOptions report_options(const py::kwargs& kwargs, bool& per_element)
{
    remesh::eval::ReportOptions options;
    apply(report_table(), kwargs, options, "report", {"per_element"});
    per_element = false;
    if (kwargs.contains("per_element"))
        assign(per_element, kwargs["per_element"], "per_element");
    return options;
}

remesh::SubdivOptions subdiv_options(const py::kwargs& kwargs)
{
    remesh::SubdivOptions options;
    apply(subdiv_table(), kwargs, options, "subdivide", {});
    return options;
}

remesh::FitOptions fit_options(const py::kwargs& kwargs)
{
    remesh::FitOptions options;
    apply(fit_table(), kwargs, options, "fit", {});
    return options;
}

} // namespace quadmesh_py
