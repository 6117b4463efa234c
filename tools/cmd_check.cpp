// quadmesh check: reads a mesh and prints its diagnosis (counts of every problem) and what repair would do; exit 0 clean, 1 problems, 2 unreadable.
#include "commands.h"
#include "input.h"

#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"
#include "remesh/repair/repair.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <map>

namespace quadmesh {
namespace {

struct CheckArgs {
    std::string input;
    bool json = false;
};

/// Face counts by number of vertices.
std::map<std::size_t, int> face_sizes(const remesh::PolygonMesh& mesh)
{
    std::map<std::size_t, int> sizes;
    for (const auto& f : mesh.faces)
        ++sizes[f.size()];
    return sizes;
}

nlohmann::json diagnosis_json(const std::string& path, const remesh::PolygonMesh& mesh,
                              const remesh::io::MeshDiagnosis& d)
{
    nlohmann::json sizes = nlohmann::json::object();
    for (const auto& [n, count] : face_sizes(mesh))
        sizes[std::to_string(n)] = count;
    return {{"file", path},
            {"clean_manifold", d.is_clean_manifold()},
            {"vertices", d.vertices},
            {"faces", d.faces},
            {"face_sizes", sizes},
            {"feature_edges", mesh.feature_edges.size()},
            {"bounding_box_diagonal", remesh::bounding_box_diagonal(mesh.points)},
            {"components", d.components},
            {"boundary_edges", d.boundary_edges},
            {"boundary_loops", d.boundary_loops},
            {"euler_characteristic", d.euler_characteristic},
            {"genus", d.genus >= 0 ? nlohmann::json(d.genus) : nlohmann::json(nullptr)},
            {"orientable", d.orientable},
            {"non_manifold_edges", d.non_manifold_edges},
            {"non_manifold_vertices", d.non_manifold_vertices},
            {"inconsistent_orientation_edges", d.inconsistent_orientation_edges},
            {"duplicate_vertices", d.duplicate_vertices},
            {"unreferenced_vertices", d.unreferenced_vertices},
            {"degenerate_faces", d.degenerate_faces},
            {"non_finite_coordinates", d.non_finite_coordinates},
            {"out_of_range_indices", d.out_of_range_indices},
            {"messages", d.messages}};
}

void print_text(const std::string& path, const remesh::PolygonMesh& mesh, const remesh::io::MeshDiagnosis& d)
{
    std::cout << path << ": " << d.vertices << " vertices, " << d.faces << " faces (";
    const char* sep = "";
    for (const auto& [n, count] : face_sizes(mesh)) {
        std::cout << sep << count << " with " << n << " vertices";
        sep = ", ";
    }
    std::cout << ")\n";
    std::cout << "  components " << d.components << ", boundary edges " << d.boundary_edges << " in "
              << d.boundary_loops << " loops, Euler characteristic " << d.euler_characteristic << ", genus "
              << (d.genus >= 0 ? std::to_string(d.genus) : std::string("undefined")) << ", "
              << (d.orientable ? "orientable" : "not orientable") << "\n";
    const std::pair<const char*, int> counts[] = {
        {"non-manifold edges", d.non_manifold_edges},
        {"non-manifold vertices", d.non_manifold_vertices},
        {"inconsistently oriented edges", d.inconsistent_orientation_edges},
        {"duplicate vertices", d.duplicate_vertices},
        {"unreferenced vertices", d.unreferenced_vertices},
        {"degenerate faces", d.degenerate_faces},
        {"non-finite coordinates", d.non_finite_coordinates},
        {"out-of-range indices", d.out_of_range_indices},
    };
    for (const auto& [name, count] : counts)
        if (count > 0)
            std::cout << "  " << name << ": " << count << "\n";
    for (const std::string& m : d.messages)
        std::cout << "  - " << m << "\n";
    std::cout << (d.is_clean_manifold() ? "clean manifold mesh\n" : "the mesh has problems\n");
}

/// What `quadmesh repair` (and so `remesh`) would do to the mesh: its list of repairs, or why it cannot.
nlohmann::json repair_preview(const std::string& path, const remesh::PolygonMesh& mesh, const remesh::io::MeshDiagnosis& d)
{
    try {
        require_repairable(d, path);
        nlohmann::json j = repair_json(remesh::repair_mesh(mesh));
        j["possible"] = true;
        return j;
    } catch (const remesh::Error& e) {
        return {{"possible", false}, {"messages", {e.what()}}};
    }
}

int run_check(const CheckArgs& args)
{
    const remesh::PolygonMesh mesh = remesh::io::read_mesh(args.input);
    const remesh::io::MeshDiagnosis d = remesh::io::validate(mesh);
    const nlohmann::json repair = repair_preview(args.input, mesh, d);
    if (args.json) {
        nlohmann::json j = diagnosis_json(args.input, mesh, d);
        j["repair"] = repair;
        std::cout << j.dump(2) << "\n";
    } else {
        print_text(args.input, mesh, d);
        const auto& lines = repair["messages"];
        if (!repair["possible"].get<bool>())
            std::cout << "repair is not possible: " << lines[0].get<std::string>() << "\n";
        else if (lines.empty())
            std::cout << "repair would change nothing\n";
        else {
            std::cout << "what repair (and remesh) would do:\n";
            for (const auto& line : lines)
                std::cout << "  - " << line.get<std::string>() << "\n";
        }
    }
    return d.is_clean_manifold() ? 0 : 1;
}

} // namespace

Command register_check(CLI::App& parent)
{
    auto args = std::make_shared<CheckArgs>();
    Command cmd;
    cmd.app = parent.add_subcommand("check", "Diagnose a mesh (.obj .off .ply .stl .msh .vtk .inp) and say what repair would do: exit 0 if it "
                                             "is a clean manifold, 1 if it has problems, 2 if it cannot be read");
    cmd.app->add_option("mesh", args->input, "the mesh file")->required();
    cmd.app->add_flag("--json", args->json, "print the diagnosis as JSON");
    cmd.run = [args] { return run_check(*args); };
    return cmd;
}

} // namespace quadmesh
