// The one call around the method: components too small for the spacing remeshed on their own, one run or the face-count search (face_count.cpp), and the repair of a mesh as read (before paper Section 3).
#include "compose/pipeline_stages.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace remesh {
namespace {

using detail::Clock;
using detail::seconds_since;
using detail::StageProgress;

/// A connected component of the input: its faces, its bounding-box diagonal and its width (area over diagonal: the
/// width of a strip, the circumference of a tube).
struct InputComponent {
    std::vector<int> faces;
    double diagonal = 0.0, width = 0.0;
    /// Whether boundary samples `spacing` apart can describe it: below, its output would collapse or fold over.
    bool fits(double spacing) const { return diagonal >= spacing && width >= spacing; }
};

std::vector<InputComponent> input_components(const TriMesh& input)
{
    std::vector<int> component(input.n_faces(), -1);
    std::vector<InputComponent> components;
    std::vector<int> stack;
    for (auto start : input.faces()) {
        if (component[start.idx()] >= 0)
            continue;
        InputComponent c;
        Eigen::AlignedBox3d box;
        double area = 0.0;
        const int id = static_cast<int>(components.size());
        component[start.idx()] = id;
        stack.assign(1, start.idx());
        while (!stack.empty()) {
            const TriMesh::FaceHandle f(stack.back());
            stack.pop_back();
            c.faces.push_back(f.idx());
            area += input.calc_face_area(f);
            for (auto v : input.fv_range(f))
                box.extend(to_eigen(input.point(v)));
            for (auto g : input.ff_range(f))
                if (component[g.idx()] < 0) {
                    component[g.idx()] = id;
                    stack.push_back(g.idx());
                }
        }
        std::sort(c.faces.begin(), c.faces.end());
        c.diagonal = box.diagonal().norm();
        c.width = c.diagonal > 0.0 ? area / c.diagonal : 0.0;
        components.push_back(std::move(c));
    }
    return components;
}

/// With a given segmentation the input cannot be split: a component smaller or thinner than the spacing is refused.
void refuse_small_components(const std::vector<InputComponent>& components, double spacing, double delta)
{
    int too_small = 0, too_thin = 0;
    double smallest = kInf, thinnest = kInf;
    for (const InputComponent& c : components) {
        smallest = std::min(smallest, c.diagonal);
        too_small += c.diagonal < spacing ? 1 : 0;
        if (c.diagonal >= spacing) {
            thinnest = std::min(thinnest, c.width);
            too_thin += c.width < spacing ? 1 : 0;
        }
    }
    const std::string of = " of the input's " + std::to_string(components.size()) + " components are ";
    const std::string spacing_text = " the sample spacing (delta " + std::to_string(delta) + ", " + std::to_string(spacing) + ")";
    if (too_small > 0)
        throw InvalidInput(std::to_string(too_small) + of + "smaller than" + spacing_text +
                           " and the given segmentation keeps them in one run; the smallest has a bounding-box diagonal of " +
                           std::to_string(smallest) + ": use a smaller delta or target_faces, or no segmentation");
    if (too_thin > 0)
        throw InvalidInput(std::to_string(too_thin) + of + "thinner than" + spacing_text +
                           " and the given segmentation keeps them in one run; the thinnest has an area over bounding-box "
                           "diagonal of " + std::to_string(thinnest) + ": use a smaller delta, or no segmentation");
}

/// The triangle mesh of some faces of `input` (their vertices renumbered in order).
TriMesh sub_mesh(const TriMesh& input, const std::vector<int>& faces)
{
    PolygonMesh part;
    std::vector<int> index(input.n_vertices(), -1);
    for (int f : faces) {
        std::vector<int> face;
        for (auto v : input.fv_range(TriMesh::FaceHandle(f))) {
            if (index[v.idx()] < 0) {
                index[v.idx()] = static_cast<int>(part.points.size());
                part.points.push_back(to_eigen(input.point(v)));
            }
            face.push_back(index[v.idx()]);
        }
        part.faces.push_back(std::move(face));
    }
    return build_trimesh(part);
}

/// Appends `part` to `mesh`, its region labels after `regions` (returns the new label count).
int append_mesh(PolygonMesh& mesh, const PolygonMesh& part, int regions)
{
    const int offset = static_cast<int>(mesh.points.size());
    mesh.points.insert(mesh.points.end(), part.points.begin(), part.points.end());
    if (mesh.face_region.size() != mesh.faces.size())
        mesh.face_region.assign(mesh.faces.size(), 0);
    int labels = regions;
    for (std::size_t f = 0; f < part.faces.size(); ++f) {
        std::vector<int> face = part.faces[f];
        for (int& v : face)
            v += offset;
        mesh.faces.push_back(std::move(face));
        const int r = f < part.face_region.size() ? part.face_region[f] : 0;
        mesh.face_region.push_back(regions + r);
        labels = std::max(labels, regions + r + 1);
    }
    for (const auto& [a, b] : part.feature_edges)
        mesh.feature_edges.push_back({a + offset, b + offset});
    mesh.normals.clear();
    return labels;
}

} // namespace

double detail::widest_spacing_all_components_fit(const TriMesh& input)
{
    double widest = kInf;
    for (const InputComponent& c : input_components(input))
        widest = std::min({widest, c.diagonal, c.width});
    return widest;
}

RemeshResult detail::remesh_components(const TriMesh& input, const RemeshOptions& options)
{
    detail::check_remesh_options(input, options);
    const auto t_total = Clock::now();
    const double spacing = options.delta * bounding_box_diagonal(input);
    const std::vector<InputComponent> components = input_components(input);
    std::vector<int> fitting, small;
    for (std::size_t c = 0; c < components.size(); ++c)
        (components[c].fits(spacing) ? fitting : small).push_back(static_cast<int>(c));
    if (small.empty())
        return detail::remesh_fitting(input, options);
    if (options.segmentation)
        refuse_small_components(components, spacing, options.delta);

    RemeshResult res;
    if (!fitting.empty()) {
        std::vector<int> faces;
        for (int c : fitting)
            faces.insert(faces.end(), components[c].faces.begin(), components[c].faces.end());
        std::sort(faces.begin(), faces.end());
        res = detail::remesh_fitting(sub_mesh(input, faces), options);
    }
    int regions = res.segmentation.num_regions;
    // Each small component alone, in parallel (one thread each; the results do not depend on it), appended in order.
    struct Part {
        PolygonMesh mesh;
        bool remeshed = false;
        int against = 0, folded = 0;
    };
    std::vector<Part> parts(small.size());
    const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
    tbb::task_arena arena(threads);
    StageProgress progress(options.progress, "small components", static_cast<int>(small.size()));
    arena.execute([&] {
        tbb::parallel_for(0, static_cast<int>(small.size()), [&](int i) {
            const InputComponent& component = components[small[i]];
            const TriMesh part = sub_mesh(input, component.faces);
            // Half its width: a strip gets two faces across, a tube a few around; never coarser than asked for.
            RemeshOptions own = options;
            own.regions = 0;
            own.threads = 1;
            own.progress = nullptr;
            own.delta = std::min(spacing, 0.5 * std::min(component.width, component.diagonal)) / component.diagonal;
            try {
                if (!(own.delta > 0.0))
                    throw InvalidInput("a component of zero width");
                RemeshResult r = detail::remesh_fitting(part, own);
                parts[i] = {std::move(r.mesh), true, r.faces_against_input, r.folded_quads_split};
            } catch (const Error&) {
                parts[i].mesh = to_polygon_mesh(part);
            }
            progress.step();
        });
    });
    for (const Part& part : parts) {
        regions = append_mesh(res.mesh, part.mesh, regions) + (part.remeshed ? 0 : 1);
        res.faces_against_input += part.against;
        res.folded_quads_split += part.folded;
        ++(part.remeshed ? res.components_remeshed_apart : res.components_kept_as_triangles);
    }
    res.times.total_s = seconds_since(t_total);
    res.delta = options.delta;
    return res;
}

RemeshResult detail::remesh_once(const TriMesh& input, const RemeshOptions& options)
{
    return options.quads_only ? detail::remesh_all_quads(input, options) : detail::remesh_components(input, options);
}

RemeshResult remesh(const TriMesh& input, const RemeshOptions& options)
{
    if (options.target_faces < 0)
        throw InvalidInput("target_faces must not be negative (0: use delta)");
    return options.target_faces > 0 ? detail::remesh_to_face_count(input, options) : detail::remesh_once(input, options);
}

RemeshResult remesh(const PolygonMesh& input, const RemeshOptions& options)
{
    RepairResult repaired = repair_mesh(input, options.repair);
    const TriMesh mesh = build_trimesh(repaired.mesh);
    repaired.mesh = {};
    RemeshResult res = remesh(mesh, options);
    res.repair = std::move(repaired);
    return res;
}

} // namespace remesh
