// Abaqus / CalculiX input reader (.inp): *NODE and surface *ELEMENT types (S3, S4, S4R, M3D3, M3D4, CPS3, CPS4 and their kin; corners of second-order ones) as faces, *ELSET REGION_k as face regions; volume elements refused, other keywords skipped.
#include "io/readers.h"
#include "io/text_scanner.h"

#include <algorithm>
#include <cctype>
#include <unordered_map>

namespace remesh::io::detail {
namespace {

/// A surface element type: its node count and the corners that make the face (0 corners: a line element, skipped).
struct InpType {
    int nodes = 0, corners = 0;
};

/// The element type's layout; nodes = 0 if the type is not a surface or line element.
InpType inp_type(const std::string& type)
{
    static const std::unordered_map<std::string, InpType> kTypes = {
        {"S3", {3, 3}},   {"S3R", {3, 3}},   {"STRI3", {3, 3}}, {"M3D3", {3, 3}},  {"CPS3", {3, 3}},
        {"CPE3", {3, 3}}, {"CAX3", {3, 3}},  {"S4", {4, 4}},    {"S4R", {4, 4}},   {"S4R5", {4, 4}},
        {"M3D4", {4, 4}}, {"M3D4R", {4, 4}}, {"CPS4", {4, 4}},  {"CPS4R", {4, 4}}, {"CPE4", {4, 4}},
        {"CPE4R", {4, 4}}, {"CAX4", {4, 4}}, {"CAX4R", {4, 4}}, {"S6", {6, 3}},    {"STRI65", {6, 3}},
        {"M3D6", {6, 3}}, {"CPS6", {6, 3}},  {"CPE6", {6, 3}},  {"S8", {8, 4}},    {"S8R", {8, 4}},
        {"M3D8", {8, 4}}, {"M3D8R", {8, 4}}, {"CPS8", {8, 4}},  {"CPS8R", {8, 4}}, {"CPE8", {8, 4}},
        {"CPE8R", {8, 4}}, {"S9R5", {9, 4}}, {"M3D9", {9, 4}},  {"B31", {2, 0}},   {"B32", {3, 0}},
        {"T3D2", {2, 0}}, {"T3D3", {3, 0}},  {"B21", {2, 0}},   {"T2D2", {2, 0}},
    };
    const auto it = kTypes.find(type);
    return it == kTypes.end() ? InpType{} : it->second;
}

std::string_view trimmed(std::string_view s)
{
    while (!s.empty() && is_space(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && is_space(s.back()))
        s.remove_suffix(1);
    return s;
}

std::string upper(std::string_view s)
{
    std::string u(s);
    std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return u;
}

/// The comma-separated fields of a line, trimmed; a trailing comma adds no field.
std::vector<std::string_view> fields(std::string_view line)
{
    std::vector<std::string_view> out;
    while (true) {
        const std::size_t comma = line.find(',');
        out.push_back(trimmed(line.substr(0, comma)));
        if (comma == std::string_view::npos)
            break;
        line.remove_prefix(comma + 1);
    }
    if (out.size() > 1 && out.back().empty())
        out.pop_back();
    return out;
}

/// The value of PARAMETER=value among a keyword line's fields (upper case), empty if absent.
std::string parameter(const std::vector<std::string_view>& f, std::string_view name)
{
    for (std::size_t k = 1; k < f.size(); ++k) {
        const std::size_t eq = f[k].find('=');
        if (upper(trimmed(f[k].substr(0, eq))) == name)
            return eq == std::string_view::npos ? std::string(name) : upper(trimmed(f[k].substr(eq + 1)));
    }
    return {};
}

class InpReader {
public:
    InpReader(std::string_view bytes, const std::string& path) : scan_(bytes, path) {}

    PolygonMesh run()
    {
        while (scan_.next_line()) {
            const std::string_view line = trimmed(scan_.line());
            if (line.empty() || line.substr(0, 2) == "**")
                continue;
            if (line.front() == '*')
                read_keyword(line);
            else if (mode_ == Mode::Node)
                read_node(line);
            else if (mode_ == Mode::Element)
                read_element_line(line);
            else if (mode_ == Mode::RegionSet)
                read_region_line(line);
        }
        if (!pending_.empty())
            scan_.fail("truncated element: " + std::to_string(pending_.size() - 1) + " of its " +
                       std::to_string(type_.nodes) + " nodes");
        resolve_elements();
        resolve_regions();
        return std::move(mesh_);
    }

private:
    enum class Mode { Skip, Node, Element, RegionSet };

    /// An element as read: the line it starts on, and the node ids of its corners.
    struct Element {
        int line;
        std::vector<std::int64_t> corners;
    };

    void read_keyword(std::string_view line)
    {
        if (!pending_.empty())
            scan_.fail("a keyword line inside an element whose node list is incomplete");
        const std::vector<std::string_view> f = fields(line.substr(1));
        const std::string keyword = upper(f[0]);
        mode_ = Mode::Skip;
        if (keyword == "INCLUDE" || ((keyword == "NODE" || keyword == "ELEMENT") && !parameter(f, "INPUT").empty()))
            scan_.fail("*" + keyword + " reads another file, which is not followed: read that file itself");
        if (keyword == "NODE")
            mode_ = Mode::Node;
        if (keyword == "ELEMENT")
            start_elements(parameter(f, "TYPE"));
        if (keyword == "ELSET")
            start_set(parameter(f, "ELSET"), !parameter(f, "GENERATE").empty());
    }

    void start_elements(const std::string& type)
    {
        if (type.empty())
            scan_.fail("*ELEMENT without TYPE=");
        if (type.substr(0, 3) == "C3D")
            scan_.fail("volume elements are not read (TYPE=" + type +
                       "): quadmesh reads surface meshes; export the surface (e.g. S3 or S4 elements)");
        type_ = inp_type(type);
        if (type_.nodes == 0)
            scan_.fail("element type " + detail::quoted(type) +
                       " is not read (surface elements: S3 S4 S4R M3D3 M3D4 CPS3 CPS4 and their second-order kin)");
        mode_ = Mode::Element;
    }

    void start_set(const std::string& name, bool generate)
    {
        constexpr std::string_view kPrefix = "REGION_";
        std::int64_t label = 0;
        if (name.substr(0, kPrefix.size()) != kPrefix || !parse_integer(name.substr(kPrefix.size()), label) ||
            label < 0 || label > 0x7fffffff)
            return; // only the sets of regions become labels
        region_ = static_cast<int>(label);
        generate_ = generate;
        mode_ = Mode::RegionSet;
    }

    std::int64_t integer(std::string_view field, const char* what)
    {
        std::int64_t v = 0;
        if (!parse_integer(field, v))
            scan_.fail(std::string("malformed ") + what + " " + detail::quoted(field));
        return v;
    }

    void read_node(std::string_view line)
    {
        const std::vector<std::string_view> f = fields(line);
        const std::int64_t id = integer(f[0], "node id");
        Vec3 p = Vec3::Zero();
        for (std::size_t k = 1; k < f.size() && k <= 3; ++k)
            if (!parse_double(f[k], p[static_cast<int>(k - 1)]))
                scan_.fail("malformed coordinate " + detail::quoted(f[k]));
        if (mesh_.points.size() >= 0x7ffffffe)
            scan_.fail("too many nodes");
        if (!node_index_.emplace(id, static_cast<int>(mesh_.points.size())).second)
            scan_.fail("node " + std::to_string(id) + " is defined twice");
        mesh_.points.push_back(p);
    }

    /// An element's id and nodes, possibly continued on the next lines.
    void read_element_line(std::string_view line)
    {
        if (pending_.empty())
            pending_line_ = scan_.line_number();
        for (std::string_view field : fields(line))
            pending_.push_back(integer(field, pending_.empty() ? "element id" : "node id"));
        const auto needed = static_cast<std::size_t>(type_.nodes) + 1;
        if (pending_.size() > needed)
            scan_.fail("an element of " + std::to_string(pending_.size() - 1) + " nodes where its type has " +
                       std::to_string(type_.nodes));
        if (pending_.size() < needed)
            return;
        if (type_.corners > 0) {
            if (!element_index_.emplace(pending_[0], static_cast<int>(elements_.size())).second)
                scan_.fail("element " + std::to_string(pending_[0]) + " is defined twice");
            elements_.push_back({pending_line_, {pending_.begin() + 1, pending_.begin() + 1 + type_.corners}});
        }
        pending_.clear();
    }

    void read_region_line(std::string_view line)
    {
        const std::vector<std::string_view> f = fields(line);
        if (!generate_) {
            for (std::string_view field : f) {
                const std::int64_t id = integer(field, "element id");
                region_members_.push_back({scan_.line_number(), id, id, 1, region_});
            }
            return;
        }
        if (f.size() < 2 || f.size() > 3)
            scan_.fail("GENERATE takes first, last[, step]");
        const std::int64_t first = integer(f[0], "element id"), last = integer(f[1], "element id");
        const std::int64_t step = f.size() == 3 ? integer(f[2], "step") : 1;
        if (step < 1 || last < first)
            scan_.fail("GENERATE range " + std::to_string(first) + " to " + std::to_string(last) + " by " +
                       std::to_string(step) + " is malformed");
        region_members_.push_back({scan_.line_number(), first, last, step, region_});
    }

    [[noreturn]] void fail_at(int line, const std::string& message) const
    {
        throw IoError(scan_.path() + ":" + std::to_string(line) + ": " + message);
    }

    void resolve_elements()
    {
        for (const Element& e : elements_) {
            std::vector<int> face;
            for (std::int64_t id : e.corners) {
                const auto it = node_index_.find(id);
                if (it == node_index_.end())
                    fail_at(e.line, "the element refers to node " + std::to_string(id) + ", which is not defined");
                face.push_back(it->second);
            }
            mesh_.faces.push_back(std::move(face));
        }
    }

    /// Labels from the REGION_k sets, kept only when every face has one.
    void resolve_regions()
    {
        if (region_members_.empty())
            return;
        std::vector<int> labels(mesh_.faces.size(), -1);
        // A range stops at its first undefined element, so a huge GENERATE range costs no more than the elements.
        for (const Member& m : region_members_)
            for (std::int64_t id = m.first; id <= m.last && id >= m.first; id += m.step) {
                const auto it = element_index_.find(id);
                if (it == element_index_.end())
                    fail_at(m.line, "the set REGION_" + std::to_string(m.region) + " lists element " +
                                        std::to_string(id) + ", which is not defined");
                if (labels[it->second] < 0)
                    labels[it->second] = m.region;
                if (m.last - id < m.step)
                    break;
            }
        if (std::find(labels.begin(), labels.end(), -1) == labels.end())
            mesh_.face_region = std::move(labels);
    }

    /// The elements first, first + step, ... up to last of a REGION_k set.
    struct Member {
        int line;
        std::int64_t first, last, step;
        int region;
    };

    LineScanner scan_;
    PolygonMesh mesh_;
    Mode mode_ = Mode::Skip;
    InpType type_;
    std::vector<std::int64_t> pending_;
    int pending_line_ = 0;
    std::vector<Element> elements_;
    std::unordered_map<std::int64_t, int> node_index_, element_index_;
    int region_ = 0;
    bool generate_ = false;
    std::vector<Member> region_members_;
};

} // namespace

PolygonMesh read_inp(std::string_view bytes, const std::string& path) { return InpReader(bytes, path).run(); }

} // namespace remesh::io::detail
