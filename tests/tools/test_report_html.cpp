// End-to-end tests of `quadmesh report --html`: the page is written with its pictures, and a bad --viewer folder fails without writing it.
#include "remesh/io/io.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace remesh;

namespace {

std::filesystem::path html_temp(const std::string& name)
{
    return std::filesystem::temp_directory_path() / ("quadmesh-html-test-" + std::to_string(::getpid()) + "-" + name);
}

std::string slurp(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::size_t occurrences(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

/// A quad cube with one region per side (the result) and a finer triangulated cube (the input), as OBJ files.
struct CubeFiles {
    std::filesystem::path input = html_temp("input.obj"), result = html_temp("result.obj");
    CubeFiles()
    {
        PolygonMesh r = test::make_cube(2, 1.0, true);
        for (std::size_t f = 0; f < r.faces.size(); ++f)
            r.face_region.push_back(static_cast<int>(f / 4)); // make_cube emits the sides one after the other
        io::write_mesh(r, result.string());
        io::write_mesh(test::make_cube(4, 1.0), input.string());
    }
    ~CubeFiles()
    {
        std::filesystem::remove(input);
        std::filesystem::remove(result);
    }
};

int run(const std::string& args)
{
    const std::string cmd = std::string(REMESH_QUADMESH_EXE) + " report " + args + " --samples 2000 --quiet 2>/dev/null";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

TEST(ToolReportHtml, WritesTheSelfContainedPage)
{
    const CubeFiles files;
    const auto page = html_temp("page.html");
    ASSERT_EQ(run(files.input.string() + " " + files.result.string() + " --html " + page.string() +
                  " --no-viewer --title cube-check"),
              0);
    const std::string html = slurp(page);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("<h1>cube-check</h1>"), std::string::npos);
    EXPECT_EQ(occurrences(html, "data:image/png;base64,"), 12u); // 4 rows x 3 views
    EXPECT_NE(html.find("closest result face"), std::string::npos); // the input's regions come from the result
    EXPECT_NE(html.find("Left out (--no-viewer)."), std::string::npos);
    std::filesystem::remove(page);

    // The result alone: no segmentation row.
    ASSERT_EQ(run(files.result.string() + " --html " + page.string() + " --no-viewer"), 0);
    EXPECT_EQ(occurrences(slurp(page), "data:image/png;base64,"), 9u);
    std::filesystem::remove(page);
}

TEST(ToolReportHtml, MissingViewerFolderFailsWithoutAPage)
{
    const CubeFiles files;
    const auto page = html_temp("noviewer.html");
    const auto empty = html_temp("empty-dir");
    std::filesystem::create_directories(empty);
    EXPECT_NE(run(files.result.string() + " --html " + page.string() + " --viewer " + empty.string()), 0);
    EXPECT_FALSE(std::filesystem::exists(page));
    std::filesystem::remove_all(empty);
}
