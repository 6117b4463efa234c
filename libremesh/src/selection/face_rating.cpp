// Rating of one face of the selection's arrangement: concave faces split by diagonals, then E(f) of each part (paper Section 6).
#include "face_rating.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace remesh::selection_detail {

namespace {

constexpr int kLookaheadValence = 16; // faces up to this size try every diagonal; larger ones take the most balanced


bool segments_touch(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1)
{
    const Vec2 r = a1 - a0, s = b1 - b0, d = b0 - a0;
    const double den = cross2(r, s);
    const double tol = 1e-12 * (r.norm() + s.norm()) * (r.norm() + s.norm());
    if (std::abs(den) <= tol) { // parallel: touching only if collinear and overlapping
        if (std::abs(cross2(d, r)) > tol)
            return false;
        const double rr = r.squaredNorm();
        const double t0 = d.dot(r) / rr, t1 = (b1 - a0).dot(r) / rr;
        return std::max(t0, t1) >= 0.0 && std::min(t0, t1) <= 1.0;
    }
    const double t = cross2(d, s) / den, u = cross2(d, r) / den;
    return t >= -1e-12 && t <= 1 + 1e-12 && u >= -1e-12 && u <= 1 + 1e-12;
}

class FaceSplitter {
public:
    FaceSplitter(std::span<const int> ids, std::span<const Vec2> points, const SelectionOptions& options,
                 std::vector<std::vector<int>>* parts)
        : ids_(ids), points_(points), options_(options), parts_(parts)
    {
    }

    /// Energy of the polygon given by local indices into ids_ / points_.
    double rate(const std::vector<int>& poly)
    {
        const std::vector<Vec2> pts = positions(poly);
        const std::vector<double> angles = interior_angles(pts);
        const int n = static_cast<int>(poly.size());
        int r = 0;
        for (int i = 1; i < n; ++i)
            if (angles[i] > angles[r])
                r = i;
        // A corner near pi of a larger face may be a T-joint; a quad has none, and one with a reflex corner is
        // not convex (its scaled Jacobian is negative there), so it is split like any concave face.
        const double reflex = n == 4 ? kPi : kPi + options_.energy.t_joint_tolerance;
        if (n > 3 && signed_area(pts) > 0.0 && angles[r] > reflex) {
            std::vector<int> a, b;
            if (best_split(poly, pts, angles, r, a, b))
                return rate(a) + rate(b);
        }
        if (parts_)
            parts_->push_back(global(poly));
        return element_energy(std::span<const Vec2>(pts), options_.energy).energy;
    }

private:
    std::vector<Vec2> positions(const std::vector<int>& poly) const
    {
        std::vector<Vec2> pts;
        pts.reserve(poly.size());
        for (int i : poly)
            pts.push_back(points_[i]);
        return pts;
    }

    std::vector<int> global(const std::vector<int>& poly) const
    {
        std::vector<int> out;
        out.reserve(poly.size());
        for (int i : poly)
            out.push_back(ids_[i]);
        return out;
    }

    /// Whether the diagonal from corner r to corner j runs inside the polygon.
    bool valid_diagonal(const std::vector<Vec2>& pts, const std::vector<double>& angles, int r, int j) const
    {
        const int n = static_cast<int>(pts.size());
        const Vec2 d = pts[j] - pts[r];
        const Vec2 next = pts[(r + 1) % n] - pts[r];
        double a = std::atan2(cross2(next, d), next.dot(d));
        if (a < 0.0)
            a += 2 * kPi;
        if (!(a > 1e-9 && a < angles[r] - 1e-9))
            return false;
        for (int k = 0; k < n; ++k) {
            const int k1 = (k + 1) % n;
            if (k == r || k1 == r || k == j || k1 == j)
                continue;
            if (segments_touch(pts[r], pts[j], pts[k], pts[k1]))
                return false;
        }
        return true;
    }

    bool best_split(const std::vector<int>& poly, const std::vector<Vec2>& pts, const std::vector<double>& angles, int r,
                    std::vector<int>& best_a, std::vector<int>& best_b) const
    {
        const int n = static_cast<int>(poly.size());
        double best = kInf;
        const Vec2 next = pts[(r + 1) % n] - pts[r];
        for (int step = 2; step <= n - 2; ++step) {
            const int j = (r + step) % n;
            if (!valid_diagonal(pts, angles, r, j))
                continue;
            std::vector<int> a, b;
            for (int k = r;; k = (k + 1) % n) {
                a.push_back(poly[k]);
                if (k == j)
                    break;
            }
            for (int k = j;; k = (k + 1) % n) {
                b.push_back(poly[k]);
                if (k == r)
                    break;
            }
            // A true diagonal of a simple counter-clockwise polygon leaves two counter-clockwise parts; one
            // that spans a pocket outside the polygon (possible where the chords of curved sides cut corners)
            // leaves a clockwise part and is no split.
            const std::vector<Vec2> pa = positions(a), pb = positions(b);
            if (!(signed_area(pa) > 0.0) || !(signed_area(pb) > 0.0))
                continue;
            double score = 0.0;
            if (n <= kLookaheadValence) {
                score = element_energy(std::span<const Vec2>(pa), options_.energy).energy +
                        element_energy(std::span<const Vec2>(pb), options_.energy).energy;
            } else { // the diagonal closest to the bisector of the reflex corner
                const Vec2 d = pts[j] - pts[r];
                double a_angle = std::atan2(cross2(next, d), next.dot(d));
                if (a_angle < 0.0)
                    a_angle += 2 * kPi;
                score = std::abs(a_angle - 0.5 * angles[r]);
            }
            if (score < best || best_a.empty()) {
                best = score;
                best_a = std::move(a);
                best_b = std::move(b);
            }
        }
        return !best_a.empty();
    }

    std::span<const int> ids_;
    std::span<const Vec2> points_;
    const SelectionOptions& options_;
    std::vector<std::vector<int>>* parts_;
};

} // namespace

double rate_face(std::span<const int> ids, std::span<const Vec2> points, const SelectionOptions& options,
                 std::vector<std::vector<int>>* parts)
{
    std::vector<int> sorted(ids.begin(), ids.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
        if (parts)
            parts->emplace_back(ids.begin(), ids.end());
        return options.topology_penalty;
    }
    std::vector<int> poly(ids.size());
    for (std::size_t i = 0; i < poly.size(); ++i)
        poly[i] = static_cast<int>(i);
    return FaceSplitter(ids, points, options, parts).rate(poly);
}

} // namespace remesh::selection_detail
