// quadmesh repair: a broken triangle mesh (soup, non-manifold, non-orientable, holes) in, an oriented manifold triangle mesh out, and what was done.
#include "commands.h"
#include "input.h"

#include "remesh/io/io.h"

#include <fstream>
#include <iostream>

namespace quadmesh {
namespace {

struct RepairCommandArgs {
    std::string input, output, json_file;
    RepairArgs repair;
    bool quiet = false;
};

int run_repair(const RepairCommandArgs& args)
{
    const LoadedInput in = load_input(args.input, args.repair.options());
    remesh::io::WriteOptions write;
    write.face_colors = false;
    remesh::io::write_mesh(in.polygons, args.output, write);
    if (!args.quiet) {
        for (const std::string& line : in.repairs)
            std::cerr << "repaired: " << line << "\n";
        std::cout << args.output << ": " << in.polygons.points.size() << " vertices, " << in.polygons.faces.size()
                  << " triangles, " << in.repair.components << (in.repair.components == 1 ? " component" : " components")
                  << (in.repairs.empty() ? ", nothing to repair" : "") << "\n";
    }
    if (!args.json_file.empty()) {
        nlohmann::json j = repair_json(in.repair);
        j["input"] = args.input;
        j["output"] = args.output;
        j["vertices"] = in.polygons.points.size();
        j["faces"] = in.polygons.faces.size();
        std::ofstream(args.json_file) << j.dump(2) << "\n";
    }
    return 0;
}

} // namespace

Command register_repair(CLI::App& parent)
{
    auto args = std::make_shared<RepairCommandArgs>();
    Command cmd;
    cmd.app = parent.add_subcommand("repair", "Repair a mesh into an oriented manifold triangle mesh and list what was done "
                                              "(what `remesh` does before remeshing)");
    cmd.app->option_defaults()->always_capture_default();
    cmd.app->add_option("input", args->input, "input mesh (.obj .off .ply .stl .msh .vtk .inp)")->required();
    cmd.app->add_option("-o,--output", args->output, "repaired mesh (.obj .off .ply .glb .gltf .msh .vtk)")->required();
    args->repair.add_to(cmd.app);
    cmd.app->add_option("--json", args->json_file, "write the counts of every repair as JSON");
    cmd.app->add_flag("--quiet", args->quiet, "print nothing but errors");
    cmd.run = [args] { return run_repair(*args); };
    return cmd;
}

} // namespace quadmesh
