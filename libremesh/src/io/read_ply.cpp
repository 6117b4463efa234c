// PLY reader (ascii, binary little and big endian): vertex x y z (nx ny nz), face index lists, edges as feature edges.
#include "io/ply_format.h"
#include "io/readers.h"
#include "io/text_scanner.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <memory>

namespace remesh::io::detail {
namespace {

/// Reads the scalars of the PLY body one at a time (exact for every PLY type: all integers fit a double).
class PlyValues {
public:
    virtual ~PlyValues() = default;
    virtual double value(PlyType type) = 0;
    virtual std::size_t remaining_bytes() const = 0;
    [[noreturn]] virtual void fail(const std::string& message) const = 0;
};

class AsciiValues final : public PlyValues {
public:
    AsciiValues(std::string_view body, int first_line, std::string path)
        : body_(body), line_(first_line), path_(std::move(path))
    {
    }

    double value(PlyType type) override
    {
        while (pos_ < body_.size() && (is_space(body_[pos_]) || body_[pos_] == '\n'))
            line_ += body_[pos_++] == '\n';
        const std::size_t begin = pos_;
        while (pos_ < body_.size() && !is_space(body_[pos_]) && body_[pos_] != '\n')
            ++pos_;
        const std::string_view token = body_.substr(begin, pos_ - begin);
        if (token.empty())
            fail("truncated file: expected more values");
        double v = 0;
        std::int64_t i = 0;
        if (ply_is_integer(type) ? !parse_integer(token, i) : !parse_double(token, v))
            fail("malformed number " + quoted(token));
        return ply_is_integer(type) ? static_cast<double>(i) : v;
    }
    std::size_t remaining_bytes() const override { return body_.size() - pos_; }
    [[noreturn]] void fail(const std::string& message) const override
    {
        throw IoError(path_ + ":" + std::to_string(line_) + ": " + message);
    }

private:
    std::string_view body_;
    std::size_t pos_ = 0;
    int line_;
    std::string path_;
};

class BinaryValues final : public PlyValues {
public:
    BinaryValues(std::string_view bytes, std::size_t offset, bool big_endian, std::string path)
        : bytes_(bytes), pos_(offset), swap_(big_endian != (std::endian::native == std::endian::big)),
          path_(std::move(path))
    {
    }

    double value(PlyType type) override
    {
        const int n = ply_size(type);
        if (bytes_.size() - pos_ < static_cast<std::size_t>(n))
            fail("truncated file: the data ends before all elements were read");
        unsigned char raw[8];
        std::memcpy(raw, bytes_.data() + pos_, n);
        if (swap_)
            std::reverse(raw, raw + n);
        pos_ += n;
        return decode(type, raw);
    }
    std::size_t remaining_bytes() const override { return bytes_.size() - pos_; }
    [[noreturn]] void fail(const std::string& message) const override
    {
        throw IoError(path_ + ": byte " + std::to_string(pos_) + ": " + message);
    }

private:
    template <class T>
    static double as(const unsigned char* raw)
    {
        T v;
        std::memcpy(&v, raw, sizeof v);
        return static_cast<double>(v);
    }
    static double decode(PlyType type, const unsigned char* raw)
    {
        switch (type) {
        case PlyType::Int8: return as<std::int8_t>(raw);
        case PlyType::UInt8: return as<std::uint8_t>(raw);
        case PlyType::Int16: return as<std::int16_t>(raw);
        case PlyType::UInt16: return as<std::uint16_t>(raw);
        case PlyType::Int32: return as<std::int32_t>(raw);
        case PlyType::UInt32: return as<std::uint32_t>(raw);
        case PlyType::Float32: return as<float>(raw);
        case PlyType::Float64: return as<double>(raw);
        }
        return 0;
    }

    std::string_view bytes_;
    std::size_t pos_;
    bool swap_;
    std::string path_;
};

class PlyReader {
public:
    PlyReader(std::string_view bytes, const std::string& path) : bytes_(bytes), scan_(bytes, path) {}

    PolygonMesh run()
    {
        read_header();
        values_ = make_values();
        for (const PlyElement& element : elements_)
            read_element(element);
        check_indices();
        return std::move(mesh_);
    }

private:
    // ---- header ----

    void read_header()
    {
        if (!scan_.next_line() || scan_.line().substr(0, 3) != "ply")
            scan_.fail("not a PLY file (no 'ply' magic)");
        bool have_format = false;
        while (true) {
            if (!scan_.next_line())
                scan_.fail("truncated header: no 'end_header'");
            std::string_view rest = scan_.line();
            const std::string_view keyword = next_token(rest);
            if (keyword == "end_header")
                break;
            if (keyword == "format")
                have_format = read_format(rest);
            else if (keyword == "element")
                read_element_line(rest);
            else if (keyword == "property")
                read_property_line(rest);
            else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty())
                scan_.fail("unknown header line " + quoted(keyword));
        }
        if (!have_format)
            scan_.fail("no 'format' line in the header");
    }

    bool read_format(std::string_view rest)
    {
        const std::string_view name = next_token(rest);
        if (name == "ascii")
            encoding_ = PlyEncoding::Ascii;
        else if (name == "binary_little_endian")
            encoding_ = PlyEncoding::BinaryLittleEndian;
        else if (name == "binary_big_endian")
            encoding_ = PlyEncoding::BinaryBigEndian;
        else
            scan_.fail("unknown PLY format " + quoted(name));
        return true;
    }

    void read_element_line(std::string_view rest)
    {
        PlyElement element;
        element.name = std::string(next_token(rest));
        const std::string_view count = next_token(rest);
        // No element can hold more items than the file has bytes (even an element without properties).
        if (!parse_integer(count, element.count) || element.count < 0 ||
            element.count > static_cast<std::int64_t>(bytes_.size()))
            scan_.fail("malformed element count " + quoted(count));
        elements_.push_back(std::move(element));
    }

    PlyType type_named(std::string_view name) const
    {
        const auto type = ply_type(name);
        if (!type)
            scan_.fail("unknown property type " + quoted(name));
        return *type;
    }

    void read_property_line(std::string_view rest)
    {
        if (elements_.empty())
            scan_.fail("property before any element");
        PlyProperty property;
        std::string_view type = next_token(rest);
        if (type == "list") {
            property.is_list = true;
            property.count_type = type_named(next_token(rest));
            type = next_token(rest);
        }
        property.type = type_named(type);
        property.name = std::string(next_token(rest));
        if (property.name.empty())
            scan_.fail("property without a name");
        elements_.back().properties.push_back(std::move(property));
    }

    std::unique_ptr<PlyValues> make_values() const
    {
        const std::size_t body = scan_.offset() > bytes_.size() ? bytes_.size() : scan_.offset();
        if (encoding_ == PlyEncoding::Ascii)
            return std::make_unique<AsciiValues>(bytes_.substr(body), scan_.line_number() + 1, scan_.path());
        return std::make_unique<BinaryValues>(bytes_, body, encoding_ == PlyEncoding::BinaryBigEndian,
                                              scan_.path());
    }

    // ---- body ----

    /// Where each property of an element goes: a coordinate slot 0..5 (x y z nx ny nz), the face list, an
    /// edge end 0..1, or nowhere (skipped).
    struct Slot {
        int coordinate = -1;
        bool face_list = false;
        int edge_end = -1;
    };

    std::vector<Slot> slots_of(const PlyElement& element) const
    {
        static constexpr std::string_view kCoordinates[] = {"x", "y", "z", "nx", "ny", "nz"};
        std::vector<Slot> slots(element.properties.size());
        for (std::size_t k = 0; k < slots.size(); ++k) {
            const PlyProperty& p = element.properties[k];
            if (element.name == "vertex" && !p.is_list)
                for (int c = 0; c < 6; ++c)
                    if (p.name == kCoordinates[c])
                        slots[k].coordinate = c;
            if (element.name == "face" && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index"))
                slots[k].face_list = true;
            if (element.name == "edge" && !p.is_list)
                slots[k].edge_end = p.name == "vertex1" ? 0 : p.name == "vertex2" ? 1 : -1;
        }
        return slots;
    }

    void require_vertex_coordinates(const std::vector<Slot>& slots, bool& normals) const
    {
        bool found[6] = {};
        for (const Slot& s : slots)
            if (s.coordinate >= 0)
                found[s.coordinate] = true;
        if (!found[0] || !found[1] || !found[2])
            scan_.fail("the vertex element lacks an x, y or z property");
        normals = found[3] && found[4] && found[5];
    }

    /// A list's length, bounded by what the rest of the file can hold.
    std::int64_t list_length(const PlyProperty& p)
    {
        const double n = values_->value(p.count_type);
        const double most = static_cast<double>(values_->remaining_bytes()) /
                            (encoding_ == PlyEncoding::Ascii ? 2.0 : ply_size(p.type));
        if (!(n >= 0) || n > most + 1 || n != std::floor(n))
            values_->fail("list length " + std::to_string(n) + " is negative or exceeds the file");
        return static_cast<std::int64_t>(n);
    }

    /// An index read as a double, checked to be a non-negative integer that fits an int.
    int index_value(double v) const
    {
        if (!(v >= 0) || v > 2147483646.0 || v != std::floor(v))
            values_->fail("vertex index " + std::to_string(v) + " is not a valid index");
        return static_cast<int>(v);
    }

    void read_element(const PlyElement& element)
    {
        const std::vector<Slot> slots = slots_of(element);
        bool normals = false;
        if (element.name == "vertex")
            require_vertex_coordinates(slots, normals);
        for (std::int64_t i = 0; i < element.count; ++i) {
            if (values_->remaining_bytes() == 0 && !element.properties.empty())
                values_->fail("truncated file: element '" + element.name + "' " + std::to_string(i + 1) + " of " +
                              std::to_string(element.count) + " is missing");
            read_item(element, slots, normals);
        }
    }

    void read_item(const PlyElement& element, const std::vector<Slot>& slots, bool normals)
    {
        double coordinates[6] = {};
        std::array<int, 2> edge = {0, 0};
        for (std::size_t k = 0; k < slots.size(); ++k) {
            const PlyProperty& p = element.properties[k];
            if (p.is_list) {
                const std::int64_t n = list_length(p);
                std::vector<int> face;
                for (std::int64_t j = 0; j < n; ++j) {
                    const double v = values_->value(p.type);
                    if (slots[k].face_list)
                        face.push_back(index_value(v));
                }
                if (slots[k].face_list)
                    mesh_.faces.push_back(std::move(face));
                continue;
            }
            const double v = values_->value(p.type);
            if (slots[k].coordinate >= 0)
                coordinates[slots[k].coordinate] = v;
            if (slots[k].edge_end >= 0)
                edge[slots[k].edge_end] = index_value(v);
        }
        if (element.name == "vertex") {
            mesh_.points.emplace_back(coordinates[0], coordinates[1], coordinates[2]);
            if (normals)
                mesh_.normals.emplace_back(coordinates[3], coordinates[4], coordinates[5]);
        } else if (element.name == "edge") {
            mesh_.feature_edges.push_back(edge);
        }
    }

    void check_indices() const
    {
        const auto n = static_cast<int>(mesh_.points.size());
        for (std::size_t f = 0; f < mesh_.faces.size(); ++f)
            for (int v : mesh_.faces[f])
                if (v >= n)
                    throw IoError(scan_.path() + ": face " + std::to_string(f) + " refers to vertex " +
                                  std::to_string(v) + ", out of range (" + std::to_string(n) + " vertices)");
        for (std::size_t e = 0; e < mesh_.feature_edges.size(); ++e)
            for (int v : mesh_.feature_edges[e])
                if (v >= n)
                    throw IoError(scan_.path() + ": edge " + std::to_string(e) + " refers to vertex " +
                                  std::to_string(v) + ", out of range (" + std::to_string(n) + " vertices)");
    }

    std::string_view bytes_;
    LineScanner scan_;
    PlyEncoding encoding_ = PlyEncoding::Ascii;
    std::vector<PlyElement> elements_;
    std::unique_ptr<PlyValues> values_;
    PolygonMesh mesh_;
};

} // namespace

PolygonMesh read_ply(std::string_view bytes, const std::string& path) { return PlyReader(bytes, path).run(); }

} // namespace remesh::io::detail
