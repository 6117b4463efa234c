// Element shape energies of Section 6 (equation 2, triangle/pentagon angle deviation, T-joint rating).
#include "remesh/core/element_energy.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace remesh {

namespace {

/// Per-corner scratch values of one polygon: on the stack for the usual small faces, on the heap beyond
/// (element_energy runs for every face of every trial arrangement, so it should not allocate).
template <class T>
class CornerBuffer {
public:
    explicit CornerBuffer(std::size_t n, T fill = T{}) : size_(n)
    {
        if (n > kSmall) {
            heap_.assign(n, fill);
            data_ = heap_.data();
        } else {
            std::fill_n(small_.begin(), n, fill);
            data_ = small_.data();
        }
    }
    CornerBuffer(const CornerBuffer&) = delete;
    CornerBuffer& operator=(const CornerBuffer&) = delete;

    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    std::span<const T> span() const { return {data_, size_}; }

private:
    static constexpr std::size_t kSmall = 16;
    std::array<T, kSmall> small_;
    std::vector<T> heap_;
    T* data_ = nullptr;
    std::size_t size_;
};

/// The interior angle at every corner of a counter-clockwise polygon, written to angles[0..n).
void fill_interior_angles(std::span<const Vec2> poly, double* angles)
{
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = poly[(i + n - 1) % n] - poly[i]; // towards the previous corner
        const Vec2 b = poly[(i + 1) % n] - poly[i];     // towards the next corner
        double g = std::atan2(b.x() * a.y() - b.y() * a.x(), b.dot(a)); // from b counter-clockwise to a
        if (g < 0.0)
            g += 2 * kPi;
        angles[i] = g;
    }
}

} // namespace

double quad_energy(const std::array<double, 4>& g, const std::array<double, 4>& l)
{
    double e_perp = 0.0, e_par = 0.0;
    for (int i = 0; i < 4; ++i) {
        e_perp += std::abs(g[i] - kPi / 2);
        e_par += std::abs(g[i] + g[(i + 1) % 4] - kPi);
    }
    const double lmax = std::max({l[0], l[1], l[2], l[3]});
    if (!(lmax > 0.0))
        return kInf;
    double e_rhombus = 1.0;
    for (int i = 0; i < 4; ++i)
        e_rhombus *= 2.0 - l[i] / lmax;
    auto ratio = [](double a, double b) {
        const double hi = std::max(a, b);
        return hi > 0.0 ? std::min(a, b) / hi : 0.0;
    };
    const double e_rect = (2.0 - ratio(l[0], l[2])) * (2.0 - ratio(l[1], l[3]));
    return (1.0 + e_perp) * (1.0 + e_par) * e_rhombus * e_rect - 1.0;
}

double angle_deviation(std::span<const double> angles, double beta)
{
    double sum = 0.0;
    for (double g : angles)
        sum += std::abs(g - beta);
    return sum;
}

std::vector<double> interior_angles(std::span<const Vec2> poly)
{
    std::vector<double> angles(poly.size(), 0.0);
    fill_interior_angles(poly, angles.data());
    return angles;
}

double signed_area(std::span<const Vec2> poly)
{
    double a = 0.0;
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2& p = poly[i];
        const Vec2& q = poly[(i + 1) % n];
        a += p.x() * q.y() - p.y() * q.x();
    }
    return 0.5 * a;
}

ElementEnergy element_energy(std::span<const Vec2> poly, const ElementEnergyOptions& opt)
{
    ElementEnergy result;
    const int n = static_cast<int>(poly.size());
    result.valence = n;
    result.effective_valence = n;
    if (n < 3 || !(signed_area(poly) > 0.0)) {
        result.flipped = true;
        result.energy = kInf;
        return result;
    }
    CornerBuffer<double> side(n);
    for (int i = 0; i < n; ++i) {
        side[i] = (poly[(i + 1) % n] - poly[i]).norm();
        if (!(side[i] > 0.0)) {
            result.flipped = true;
            result.energy = kInf;
            return result;
        }
    }
    CornerBuffer<double> angles(n);
    fill_interior_angles(poly, &angles[0]);

    // Corners: all vertices, except T-joints (angle close to pi) of faces with more than 4 vertices.
    CornerBuffer<int> corners(n);
    int m = 0;
    if (n > 4) {
        for (int i = 0; i < n; ++i)
            if (std::abs(angles[i] - kPi) >= opt.t_joint_tolerance)
                corners[m++] = i;
        if (n - m >= n - 2) // k < n - 2 is required: not enough real corners
            m = 0;
    }
    if (m == 0) {
        for (int i = 0; i < n; ++i)
            corners[i] = i;
        m = n;
    }
    const int k = n - m;
    result.t_joints = k;
    result.effective_valence = m;

    CornerBuffer<double> g(m), l(m, 0.0);
    for (int c = 0; c < m; ++c) {
        g[c] = angles[corners[c]];
        const int end = corners[(c + 1) % m];
        for (int i = corners[c]; i != end; i = (i + 1) % n)
            l[c] += side[i];
    }

    double e = 0.0;
    switch (m) {
    case 3:
        e = opt.w_tri * (opt.odd_face_offset + angle_deviation(g.span(), kPi / 3));
        break;
    case 4:
        e = quad_energy({g[0], g[1], g[2], g[3]}, {l[0], l[1], l[2], l[3]});
        break;
    case 5:
        e = opt.w_pent * (opt.odd_face_offset + angle_deviation(g.span(), 3 * kPi / 5));
        break;
    default: {
        const double beta = kPi * (m - 2) / m;
        e = opt.high_valence_penalty * std::abs(m - 4) + opt.w_pent * angle_deviation(g.span(), beta);
        break;
    }
    }
    result.energy = e + k * opt.w_t;
    return result;
}

std::vector<Vec2> project_to_plane(std::span<const Vec3> poly)
{
    const std::size_t n = poly.size();
    Vec3 normal = Vec3::Zero();
    Vec3 centroid = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& p = poly[i];
        const Vec3& q = poly[(i + 1) % n];
        normal += Vec3((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                       (p.x() - q.x()) * (p.y() + q.y()));
        centroid += p;
    }
    std::vector<Vec2> out(n, Vec2::Zero());
    const double len = normal.norm();
    if (!(len > 0.0) || n == 0)
        return out;
    normal /= len;
    centroid /= static_cast<double>(n);
    const Vec3 helper = std::abs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 u = normal.cross(helper).normalized();
    const Vec3 v = normal.cross(u);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 d = poly[i] - centroid;
        out[i] = Vec2(d.dot(u), d.dot(v));
    }
    return out;
}

ElementEnergy element_energy(std::span<const Vec3> poly, const ElementEnergyOptions& opt)
{
    const std::vector<Vec2> flat = project_to_plane(poly);
    return element_energy(std::span<const Vec2>(flat), opt);
}

} // namespace remesh
