// Validation of every mesh of data/ against the counts of MANIFEST.tsv (computed independently when the data was collected).
#include "remesh/io/io.h"
#include "remesh/io/validate.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

using namespace remesh;

namespace {

using Row = std::map<std::string, std::string>;

std::vector<std::string> split_tabs(const std::string& line)
{
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, '\t');)
        cells.push_back(cell);
    return cells;
}

std::vector<Row> manifest_rows()
{
    std::ifstream in(test::data_path("MANIFEST.tsv"));
    std::string line;
    std::getline(in, line);
    const auto header = split_tabs(line);
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        if (line.empty())
            continue;
        const auto cells = split_tabs(line);
        Row row;
        for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k)
            row[header[k]] = cells[k];
        rows.push_back(row);
    }
    return rows;
}

/// Compares one integer column of the manifest with a computed value ("n/a" means undefined: -1).
void expect_column(const Row& row, const std::string& column, int computed)
{
    const std::string& cell = row.at(column);
    const int expected = cell == "n/a" ? -1 : std::stoi(cell);
    EXPECT_EQ(computed, expected) << row.at("filename") << ": column " << column;
}

} // namespace

TEST(Manifest, EveryRowIsDiagnosedWithTheListedCounts)
{
    const auto rows = manifest_rows();
    ASSERT_GE(rows.size(), 20u) << "MANIFEST.tsv not found or short at " << test::data_path("MANIFEST.tsv");
    for (const Row& row : rows) {
        SCOPED_TRACE(row.at("filename"));
        const PolygonMesh mesh = io::read_mesh(test::data_path(row.at("filename")));
        const io::MeshDiagnosis d = io::validate(mesh);
        expect_column(row, "V", d.vertices);
        expect_column(row, "F", d.faces);
        expect_column(row, "boundary_edges", d.boundary_edges);
        expect_column(row, "boundary_loops", d.boundary_loops);
        expect_column(row, "nonmanifold_edges", d.non_manifold_edges);
        expect_column(row, "nonmanifold_vertices", d.non_manifold_vertices);
        expect_column(row, "components", d.components);
        expect_column(row, "unreferenced_vertices", d.unreferenced_vertices);
        expect_column(row, "duplicate_vertices", d.duplicate_vertices);
        expect_column(row, "degenerate_faces", d.degenerate_faces);
        expect_column(row, "inconsistent_orient_edges", d.inconsistent_orientation_edges);
        expect_column(row, "euler_char", d.euler_characteristic);
        expect_column(row, "genus", d.genus);
        EXPECT_EQ(d.non_finite_coordinates, 0);
        EXPECT_EQ(d.out_of_range_indices, 0);
    }
}
