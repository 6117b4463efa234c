// Repair of real input meshes on CGAL's Polygon Mesh Processing (soup repair, orientation, manifoldness, stitching, hole filling); the one translation unit of the library that includes CGAL (preparing the clean input the paper assumes, Section 2).
#include "remesh/repair/repair.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"
#include "remesh/io/validate.h"

#include "io/mesh_topology.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <numeric>
#include <string>

namespace remesh {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;

/// Counts what orient_polygon_soup does.
struct OrientationCounter : PMP::Default_orientation_visitor {
    std::vector<char>* reversed = nullptr;
    void polygon_orientation_reversed(std::size_t p) { (*reversed)[p] ^= 1; }
};

std::string plural(int n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

/// Every polygon fan-triangulated from its first vertex (as build_trimesh does).
void fan_triangulate(PolygonMesh& mesh)
{
    if (std::all_of(mesh.faces.begin(), mesh.faces.end(), [](const auto& face) { return face.size() == 3; }))
        return; // most inputs: nothing to split
    std::vector<std::vector<int>> triangles;
    triangles.reserve(mesh.faces.size());
    for (const auto& face : mesh.faces)
        for (std::size_t i = 1; i + 1 < face.size(); ++i)
            triangles.push_back({face[0], face[i], face[i + 1]});
    mesh.faces = std::move(triangles);
}

/// A triangle mesh in the soup's form.
void to_triangle_soup(const PolygonMesh& mesh, std::vector<Point>& points, std::vector<Polygon>& triangles)
{
    points.reserve(mesh.points.size());
    for (const Vec3& p : mesh.points)
        points.emplace_back(p.x(), p.y(), p.z());
    triangles.reserve(mesh.faces.size());
    for (const auto& t : mesh.faces)
        triangles.push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2])});
}

/// The counts of the steps that leave the surface as it is (io::repair, io::clean).
void take_counts(const io::RepairReport& report, RepairResult& result)
{
    result.duplicate_vertices_merged = report.duplicate_vertices_merged;
    result.degenerate_faces_removed = report.degenerate_faces_removed;
    result.slits_zipped = report.slits_zipped;
    result.unreferenced_vertices_removed = report.unreferenced_vertices_removed;
    result.orientation_flips = report.orientation_flips;
    result.messages = report.messages;
}

class SurfaceRepairer {
public:
    SurfaceRepairer(const RepairOptions& options, RepairResult& result) : options_(options), result_(result) {}

    void run(std::vector<Point> points, std::vector<Polygon> polygons)
    {
        const std::size_t faces_before = polygons.size();
        PMP::repair_polygon_soup(points, polygons, CGAL::parameters::erase_all_duplicates(false));
        result_.duplicate_faces_removed = static_cast<int>(faces_before - polygons.size());
        progress(0.2);

        std::vector<char> reversed(polygons.size(), 0);
        OrientationCounter counter;
        counter.reversed = &reversed;
        const std::size_t points_before = points.size();
        PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(counter));
        result_.points_duplicated = static_cast<int>(points.size() - points_before);
        progress(0.4);

        PMP::polygon_soup_to_polygon_mesh(points, polygons, surface_);
        if (surface_.number_of_faces() != polygons.size())
            throw TopologyError("repair: the oriented soup could not be built into a mesh (" +
                                std::to_string(surface_.number_of_faces()) + " of " + std::to_string(polygons.size()) +
                                " faces)");
        auto [flipped, created] = surface_.add_property_map<Surface::Face_index, char>("f:flipped", 0);
        (void)created;
        for (Surface::Face_index f : surface_.faces())
            flipped[f] = reversed[f.idx()];
        flipped_ = flipped;

        result_.points_duplicated += static_cast<int>(PMP::duplicate_non_manifold_vertices(surface_));
        if (options_.stitch_borders)
            result_.border_edges_stitched = static_cast<int>(PMP::stitch_borders(surface_));
        progress(0.5);
        remove_specks();
        progress(0.6);
        fill_holes();
        progress(0.9);
        orient_outward();
    }

    PolygonMesh take_mesh()
    {
        surface_.collect_garbage();
        PolygonMesh out;
        out.points.reserve(surface_.number_of_vertices());
        for (Surface::Vertex_index v : surface_.vertices()) {
            const Point& p = surface_.point(v);
            out.points.emplace_back(p.x(), p.y(), p.z());
        }
        out.faces.reserve(surface_.number_of_faces());
        for (Surface::Face_index f : surface_.faces()) {
            std::vector<int> face;
            for (Surface::Vertex_index v : CGAL::vertices_around_face(surface_.halfedge(f), surface_))
                face.push_back(static_cast<int>(v.idx()));
            out.faces.push_back(std::move(face));
        }
        return out;
    }

private:
    void progress(double fraction) const { report_progress(options_.progress, "repair", fraction); }

    /// Drops the components of negligible area.
    void remove_specks()
    {
        auto [component, created] = surface_.add_property_map<Surface::Face_index, std::size_t>("f:component", 0);
        (void)created;
        const std::size_t count = PMP::connected_components(surface_, component);
        std::vector<double> area(count, 0.0);
        for (Surface::Face_index f : surface_.faces())
            area[component[f]] += PMP::face_area(f, surface_);
        const double total = std::accumulate(area.begin(), area.end(), 0.0);
        std::vector<std::size_t> specks;
        for (std::size_t c = 0; c < count; ++c)
            if (area[c] < options_.min_component_area * total) {
                specks.push_back(c);
                result_.removed_area += area[c];
            }
        result_.components_removed = static_cast<int>(specks.size());
        if (!specks.empty() && specks.size() < count)
            PMP::remove_connected_components(surface_, specks, component);
        surface_.remove_property_map(component);
    }

    /// Fills every hole whose boundary fits in a box of fill_holes times the diagonal.
    void fill_holes()
    {
        Eigen::AlignedBox3d box;
        for (Surface::Vertex_index v : surface_.vertices()) {
            const Point& p = surface_.point(v);
            box.extend(Vec3(p.x(), p.y(), p.z()));
        }
        const double limit = options_.fill_holes * box.diagonal().norm();
        std::vector<Surface::Halfedge_index> cycles;
        PMP::extract_boundary_cycles(surface_, std::back_inserter(cycles));
        for (Surface::Halfedge_index h : cycles) {
            Eigen::AlignedBox3d hole;
            int sides = 0;
            for (Surface::Halfedge_index g : CGAL::halfedges_around_face(h, surface_)) {
                const Point& p = surface_.point(surface_.target(g));
                hole.extend(Vec3(p.x(), p.y(), p.z()));
                ++sides;
            }
            if (!(hole.diagonal().norm() < limit) || sides < 3) {
                ++result_.holes_kept;
                continue;
            }
            std::vector<Surface::Face_index> added;
            std::vector<Surface::Vertex_index> inner;
            // The search over the boundary's own triangulations, not the 3D Delaunay one: that one's result
            // depends on where the allocator put its cells (bad_broken_multicomp filled its holes with 9,468 to
            // 9,508 triangles as malloc's settings changed), and a repair must give the same mesh every run.
            PMP::triangulate_refine_and_fair_hole(surface_, h, std::back_inserter(added), std::back_inserter(inner),
                                                  CGAL::parameters::use_delaunay_triangulation(false));
            if (added.empty()) {
                ++result_.holes_kept;
                continue;
            }
            ++result_.holes_filled;
            result_.hole_faces_added += static_cast<int>(added.size());
        }
    }

    /// Turns every closed component so that it encloses a positive volume.
    void orient_outward()
    {
        auto [component, created] = surface_.add_property_map<Surface::Face_index, std::size_t>("f:component", 0);
        (void)created;
        const std::size_t count = PMP::connected_components(surface_, component);
        std::vector<double> volume(count, 0.0);
        std::vector<char> open(count, 0);
        std::vector<Point> apex(count);
        std::vector<char> has_apex(count, 0);
        for (Surface::Face_index f : surface_.faces()) {
            const std::size_t c = component[f];
            const auto h = surface_.halfedge(f);
            const Point& a = surface_.point(surface_.source(h));
            const Point& b = surface_.point(surface_.target(h));
            const Point& d = surface_.point(surface_.target(surface_.next(h)));
            if (!has_apex[c]) { // a vertex of the component: a far-away origin would lose the volume to rounding
                apex[c] = a;
                has_apex[c] = 1;
            }
            const Kernel::Vector_3 u = a - apex[c], v = b - apex[c], w = d - apex[c];
            volume[c] += CGAL::scalar_product(u, CGAL::cross_product(v, w));
            for (Surface::Halfedge_index g : CGAL::halfedges_around_face(h, surface_))
                if (surface_.is_border(surface_.opposite(g)))
                    open[c] = 1;
        }
        std::vector<Surface::Face_index> inverted;
        for (Surface::Face_index f : surface_.faces())
            if (!open[component[f]] && volume[component[f]] < 0.0) {
                inverted.push_back(f);
                flipped_[f] ^= 1;
            }
        if (!inverted.empty())
            PMP::reverse_face_orientations(inverted, surface_);
        for (Surface::Face_index f : surface_.faces())
            result_.orientation_flips += flipped_[f] ? 1 : 0;
        result_.components = static_cast<int>(count);
        surface_.remove_property_map(component);
    }

    const RepairOptions& options_;
    RepairResult& result_;
    Surface surface_;
    Surface::Property_map<Surface::Face_index, char> flipped_;
};

void check_input(const PolygonMesh& input)
{
    if (input.faces.empty())
        throw InvalidInput("repair: the mesh has no faces");
    const int n = static_cast<int>(input.points.size());
    for (std::size_t f = 0; f < input.faces.size(); ++f)
        for (int v : input.faces[f])
            if (v < 0 || v >= n)
                throw InvalidInput("repair: face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                   " (" + std::to_string(n) + " vertices)");
}

void describe(RepairResult& r)
{
    auto& m = r.messages;
    if (r.duplicate_faces_removed > 0)
        m.push_back("removed " + plural(r.duplicate_faces_removed, "duplicate face", "duplicate faces"));
    if (r.points_duplicated > 0)
        m.push_back("cut the surface apart at non-manifold edges and vertices and non-orientable seams (" +
                    plural(r.points_duplicated, "point", "points") + " duplicated)");
    if (r.border_edges_stitched > 0)
        m.push_back("stitched " + plural(r.border_edges_stitched, "pair", "pairs") + " of coincident boundary edges");
    if (r.components_removed > 0)
        m.push_back("removed " + plural(r.components_removed, "component", "components") + " of negligible area (" +
                    std::to_string(r.removed_area) + " in all)");
    if (r.holes_filled > 0)
        m.push_back("filled " + plural(r.holes_filled, "hole", "holes") + " with " +
                    plural(r.hole_faces_added, "triangle", "triangles"));
    if (r.holes_kept > 0)
        m.push_back("kept " + plural(r.holes_kept, "hole", "holes") + " larger than the fill size as boundary");
    if (r.orientation_flips > 0)
        m.push_back("flipped " + plural(r.orientation_flips, "face", "faces") + " to orient the surface consistently");
}

/// The checks the result promises, on its own indices (coincident points of two sheets stay two vertices).
void check_result(const PolygonMesh& mesh)
{
    const io::MeshDiagnosis d = io::validate(mesh);
    if (d.non_manifold_edges + d.non_manifold_vertices + d.inconsistent_orientation_edges > 0 || !d.orientable)
        throw TopologyError("repair: the repaired mesh is still not an oriented manifold (" +
                            std::to_string(d.non_manifold_edges) + " non-manifold edges, " +
                            std::to_string(d.non_manifold_vertices) + " non-manifold vertices, " +
                            std::to_string(d.inconsistent_orientation_edges) + " inconsistent edges)");
    if (mesh.faces.empty())
        throw InvalidInput("repair: no face is left");
}

/// True where the surface repair could change nothing on this triangle mesh (cleaned, fan-triangulated): a closed,
/// consistently oriented manifold (nothing to cut, stitch or fill) whose components all have at least the least
/// area kept and enclose a positive volume. Sets `components`. Two faces on the same three vertices need no test of
/// their own: in a manifold they are a component by themselves, of zero volume.
bool needs_no_surface_repair(const PolygonMesh& mesh, const RepairOptions& options, int& components)
{
    const io::MeshDiagnosis d = io::validate(mesh);
    if (!d.is_clean_manifold() || d.boundary_edges > 0)
        return false;
    const int n = static_cast<int>(mesh.points.size());
    io::detail::UnionFind sets(n);
    for (const auto& t : mesh.faces) {
        sets.unite(t[0], t[1]);
        sets.unite(t[0], t[2]);
    }
    std::vector<int> root_component(n, -1), apex(n, -1);
    std::vector<double> area, volume;
    for (const auto& t : mesh.faces) {
        const int root = sets.find(t[0]);
        if (root_component[root] < 0) {
            root_component[root] = static_cast<int>(area.size());
            apex[root] = t[0]; // a vertex of the component: a far-away origin would lose the volume to rounding
            area.push_back(0.0);
            volume.push_back(0.0);
        }
        const int c = root_component[root];
        const Vec3& o = mesh.points[apex[root]];
        const Vec3 a = mesh.points[t[0]] - o, b = mesh.points[t[1]] - o, e = mesh.points[t[2]] - o;
        area[c] += 0.5 * (b - a).cross(e - a).norm();
        volume[c] += a.dot(b.cross(e));
    }
    const double total = std::accumulate(area.begin(), area.end(), 0.0);
    for (std::size_t c = 0; c < area.size(); ++c)
        if (area[c] < options.min_component_area * total || !(volume[c] > 0.0))
            return false;
    components = static_cast<int>(area.size());
    return true;
}

} // namespace

bool RepairResult::changed_surface() const
{
    return duplicate_faces_removed + points_duplicated + border_edges_stitched + components_removed + holes_filled +
               orientation_flips >
           0;
}

RepairResult repair_mesh(const PolygonMesh& input, const RepairOptions& options)
{
    if (!(options.fill_holes >= 0.0) || !(options.min_component_area >= 0.0 && options.min_component_area < 1.0))
        throw InvalidInput("repair: fill_holes must not be negative and min_component_area must be in [0, 1)");
    check_input(input);
    RepairResult result;
    PolygonMesh mesh = input;
    mesh.feature_edges.clear();
    mesh.normals.clear();
    mesh.face_region.clear();
    report_progress(options.progress, "repair", 0.0);
    if (options.strict) {
        io::RepairReport report;
        try {
            report = io::repair(mesh);
        } catch (const TopologyError& e) { // names the first offending element
            throw TopologyError(std::string("strict repair refuses to cut the surface: ") + e.what());
        }
        take_counts(report, result);
        fan_triangulate(mesh);
        result.mesh = std::move(mesh);
        result.components = io::validate(result.mesh).components;
        report_progress(options.progress, "repair", 1.0);
        return result;
    }
    take_counts(io::clean(mesh), result); // no orientation yet: its flips are counted by the repairer
    if (mesh.faces.empty())
        throw InvalidInput("repair: every face of the mesh is degenerate");
    fan_triangulate(mesh);
    if (needs_no_surface_repair(mesh, options, result.components)) { // most inputs: no CGAL round trip
        describe(result);
        result.mesh = std::move(mesh);
        report_progress(options.progress, "repair", 1.0);
        return result;
    }
    std::vector<Point> points;
    std::vector<Polygon> triangles;
    to_triangle_soup(mesh, points, triangles);
    SurfaceRepairer repairer(options, result);
    repairer.run(std::move(points), std::move(triangles));
    result.mesh = repairer.take_mesh();
    describe(result);
    check_result(result.mesh);
    report_progress(options.progress, "repair", 1.0);
    return result;
}

} // namespace remesh
