// End-to-end tests of quadmesh batch: a folder remeshed input by input in child processes, a bad file, a crash and a hang failing alone, the summary, the rerun that skips.
#include "remesh/compose/stitch.h"
#include "remesh/io/io.h"

#include "test_meshes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace remesh;
namespace fs = std::filesystem;

namespace {

/// A fresh folder for one test, removed afterwards.
struct TempFolder {
    fs::path path;
    explicit TempFolder(const std::string& name)
        : path(fs::temp_directory_path() / ("quadmesh_batch_" + std::to_string(::getpid()) + "_" + name))
    {
        fs::remove_all(path);
        fs::create_directories(path / "in");
    }
    ~TempFolder() { fs::remove_all(path); }
};

/// Runs quadmesh with these arguments; returns its exit code (-1 when a signal ended it).
int quadmesh(const std::string& args)
{
    const int status = std::system((std::string(REMESH_QUADMESH_EXE) + " " + args + " >/dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The summary lines by input file name.
std::map<std::string, nlohmann::json> summary(const fs::path& out, std::size_t* lines = nullptr)
{
    std::ifstream in(out / "summary.jsonl");
    std::map<std::string, nlohmann::json> by_name;
    std::size_t n = 0;
    for (std::string line; std::getline(in, line); ++n) {
        const nlohmann::json j = nlohmann::json::parse(line);
        by_name[fs::path(j.at("file").get<std::string>()).filename().string()] = j;
    }
    if (lines)
        *lines = n;
    return by_name;
}

/// Three good meshes in three formats and one file that is no mesh.
void write_inputs(const fs::path& in)
{
    io::write_mesh(test::make_cube(4), (in / "cube.obj").string());
    io::write_mesh(test::make_sphere(12), (in / "sphere.off").string());
    io::write_mesh(test::make_torus(24, 12), (in / "torus.ply").string());
    std::ofstream(in / "garbage.obj") << "this is no mesh\nv 1 2\nf 7 8 9 10\n\x01\x02\x03";
    std::ofstream(in / "notes.txt") << "not a mesh extension: ignored\n";
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

} // namespace

TEST(Batch, ThreeGoodMeshesAndAGarbageFileThenARerunThatSkips)
{
    const TempFolder tmp("good_and_garbage");
    const fs::path in = tmp.path / "in", out = tmp.path / "out";
    write_inputs(in);
    const std::string args = "batch " + quoted(in) + " -o " + quoted(out) + " --jobs 2 --delta 10% --regions 6";
    ASSERT_EQ(quadmesh(args), 1); // one input failed

    std::size_t lines = 0;
    std::map<std::string, nlohmann::json> s = summary(out, &lines);
    EXPECT_EQ(lines, 4u);
    ASSERT_EQ(s.count("garbage.obj"), 1u);
    EXPECT_EQ(s["garbage.obj"]["status"], "failed");
    EXPECT_NE(s["garbage.obj"]["message"].get<std::string>().find("garbage.obj"), std::string::npos);
    EXPECT_EQ(s["garbage.obj"]["exit_code"], 2); // quadmesh remesh: unreadable
    EXPECT_FALSE(fs::exists(out / "garbage.obj"));
    std::map<std::string, fs::file_time_type> written;
    for (const auto& [name, file] : std::vector<std::pair<std::string, std::string>>{
             {"cube", "cube.obj"}, {"sphere", "sphere.off"}, {"torus", "torus.ply"}}) {
        ASSERT_EQ(s.count(file), 1u) << file;
        const nlohmann::json& line = s[file];
        EXPECT_EQ(line["status"], "ok") << line.dump();
        const fs::path output = out / (name + ".obj");
        ASSERT_TRUE(fs::exists(output)) << output;
        const PolygonMesh m = io::read_mesh(output.string());
        EXPECT_GT(m.faces.size(), 0u);
        EXPECT_EQ(count_boundary_edges(m), 0);
        EXPECT_EQ(line["table1"]["output_faces"], m.faces.size());
        EXPECT_GT(line["table1"]["input_faces"].get<int>(), 0);
        EXPECT_TRUE(line["stages"].contains("selection_s"));
        EXPECT_GE(line["wall_s"].get<double>(), line["total_s"].get<double>());
        EXPECT_EQ(line["output"], output.string());
        written[name] = fs::last_write_time(output);
    }
    EXPECT_EQ(s["cube.obj"]["regions"], 6); // the remesh options reach the children

    // The rerun remeshes nothing that is up to date: outputs untouched, their lines kept and marked skipped.
    ASSERT_EQ(quadmesh(args), 1);
    const std::map<std::string, nlohmann::json> again = summary(out, &lines);
    EXPECT_EQ(lines, 4u);
    for (const auto& [name, time] : written)
        EXPECT_EQ(fs::last_write_time(out / (name + ".obj")), time) << name;
    for (const char* file : {"cube.obj", "sphere.off", "torus.ply"}) {
        EXPECT_EQ(again.at(file)["status"], "skipped") << file;
        EXPECT_EQ(again.at(file)["table1"], s[file]["table1"]) << file;
    }
    EXPECT_EQ(again.at("garbage.obj")["status"], "failed");

    // An input newer than its output is remeshed again; so is every input with --force.
    fs::last_write_time(in / "cube.obj", written["cube"] + std::chrono::seconds(5));
    ASSERT_EQ(quadmesh(args), 1);
    EXPECT_EQ(summary(out).at("cube.obj")["status"], "ok");
    EXPECT_EQ(summary(out).at("sphere.off")["status"], "skipped");
    ASSERT_EQ(quadmesh(args + " --force"), 1);
    EXPECT_EQ(summary(out).at("sphere.off")["status"], "ok");
}

TEST(Batch, ACrashAndAHangFailAlone)
{
    const TempFolder tmp("crash");
    const fs::path in = tmp.path / "in", out = tmp.path / "out", exe = tmp.path / "fake-quadmesh";
    for (const char* name : {"a_cube", "crash", "hang"})
        io::write_mesh(test::make_cube(3), (in / (std::string(name) + ".obj")).string());
    // Stands in for quadmesh: dies of a segmentation fault on crash.obj, hangs on hang.obj, remeshes the rest.
    std::ofstream(exe) << "#!/bin/sh\ncase \"$2\" in\n  *crash.obj) kill -SEGV $$ ;;\n  *hang.obj) exec sleep 600 ;;\nesac\nexec "
                       << REMESH_QUADMESH_EXE << " \"$@\"\n";
    fs::permissions(exe, fs::perms::owner_all);
    ASSERT_EQ(quadmesh("batch " + quoted(in) + " -o " + quoted(out) + " --jobs 3 --timeout 20 --format ply --exe " +
                       quoted(exe)),
              1);
    const std::map<std::string, nlohmann::json> s = summary(out);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s.at("a_cube.obj")["status"], "ok");
    EXPECT_TRUE(fs::exists(out / "a_cube.ply"));
    EXPECT_EQ(s.at("crash.obj")["status"], "crashed");
    EXPECT_NE(s.at("crash.obj")["message"].get<std::string>().find("signal 11"), std::string::npos);
    EXPECT_EQ(s.at("hang.obj")["status"], "timeout");
    EXPECT_LT(s.at("hang.obj")["wall_s"].get<double>(), 60.0); // killed at 20 s, not after its 600 s
}

TEST(Batch, AllGoodExitsZeroAndStrictReachesTheChildren)
{
    const TempFolder tmp("all_good");
    const fs::path in = tmp.path / "in", out = tmp.path / "out";
    io::write_mesh(test::make_cube(3), (in / "cube.obj").string());
    // --strict reaches the child: two cubes touching at a corner are refused instead of repaired.
    PolygonMesh touching = test::make_union(test::make_cube(3), test::make_cube(3), Vec3(1, 1, 1));
    io::write_mesh(touching, (tmp.path / "touching.obj").string());
    EXPECT_EQ(quadmesh("batch " + quoted(in) + " -o " + quoted(out) + " --quiet"), 0);
    EXPECT_EQ(summary(out).at("cube.obj")["status"], "ok");
    fs::rename(tmp.path / "touching.obj", in / "touching.obj");
    EXPECT_EQ(quadmesh("batch " + quoted(in) + " -o " + quoted(out) + " --strict"), 1);
    EXPECT_EQ(summary(out).at("touching.obj")["status"], "failed");
    EXPECT_EQ(summary(out).at("touching.obj")["exit_code"], 1); // refused
    EXPECT_EQ(quadmesh("batch " + quoted(in) + " -o " + quoted(out)), 0); // repaired without --strict
}

TEST(Batch, RefusesBadFoldersAndOptions)
{
    const TempFolder tmp("usage");
    const fs::path in = tmp.path / "in";
    EXPECT_EQ(quadmesh("batch " + quoted(tmp.path / "missing") + " -o " + quoted(tmp.path / "out")), 2);
    EXPECT_EQ(quadmesh("batch " + quoted(in) + " -o " + quoted(in)), 1);
    EXPECT_EQ(quadmesh("batch " + quoted(in) + " -o " + quoted(tmp.path / "out") + " --format stl"), 1);
    EXPECT_EQ(quadmesh("batch " + quoted(in) + " -o " + quoted(tmp.path / "out") + " --delta five"), 1);
    EXPECT_EQ(quadmesh("batch " + quoted(in) + " -o " + quoted(tmp.path / "out") + " --jobs 0"), 2);
}
