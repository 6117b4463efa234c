// Finite elements of a polygon mesh: a polygon of five or more vertices split by diagonals into the triangles and quads whose worst element is best (dynamic programming over sub-chains).
#include "io/fem_elements.h"

#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>

namespace remesh::io::detail {
namespace {

/// The split's table has n^2 entries and costs n^4: larger polygons (never made by the remesher) are fanned.
constexpr std::size_t kMaxSplitVertices = 64;

/// The best split of the sub-chain i..j of a polygon (closed by the diagonal j-i): its smallest element
/// quality and, on a tie, its fewest elements; k and l say where the element on the diagonal has its corners.
struct Chain {
    double quality = kInf;
    int elements = 0;
    int k = -1, l = -1; ///< the element on j-i is (i, k, j) if l < 0, else the quad (i, k, l, j)

    /// Better quality, or as good (to rounding) with fewer elements: a quad rather than two triangles.
    bool better_than(const Chain& o) const
    {
        constexpr double kTie = 1e-9;
        return quality > o.quality + kTie || (quality >= o.quality - kTie && elements < o.elements);
    }
};

/// Dynamic programming over the sub-chains of one polygon: O(n^4) for n vertices, which is small for faces.
class PolygonSplitter {
public:
    PolygonSplitter(const std::vector<Vec3>& points, const std::vector<int>& polygon)
        : points_(points), polygon_(polygon), n_(static_cast<int>(polygon.size())),
          normal_(doubled_vector_area(points, polygon)), table_(static_cast<std::size_t>(n_ * n_))
    {
        for (int span = 2; span < n_; ++span)
            for (int i = 0; i + span < n_; ++i)
                at(i, i + span) = best(i, i + span);
    }

    void emit(Elements& out, int face) const { emit(out, face, 0, n_ - 1); }

private:
    Chain& at(int i, int j) { return table_[static_cast<std::size_t>(i * n_ + j)]; }
    const Chain& at(int i, int j) const { return table_[static_cast<std::size_t>(i * n_ + j)]; }

    double quality(std::initializer_list<int> corners) const
    {
        std::vector<int> element;
        for (int c : corners)
            element.push_back(polygon_[c]);
        return element_quality(points_, element, normal_);
    }

    /// Combines the sub-chains and the element on the diagonal into one candidate.
    Chain candidate(std::initializer_list<int> corners, int k, int l) const
    {
        Chain c;
        c.k = k;
        c.l = l;
        c.quality = quality(corners);
        c.elements = 1;
        const int* v = corners.begin();
        for (std::size_t s = 0; s + 1 < corners.size(); ++s) {
            if (v[s + 1] - v[s] < 2)
                continue; // a side of the polygon
            const Chain& sub = at(v[s], v[s + 1]);
            c.quality = std::min(c.quality, sub.quality);
            c.elements += sub.elements;
        }
        return c;
    }

    Chain best(int i, int j) const
    {
        Chain result;
        result.quality = -kInf;
        for (int k = i + 1; k < j; ++k) {
            const Chain t = candidate({i, k, j}, k, -1);
            if (t.better_than(result))
                result = t;
            for (int l = k + 1; l < j; ++l) {
                const Chain q = candidate({i, k, l, j}, k, l);
                if (q.better_than(result))
                    result = q;
            }
        }
        return result;
    }

    void emit(Elements& out, int face, int i, int j) const
    {
        if (j - i < 2)
            return;
        const Chain& c = at(i, j);
        if (c.l < 0) {
            out.triangles.push_back({polygon_[i], polygon_[c.k], polygon_[j]});
            out.triangle_face.push_back(face);
            emit(out, face, i, c.k);
            emit(out, face, c.k, j);
            return;
        }
        out.quads.push_back({polygon_[i], polygon_[c.k], polygon_[c.l], polygon_[j]});
        out.quad_face.push_back(face);
        emit(out, face, i, c.k);
        emit(out, face, c.k, c.l);
        emit(out, face, c.l, j);
    }

    const std::vector<Vec3>& points_;
    const std::vector<int>& polygon_;
    int n_;
    Vec3 normal_;
    std::vector<Chain> table_;
};

/// A quad kept as it is with fem: every corner between 5 and 175 degrees, so not a triangle with a (nearly)
/// straight corner, where a solver finds no normal, nor a bow tie.
bool valid_quad(const std::vector<Vec3>& points, const std::vector<int>& quad)
{
    constexpr double kMinQuality = 5.0 / 90.0; // element_quality of a corner 5 degrees from degenerate
    return element_quality(points, quad, doubled_vector_area(points, quad)) >= kMinQuality;
}

void fan(Elements& out, const std::vector<int>& face, int f)
{
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
        out.triangles.push_back({face[0], face[k], face[k + 1]});
        out.triangle_face.push_back(f);
    }
}

} // namespace

double element_quality(const std::vector<Vec3>& points, const std::vector<int>& element, const Vec3& normal)
{
    const std::size_t n = element.size();
    double quality = kInf;
    for (std::size_t c = 0; c < n; ++c) {
        const Vec3& p = points[element[c]];
        const Vec3 a = points[element[(c + n - 1) % n]] - p;
        const Vec3 b = points[element[(c + 1) % n]] - p;
        const Vec3 cross = b.cross(a); // along the normal at a convex corner of a counter-clockwise element
        if (!(cross.dot(normal) > 0))
            return -1;
        const double angle = std::atan2(cross.norm(), a.dot(b));
        quality = std::min({quality, angle / (kPi / 2), (kPi - angle) / (kPi / 2)});
    }
    return quality;
}

Elements split_faces(const PolygonMesh& mesh, bool fem)
{
    Elements out;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const auto& face = mesh.faces[f];
        const int index = static_cast<int>(f);
        if (face.size() == 4 && (!fem || valid_quad(mesh.points, face))) {
            out.quads.push_back(face);
            out.quad_face.push_back(index);
            continue;
        }
        out.split_polygons += face.size() > 4;
        if (fem && face.size() >= 4 && face.size() <= kMaxSplitVertices)
            PolygonSplitter(mesh.points, face).emit(out, index);
        else
            fan(out, face, index);
    }
    return out;
}

} // namespace remesh::io::detail
