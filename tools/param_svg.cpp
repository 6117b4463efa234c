// Debug SVG pictures of the region parameter domains (paper Section 4): triangles, boundary cubics, constraint points, tangents.
#include "param_svg.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace quadmesh {

namespace {

using remesh::Vec2;

// Maps parameter coordinates to pixels: uniform scale, y up, a margin around the bounding box.
class Viewport {
public:
    Viewport(const remesh::RegionParam& param, const remesh::RegionDomain& domain, int size) : size_(size)
    {
        Vec2 lo = Vec2::Constant(std::numeric_limits<double>::max()), hi = -lo;
        auto grow = [&](const Vec2& p) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        };
        for (const auto& p : param.uv)
            grow(p);
        for (const auto& loop : domain.loops)
            for (const auto& pt : loop.points)
                grow(pt.uv);
        if (!(hi.x() >= lo.x()))
            lo = hi = Vec2::Zero();
        const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-300});
        scale_ = 0.9 * size / extent;
        center_ = 0.5 * (lo + hi);
    }

    Vec2 operator()(const Vec2& p) const
    {
        const Vec2 q = (p - center_) * scale_;
        return {0.5 * size_ + q.x(), 0.5 * size_ - q.y()};
    }
    double scale() const { return scale_; }

private:
    int size_;
    double scale_ = 1.0;
    Vec2 center_ = Vec2::Zero();
};

std::string xy(const Vec2& p)
{
    std::ostringstream s;
    s.precision(6);
    s << p.x() << ',' << p.y();
    return s.str();
}

void draw_triangles(std::ostream& out, const remesh::RegionParam& param, const Viewport& view)
{
    out << "<g stroke='#b0b0b0' stroke-width='0.4' stroke-linejoin='round'>\n";
    for (const auto& t : param.triangles) {
        const Vec2 a = param.uv[t[0]], b = param.uv[t[1]], c = param.uv[t[2]];
        const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
        out << "<polygon fill='" << (area > 0.0 ? "#eeeeee" : "#ff4040") << "' points='" << xy(view(a)) << ' '
            << xy(view(b)) << ' ' << xy(view(c)) << "'/>\n";
    }
    out << "</g>\n";
}

void draw_curves(std::ostream& out, const remesh::RegionDomain& domain, const Viewport& view)
{
    out << "<g fill='none' stroke='#1f5fd0' stroke-width='2'>\n";
    for (const auto& loop : domain.loops)
        for (const auto& c : loop.curves)
            out << "<path d='M " << xy(view(c.curve.p[0])) << " C " << xy(view(c.curve.p[1])) << ' '
                << xy(view(c.curve.p[2])) << ' ' << xy(view(c.curve.p[3])) << "'/>\n";
    out << "</g>\n<g fill='none' stroke='#404040' stroke-width='0.8' stroke-dasharray='4 3'>\n";
    for (const auto& loop : domain.loops) {
        out << "<polygon points='";
        for (const auto& pt : loop.points)
            out << xy(view(pt.uv)) << ' ';
        out << "'/>\n";
    }
    out << "</g>\n";
}

double mean_spacing(const remesh::RegionDomain& domain)
{
    double total = 0.0;
    int count = 0;
    for (const auto& loop : domain.loops)
        for (std::size_t i = 0; i < loop.points.size(); ++i, ++count)
            total += (loop.points[(i + 1) % loop.points.size()].uv - loop.points[i].uv).norm();
    return count > 0 ? total / count : 0.0;
}

void draw_points(std::ostream& out, const remesh::RegionDomain& domain, const Viewport& view, double tangent_length)
{
    const double length = tangent_length * mean_spacing(domain);
    out << "<g stroke='#109040' stroke-width='1.5'>\n";
    for (const auto& loop : domain.loops)
        for (const auto& pt : loop.points)
            for (const auto& t : pt.tangents)
                out << "<line x1='" << view(pt.uv).x() << "' y1='" << view(pt.uv).y() << "' x2='"
                    << view(pt.uv + length * t).x() << "' y2='" << view(pt.uv + length * t).y() << "'/>\n";
    out << "</g>\n<g stroke='black' stroke-width='0.5'>\n";
    for (const auto& loop : domain.loops) {
        std::vector<char> anchor(loop.points.size(), 0);
        for (const auto& c : loop.curves)
            if (c.first_point >= 0 && c.first_point < static_cast<int>(anchor.size()))
                anchor[c.first_point] = 1;
        for (std::size_t i = 0; i < loop.points.size(); ++i) {
            const Vec2 p = view(loop.points[i].uv);
            out << "<circle cx='" << p.x() << "' cy='" << p.y() << "' r='" << (anchor[i] ? 5 : 3) << "' fill='"
                << (anchor[i] ? "#e02020" : "#ff9a00") << "'><title>sample " << loop.points[i].sample << ", alpha "
                << loop.points[i].alpha * 180.0 / 3.141592653589793 << " deg</title></circle>\n";
        }
    }
    out << "</g>\n";
}

std::string region_svg(const remesh::RegionParam& param, const remesh::RegionDomain& domain,
                       const ParamSvgOptions& options)
{
    const Viewport view(param, domain, options.size);
    std::ostringstream out;
    out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << options.size << "' height='" << options.size
        << "' viewBox='0 0 " << options.size << ' ' << options.size << "'>\n<rect width='100%' height='100%' fill='white'/>\n";
    if (options.triangles)
        draw_triangles(out, param, view);
    draw_curves(out, domain, view);
    draw_points(out, domain, view, options.tangent_length);
    out << "<text x='10' y='20' font-family='sans-serif' font-size='14'>region " << param.region << ": "
        << param.triangles.size() << " triangles, angle distortion " << param.angle_distortion << ", area distortion "
        << param.area_distortion << ", flipped " << param.flipped << (param.fallback ? ", mean-value fallback" : "")
        << "</text>\n</svg>\n";
    return out.str();
}

} // namespace

void write_param_svgs(const std::string& dir, const remesh::ParamResult& result, const ParamSvgOptions& options)
{
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error)
        throw remesh::IoError("cannot create the folder " + dir + ": " + error.message());
    const std::size_t n = std::min(result.params.size(), result.domains.size());
    for (std::size_t r = 0; r < n; ++r) {
        const std::string path = (std::filesystem::path(dir) / ("region_" + std::to_string(r) + ".svg")).string();
        std::ofstream file(path);
        file << region_svg(result.params[r], result.domains[r], options);
        if (!file)
            throw remesh::IoError("cannot write " + path);
    }
}

} // namespace quadmesh
