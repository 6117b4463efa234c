// Legacy VTK reader (POLYDATA and UNSTRUCTURED_GRID, ascii and big-endian binary, file versions up to 5.1): points, polygons, triangle strips and surface cells as faces; vertices and lines skipped, volume cells refused.
#include "io/readers.h"
#include "io/text_scanner.h"

namespace remesh::io::detail {
namespace {

/// The byte size of a legacy VTK data type, 0 if unknown.
int vtk_type_size(std::string_view type)
{
    struct Entry {
        std::string_view name;
        int size;
    };
    static constexpr Entry kTypes[] = {
        {"unsigned_char", 1}, {"char", 1},  {"unsigned_short", 2}, {"short", 2},         {"unsigned_int", 4},
        {"int", 4},           {"float", 4}, {"unsigned_long", 8},  {"long", 8},          {"double", 8},
        {"vtktypeint64", 8},  {"vtktypeuint64", 8}, {"vtkIdType", 8},
    };
    for (const Entry& e : kTypes)
        if (type == e.name)
            return e.size;
    return 0;
}

bool vtk_type_is_real(std::string_view type) { return type == "float" || type == "double"; }
bool vtk_type_is_signed(std::string_view type) { return type.substr(0, 8) != "unsigned" && type != "vtktypeuint64"; }

/// A polygon cell: every point is a corner.
constexpr int kAllPoints = 0x7fffffff;

/// A cell's kind by its VTK cell type: the corners it has as a face (0: skipped, -1: volume, -2: unknown),
/// with 8 (pixel) and 6 (triangle strip) converted by the caller.
int vtk_face_corners(std::int64_t type)
{
    switch (type) {
    case 1: case 2: case 3: case 4: case 21: case 35: return 0; // vertices and lines
    case 5: case 22: case 34: return 3;                          // triangles, first order and quadratic
    case 9: case 23: case 28: return 4;                          // quads
    case 7: return kAllPoints;                                   // a polygon
    case 10: case 11: case 12: case 13: case 14: case 15: case 16: case 24: case 25: case 26: case 27: case 29:
    case 42: return -1;
    default: return -2;
    }
}

class VtkReader {
public:
    VtkReader(std::string_view bytes, const std::string& path) : in_(bytes, path) {}

    PolygonMesh run()
    {
        read_header();
        for (std::string_view t = in_.token(); !t.empty(); t = in_.token()) {
            if (t == "POINTS")
                read_points();
            else if (t == "POLYGONS" || t == "TRIANGLE_STRIPS" || t == "VERTICES" || t == "LINES")
                read_polydata_cells(t);
            else if (t == "CELLS" && unstructured_)
                cells_ = read_cells("CELLS");
            else if (t == "CELL_TYPES" && unstructured_)
                read_cell_types();
            else if (t == "FIELD")
                skip_field();
            else if (t == "METADATA")
                skip_metadata();
            else if (t == "POINT_DATA" || t == "CELL_DATA")
                break; // attributes: nothing of the surface follows
            else
                in_.fail("unexpected keyword " + detail::quoted(t));
        }
        if (unstructured_ && !cells_.empty() && !typed_)
            in_.fail("CELLS without CELL_TYPES");
        return std::move(mesh_);
    }

private:
    void read_header()
    {
        const std::string_view first = in_.rest_of_line();
        constexpr std::string_view kMagic = "# vtk DataFile Version";
        if (first.substr(0, kMagic.size()) != kMagic)
            in_.fail("not a legacy VTK file (the first line is not '# vtk DataFile Version x.x')");
        std::string_view rest = first.substr(kMagic.size());
        double version = 0;
        parse_double(next_token(rest), version);
        offsets_layout_ = version >= 5;
        in_.rest_of_line(); // the title
        const std::string_view encoding = in_.required("ASCII or BINARY");
        if (encoding != "ASCII" && encoding != "BINARY")
            in_.fail("expected ASCII or BINARY, found " + detail::quoted(encoding));
        binary_ = encoding == "BINARY";
        if (in_.required("DATASET") != "DATASET")
            in_.fail("expected DATASET");
        const std::string_view dataset = in_.required("the dataset type");
        if (dataset != "POLYDATA" && dataset != "UNSTRUCTURED_GRID")
            in_.fail("dataset " + detail::quoted(dataset) + " is not read (POLYDATA and UNSTRUCTURED_GRID are)");
        unstructured_ = dataset == "UNSTRUCTURED_GRID";
    }

    std::int64_t count(const char* what)
    {
        const std::int64_t n = in_.integer(what);
        if (n < 0)
            in_.fail(std::string("negative ") + what);
        return n;
    }

    std::string_view data_type()
    {
        const std::string_view type = in_.required("a data type");
        if (vtk_type_size(type) == 0)
            in_.fail("unknown data type " + detail::quoted(type));
        if (binary_)
            in_.skip_line_end();
        return type;
    }

    template <class T>
    double binary_as_double() { return static_cast<double>(in_.binary<T>(true, "all values")); }

    /// One value of a data type: a token, or its big-endian bytes.
    double value(std::string_view type)
    {
        if (!binary_)
            return vtk_type_is_real(type) ? in_.real("number") : static_cast<double>(in_.integer("integer"));
        switch (vtk_type_size(type)) {
        case 1: return vtk_type_is_signed(type) ? binary_as_double<std::int8_t>() : binary_as_double<std::uint8_t>();
        case 2: return vtk_type_is_signed(type) ? binary_as_double<std::int16_t>() : binary_as_double<std::uint16_t>();
        case 4:
            if (vtk_type_is_real(type))
                return binary_as_double<float>();
            return vtk_type_is_signed(type) ? binary_as_double<std::int32_t>() : binary_as_double<std::uint32_t>();
        default:
            if (vtk_type_is_real(type))
                return binary_as_double<double>();
            return vtk_type_is_signed(type) ? binary_as_double<std::int64_t>() : binary_as_double<std::uint64_t>();
        }
    }

    /// An integer of a data type: a point index, a cell size or offset.
    std::int64_t integer(std::string_view type, const char* what)
    {
        const double v = value(type);
        if (vtk_type_is_real(type) || !(v >= -9.0e15 && v <= 9.0e15))
            in_.fail(std::string("malformed ") + what);
        return static_cast<std::int64_t>(v);
    }

    void read_points()
    {
        if (!mesh_.points.empty())
            in_.fail("a second POINTS section");
        const std::int64_t n = count("point count");
        if (n > 0x7ffffffe)
            in_.fail("point count larger than an index can hold");
        const std::string_view type = data_type();
        for (std::int64_t v = 0; v < n; ++v) {
            Vec3 p;
            for (int k = 0; k < 3; ++k)
                p[k] = value(type);
            mesh_.points.push_back(p);
        }
    }

    /// The cells after a POLYGONS, CELLS... keyword: counts then sizes and indices (the layout before 5.0), or
    /// OFFSETS and CONNECTIVITY arrays (5.x). Indices are checked against the points.
    std::vector<std::vector<int>> read_cells(std::string_view keyword)
    {
        const std::int64_t n = count("cell count");
        const std::int64_t size = count("cell list size");
        return offsets_layout_ ? read_offset_cells(keyword, n, size) : read_counted_cells(n, size);
    }

    std::vector<std::vector<int>> read_counted_cells(std::int64_t n, std::int64_t size)
    {
        if (binary_)
            in_.skip_line_end();
        std::vector<std::vector<int>> cells;
        std::int64_t used = 0;
        for (std::int64_t c = 0; c < n; ++c) {
            const std::int64_t k = integer("int", "cell size");
            used += k + 1;
            if (k < 0 || used > size)
                in_.fail("cell " + std::to_string(c) + " overruns the list size " + std::to_string(size));
            cells.push_back(read_indices(k, "int"));
        }
        if (used != size)
            in_.fail("the cells use " + std::to_string(used) + " entries, the header says " + std::to_string(size));
        return cells;
    }

    std::vector<std::vector<int>> read_offset_cells(std::string_view keyword, std::int64_t n, std::int64_t size)
    {
        if (in_.required("OFFSETS") != "OFFSETS")
            in_.fail("expected OFFSETS after " + std::string(keyword));
        std::string_view type = data_type();
        std::vector<std::int64_t> offsets;
        for (std::int64_t k = 0; k < n; ++k) {
            offsets.push_back(integer(type, "offset"));
            if (offsets.back() < (k ? offsets[k - 1] : 0) || offsets.back() > size)
                in_.fail("offsets must start at 0, grow and stay within the connectivity size " + std::to_string(size));
        }
        if (in_.required("CONNECTIVITY") != "CONNECTIVITY")
            in_.fail("expected CONNECTIVITY");
        type = data_type();
        std::vector<std::vector<int>> cells;
        for (std::size_t c = 0; c + 1 < offsets.size(); ++c)
            cells.push_back(read_indices(offsets[c + 1] - offsets[c], type));
        if (!offsets.empty() && offsets.back() != size)
            in_.fail("the last offset " + std::to_string(offsets.back()) + " is not the connectivity size " +
                     std::to_string(size));
        return cells;
    }

    std::vector<int> read_indices(std::int64_t k, std::string_view type)
    {
        std::vector<int> cell;
        for (std::int64_t i = 0; i < k; ++i) {
            const std::int64_t v = integer(type, "point index");
            if (v < 0 || v >= static_cast<std::int64_t>(mesh_.points.size()))
                in_.fail("point index " + std::to_string(v) + " is out of range (" +
                         std::to_string(mesh_.points.size()) + " points)");
            cell.push_back(static_cast<int>(v));
        }
        return cell;
    }

    void add_strip(const std::vector<int>& strip)
    {
        for (std::size_t k = 0; k + 2 < strip.size(); ++k)
            if (k % 2 == 0)
                mesh_.faces.push_back({strip[k], strip[k + 1], strip[k + 2]});
            else
                mesh_.faces.push_back({strip[k + 1], strip[k], strip[k + 2]});
    }

    void read_polydata_cells(std::string_view keyword)
    {
        if (unstructured_)
            in_.fail(std::string(keyword) + " in an UNSTRUCTURED_GRID (it has CELLS)");
        std::vector<std::vector<int>> cells = read_cells(keyword);
        if (keyword == "POLYGONS")
            for (auto& cell : cells)
                mesh_.faces.push_back(std::move(cell));
        if (keyword == "TRIANGLE_STRIPS")
            for (const auto& cell : cells)
                add_strip(cell);
    }

    void read_cell_types()
    {
        const std::int64_t n = count("cell count");
        if (n != static_cast<std::int64_t>(cells_.size()))
            in_.fail("CELL_TYPES lists " + std::to_string(n) + " cells, CELLS has " + std::to_string(cells_.size()));
        if (binary_)
            in_.skip_line_end();
        for (auto& cell : cells_) {
            const std::int64_t type = integer("int", "cell type");
            add_typed_cell(type, cell);
        }
        typed_ = true;
    }

    void add_typed_cell(std::int64_t type, std::vector<int>& cell)
    {
        const int corners = vtk_face_corners(type);
        if (type == 6)
            return add_strip(cell);
        if (type == 8 && cell.size() == 4)
            return mesh_.faces.push_back({cell[0], cell[1], cell[3], cell[2]}); // a pixel's points go row by row
        if (corners == -1)
            in_.fail("volume cells are not read (VTK cell type " + std::to_string(type) +
                     "): quadmesh reads surface meshes; extract the surface first");
        if (corners < 0 || type == 8)
            in_.fail("unknown or malformed cell of VTK type " + std::to_string(type));
        if (corners == 0)
            return;
        if (cell.size() < static_cast<std::size_t>(corners == kAllPoints ? 3 : corners))
            in_.fail("a cell of type " + std::to_string(type) + " with " + std::to_string(cell.size()) + " points");
        if (static_cast<int>(cell.size()) > corners)
            cell.resize(static_cast<std::size_t>(corners)); // the corners of a higher-order cell come first
        mesh_.faces.push_back(std::move(cell));
    }

    /// FIELD name n, then n arrays "name components tuples type" and their values: skipped.
    void skip_field()
    {
        in_.required("the field name");
        const std::int64_t arrays = count("array count");
        for (std::int64_t a = 0; a < arrays; ++a) {
            in_.required("an array name");
            const std::int64_t components = count("component count");
            const std::int64_t tuples = count("tuple count");
            if (components > 0x7fffffff || tuples > 0x7fffffff)
                in_.fail("field array larger than the file can hold");
            const std::int64_t values = components * tuples;
            const std::string_view type = data_type();
            for (std::int64_t k = 0; k < values; ++k)
                value(type);
            if (binary_)
                in_.skip_line_end();
        }
    }

    /// METADATA and its lines up to an empty one.
    void skip_metadata()
    {
        in_.rest_of_line();
        while (in_.remaining_bytes() > 0) {
            std::string_view line = in_.rest_of_line();
            if (next_token(line).empty())
                return;
        }
    }

    DataCursor in_;
    PolygonMesh mesh_;
    std::vector<std::vector<int>> cells_;
    bool binary_ = false, unstructured_ = false, offsets_layout_ = false, typed_ = false;
};

} // namespace

PolygonMesh read_vtk(std::string_view bytes, const std::string& path) { return VtkReader(bytes, path).run(); }

} // namespace remesh::io::detail
