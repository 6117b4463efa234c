// The CGAL part of the evaluation: AABB trees of triangles (SurfaceProjector) and of segments (SegmentSet).
#include "remesh/evaluation/projector.h"

#include "remesh/core/errors.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <limits>

namespace remesh::eval {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Segment = Kernel::Segment_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using TriangleTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>>>;
using SegmentIterator = std::vector<Segment>::const_iterator;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, SegmentIterator>>>;

Point to_cgal(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
Vec3 to_vec(const Point& p) { return {p.x(), p.y(), p.z()}; }

} // namespace

struct SurfaceProjector::Impl {
    std::vector<Triangle> triangles; // non-degenerate fan triangles of the faces
    std::vector<int> triangle_face;  // the face each triangle comes from
    TriangleTree tree;
};

SurfaceProjector::SurfaceProjector(const PolygonMesh& surface) : impl_(std::make_unique<Impl>())
{
    const int n = static_cast<int>(surface.points.size());
    for (std::size_t f = 0; f < surface.faces.size(); ++f) {
        const auto& face = surface.faces[f];
        for (int v : face)
            if (v < 0 || v >= n)
                throw InvalidInput("SurfaceProjector: face " + std::to_string(f) + " has an index out of range");
        for (std::size_t i = 1; i + 1 < face.size(); ++i) {
            const Vec3 &a = surface.points[face[0]], &b = surface.points[face[i]], &c = surface.points[face[i + 1]];
            if ((b - a).cross(c - a).squaredNorm() > 0.0) {
                impl_->triangles.emplace_back(to_cgal(a), to_cgal(b), to_cgal(c));
                impl_->triangle_face.push_back(static_cast<int>(f));
            }
        }
    }
    if (impl_->triangles.empty())
        throw InvalidInput("SurfaceProjector: the surface has no face of positive area");
    impl_->tree.rebuild(impl_->triangles.cbegin(), impl_->triangles.cend());
    impl_->tree.accelerate_distance_queries();
}

SurfaceProjector::~SurfaceProjector() = default;
SurfaceProjector::SurfaceProjector(SurfaceProjector&&) noexcept = default;
SurfaceProjector& SurfaceProjector::operator=(SurfaceProjector&&) noexcept = default;

SurfaceProjector::Projection SurfaceProjector::project(const Vec3& p) const
{
    const auto [point, it] = impl_->tree.closest_point_and_primitive(to_cgal(p));
    Projection r;
    r.point = to_vec(point);
    r.face = impl_->triangle_face[static_cast<std::size_t>(it - impl_->triangles.cbegin())];
    r.distance = (r.point - p).norm();
    return r;
}

Vec3 SurfaceProjector::closest_point(const Vec3& p) const { return to_vec(impl_->tree.closest_point(to_cgal(p))); }

double SurfaceProjector::distance(const Vec3& p) const
{
    return std::sqrt(impl_->tree.squared_distance(to_cgal(p)));
}

void SurfaceProjector::distances(std::span<const Vec3> points, std::span<double> out) const
{
    if (points.empty())
        return;
    const Point first = to_cgal(points[0]);
    auto hint = impl_->tree.closest_point_and_primitive(first);
    out[0] = std::sqrt(CGAL::squared_distance(first, hint.first));
    for (std::size_t i = 1; i < points.size() && i < out.size(); ++i) {
        const Point q = to_cgal(points[i]);
        hint = impl_->tree.closest_point_and_primitive(q, hint);
        out[i] = std::sqrt(CGAL::squared_distance(q, hint.first));
    }
}

struct SegmentSet::Impl {
    std::vector<Segment> segments;
    SegmentTree tree;
};

SegmentSet::SegmentSet(const std::vector<std::array<Vec3, 2>>& segments) : impl_(std::make_unique<Impl>())
{
    for (const auto& [a, b] : segments)
        if ((b - a).squaredNorm() > 0.0)
            impl_->segments.emplace_back(to_cgal(a), to_cgal(b));
    if (!impl_->segments.empty()) {
        impl_->tree.rebuild(impl_->segments.cbegin(), impl_->segments.cend());
        impl_->tree.accelerate_distance_queries();
    }
}

SegmentSet::~SegmentSet() = default;
SegmentSet::SegmentSet(SegmentSet&&) noexcept = default;
SegmentSet& SegmentSet::operator=(SegmentSet&&) noexcept = default;

bool SegmentSet::empty() const { return impl_->segments.empty(); }

double SegmentSet::distance(const Vec3& p) const
{
    if (empty())
        return std::numeric_limits<double>::infinity();
    return std::sqrt(impl_->tree.squared_distance(to_cgal(p)));
}

Vec3 SegmentSet::closest_point(const Vec3& p) const
{
    return empty() ? p : to_vec(impl_->tree.closest_point(to_cgal(p)));
}

bool SegmentSet::within(const Vec3& p, double r) const
{
    if (empty())
        return false;
    const CGAL::Bbox_3 box(p.x() - r, p.y() - r, p.z() - r, p.x() + r, p.y() + r, p.z() + r);
    if (!impl_->tree.do_intersect(box))
        return false;
    return impl_->tree.squared_distance(to_cgal(p)) <= r * r;
}

} // namespace remesh::eval
