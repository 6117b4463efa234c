// Gmsh MSH reader (versions 2.2 and 4.1, ascii and binary): nodes, and triangles and quads (corners of higher-order ones) as faces; points and lines skipped, volume elements refused.
#include "io/readers.h"
#include "io/text_scanner.h"

#include <unordered_map>

namespace remesh::io::detail {
namespace {

/// What a Gmsh element type is: its node count, its dimension and the corners it has as a face (types 1-31).
struct GmshType {
    int nodes = 0, dim = 0, corners = 0;
    const char* name = "";
};

GmshType gmsh_type(std::int64_t type)
{
    static const GmshType kTypes[] = {
        {},
        {2, 1, 0, "line"},          {3, 2, 3, "triangle"},    {4, 2, 4, "quadrangle"},   {4, 3, 0, "tetrahedron"},
        {8, 3, 0, "hexahedron"},    {6, 3, 0, "prism"},       {5, 3, 0, "pyramid"},      {3, 1, 0, "line"},
        {6, 2, 3, "triangle"},      {9, 2, 4, "quadrangle"},  {10, 3, 0, "tetrahedron"}, {27, 3, 0, "hexahedron"},
        {18, 3, 0, "prism"},        {14, 3, 0, "pyramid"},    {1, 0, 0, "point"},        {8, 2, 4, "quadrangle"},
        {20, 3, 0, "hexahedron"},   {15, 3, 0, "prism"},      {13, 3, 0, "pyramid"},     {9, 2, 3, "triangle"},
        {10, 2, 3, "triangle"},     {12, 2, 3, "triangle"},   {15, 2, 3, "triangle"},    {15, 2, 3, "triangle"},
        {21, 2, 3, "triangle"},     {4, 1, 0, "line"},        {5, 1, 0, "line"},         {6, 1, 0, "line"},
        {20, 3, 0, "tetrahedron"},  {35, 3, 0, "tetrahedron"}, {56, 3, 0, "tetrahedron"},
    };
    constexpr auto kCount = static_cast<std::int64_t>(sizeof kTypes / sizeof kTypes[0]);
    return type > 0 && type < kCount ? kTypes[type] : GmshType{};
}

class MshReader {
public:
    MshReader(std::string_view bytes, const std::string& path) : in_(bytes, path) {}

    PolygonMesh run()
    {
        for (std::string_view t = in_.token(); !t.empty(); t = in_.token()) {
            if (t == "$MeshFormat")
                read_format();
            else if (version_ == 0)
                in_.fail("not a Gmsh MSH file: expected $MeshFormat, found " + detail::quoted(t));
            else if (t == "$Nodes")
                version_ < 4 ? read_nodes_v2() : read_nodes_v4();
            else if (t == "$Elements")
                version_ < 4 ? read_elements_v2() : read_elements_v4();
            else if (t.front() == '$' && t.substr(0, 4) != "$End")
                skip_section(t);
            else
                in_.fail("unexpected " + detail::quoted(t) + " between sections");
        }
        if (version_ == 0)
            in_.fail("not a Gmsh MSH file: no $MeshFormat");
        return std::move(mesh_);
    }

private:
    void read_format()
    {
        const std::string_view v = in_.required("the MSH version");
        if (v.substr(0, 2) == "2.")
            version_ = 2;
        else if (v == "4.1")
            version_ = 4;
        else
            in_.fail("unsupported MSH version " + detail::quoted(v) + " (2.2 and 4.1 are read)");
        const std::int64_t type = in_.integer("file type");
        size_bytes_ = in_.integer("data size");
        if (type != 0 && type != 1)
            in_.fail("file type " + std::to_string(type) + " is neither 0 (ascii) nor 1 (binary)");
        if (size_bytes_ != 4 && size_bytes_ != 8)
            in_.fail("data size " + std::to_string(size_bytes_) + " is neither 4 nor 8");
        binary_ = type == 1;
        if (binary_) {
            in_.skip_line_end();
            const auto one = in_.binary<std::int32_t>(false, "the byte-order mark");
            if (one != 1 && one != 0x01000000)
                in_.fail("binary MSH without the integer 1 after the format line");
            big_endian_ = one != 1;
        }
        expect("$EndMeshFormat");
    }

    void expect(std::string_view end)
    {
        const std::string_view t = in_.required(std::string(end));
        if (t != end)
            in_.fail("expected " + std::string(end) + ", found " + detail::quoted(t));
    }

    /// Skips an unread section ($Entities, $PhysicalNames, $NodeData...) up to its end marker.
    void skip_section(std::string_view name)
    {
        const std::string end = "$End" + std::string(name.substr(1));
        for (std::string_view t = in_.token(); t != end; t = in_.token())
            if (t.empty())
                in_.fail("truncated file: no " + end);
    }

    /// An int of the body: a token, or 4 bytes in binary.
    std::int64_t integer(const char* what)
    {
        return binary_ ? in_.binary<std::int32_t>(big_endian_, what) : in_.integer(what);
    }
    /// A size_t of the 4.1 body: a token, or data-size bytes in binary.
    std::int64_t size(const char* what)
    {
        if (!binary_)
            return in_.integer(what);
        const std::uint64_t v = size_bytes_ == 8 ? in_.binary<std::uint64_t>(big_endian_, what)
                                                 : in_.binary<std::uint32_t>(big_endian_, what);
        if (v > (std::uint64_t(1) << 62))
            in_.fail(std::string(what) + " " + std::to_string(v) + " is out of range");
        return static_cast<std::int64_t>(v);
    }
    double real(const char* what) { return binary_ ? in_.binary<double>(big_endian_, what) : in_.real(what); }
    std::int64_t count(const char* what)
    {
        const std::int64_t n = in_.integer(what);
        if (n < 0)
            in_.fail(std::string("negative ") + what);
        if (binary_)
            in_.skip_line_end();
        return n;
    }

    void add_node(std::int64_t tag, const Vec3& p)
    {
        if (!node_index_.emplace(tag, static_cast<int>(mesh_.points.size())).second)
            in_.fail("node " + std::to_string(tag) + " is defined twice");
        if (mesh_.points.size() >= 0x7ffffffe)
            in_.fail("too many nodes");
        mesh_.points.push_back(p);
    }

    Vec3 point()
    {
        Vec3 p;
        for (int k = 0; k < 3; ++k)
            p[k] = real("coordinate");
        return p;
    }

    void read_nodes_v2()
    {
        const std::int64_t n = count("node count");
        for (std::int64_t k = 0; k < n; ++k) {
            const std::int64_t tag = integer("node tag");
            add_node(tag, point());
        }
        expect("$EndNodes");
    }

    /// The header of a 4.1 $Nodes or $Elements section: the block count (the total and the tag range skipped).
    std::int64_t section_header_v4()
    {
        if (binary_)
            in_.skip_line_end();
        const std::int64_t blocks = size("entity block count");
        for (int k = 0; k < 3; ++k)
            size("count or tag range");
        return blocks;
    }

    void read_nodes_v4()
    {
        const std::int64_t blocks = section_header_v4();
        for (std::int64_t b = 0; b < blocks; ++b) {
            const std::int64_t dim = integer("entity dimension");
            integer("entity tag");
            const std::int64_t parametric = integer("parametric flag");
            const std::int64_t n = size("node count of a block");
            std::vector<std::int64_t> tags;
            for (std::int64_t k = 0; k < n; ++k)
                tags.push_back(size("node tag"));
            for (std::int64_t tag : tags) {
                add_node(tag, point());
                for (std::int64_t u = 0; parametric != 0 && u < dim; ++u)
                    real("parametric coordinate");
            }
        }
        expect("$EndNodes");
    }

    /// The element of a type with its node tags: a face of its corners, nothing for a point or line.
    void add_element(std::int64_t type, const std::vector<std::int64_t>& nodes)
    {
        const GmshType t = gmsh_type(type);
        if (t.dim == 3)
            in_.fail(std::string("volume elements are not read (Gmsh type ") + std::to_string(type) + ", " + t.name +
                     "): quadmesh reads surface meshes; save the surface (gmsh -2)");
        if (t.corners == 0)
            return;
        std::vector<int> face;
        for (int c = 0; c < t.corners; ++c) {
            const auto it = node_index_.find(nodes[c]);
            if (it == node_index_.end())
                in_.fail("an element refers to node " + std::to_string(nodes[c]) + ", which is not defined");
            face.push_back(it->second);
        }
        mesh_.faces.push_back(std::move(face));
    }

    /// The node tags of one element (ints in 2.2, size_t in 4.1), added as a face if it is one.
    void read_element(std::int64_t type, const GmshType& t, bool sizes)
    {
        nodes_.clear();
        for (int k = 0; k < t.nodes; ++k)
            nodes_.push_back(sizes ? size("node tag") : integer("node tag"));
        add_element(type, nodes_);
    }

    GmshType known_type(std::int64_t type)
    {
        const GmshType t = gmsh_type(type);
        if (t.nodes == 0)
            in_.fail("unknown Gmsh element type " + std::to_string(type));
        return t;
    }

    void read_elements_v2()
    {
        const std::int64_t n = count("element count");
        for (std::int64_t done = 0; done < n;) {
            // Binary: a header (type, how many follow, tag count) then the elements; ascii: one per line.
            std::int64_t type = 0, follow = 1, tags = 0;
            if (binary_) {
                type = integer("element type");
                follow = integer("element count");
                tags = integer("tag count");
                if (follow < 1 || follow > n - done)
                    in_.fail("binary element block of " + std::to_string(follow) + " elements overruns the count");
            }
            for (std::int64_t e = 0; e < follow; ++e, ++done) {
                integer("element tag");
                if (!binary_) {
                    type = integer("element type");
                    tags = integer("tag count");
                }
                const GmshType t = known_type(type);
                if (tags < 0)
                    in_.fail("negative tag count");
                for (std::int64_t k = 0; k < tags; ++k)
                    integer("element tag");
                read_element(type, t, false);
            }
        }
        expect("$EndElements");
    }

    void read_elements_v4()
    {
        const std::int64_t blocks = section_header_v4();
        for (std::int64_t b = 0; b < blocks; ++b) {
            integer("entity dimension");
            integer("entity tag");
            const std::int64_t type = integer("element type");
            const GmshType t = known_type(type);
            const std::int64_t n = size("element count of a block");
            for (std::int64_t e = 0; e < n; ++e) {
                size("element tag");
                read_element(type, t, true);
            }
        }
        expect("$EndElements");
    }

    DataCursor in_;
    PolygonMesh mesh_;
    std::unordered_map<std::int64_t, int> node_index_;
    std::vector<std::int64_t> nodes_; ///< the node tags of the element being read
    int version_ = 0;
    std::int64_t size_bytes_ = 8;
    bool binary_ = false, big_endian_ = false;
};

} // namespace

PolygonMesh read_msh(std::string_view bytes, const std::string& path) { return MshReader(bytes, path).run(); }

} // namespace remesh::io::detail
