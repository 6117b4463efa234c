// Software rasterizer of the HTML report: depth-buffered triangles and lines, orthographic views, flat-shaded meshes, PNG and base64.
#include "remesh/evaluation/raster.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace remesh::eval {

namespace {


/// The edge function of the segment p-q at (x, y), computed from the lexicographically smaller end point so
/// that the two triangles sharing an edge get exactly opposite values (no pixel inside both or neither).
double edge_function(const Vec3& p, const Vec3& q, double x, double y)
{
    const bool swap = q.x() < p.x() || (q.x() == p.x() && q.y() < p.y());
    const Vec3& s = swap ? q : p;
    const Vec3& t = swap ? p : q;
    const double w = (t.x() - s.x()) * (y - s.y()) - (t.y() - s.y()) * (x - s.x());
    return swap ? -w : w;
}

/// A center exactly on the directed edge p -> q of a positively oriented triangle is inside when this holds;
/// it is false for q -> p, so a shared edge's centers go to one triangle.
bool owns_edge(const Vec3& p, const Vec3& q)
{
    const double dx = q.x() - p.x(), dy = q.y() - p.y();
    return dy > 0.0 || (dy == 0.0 && dx < 0.0);
}

bool inside(double w, bool owned) { return w > 0.0 || (w == 0.0 && owned); }

/// The pixel index range [lo, hi] whose centers (i + 0.5) lie in [min, max], clipped to [0, size - 1].
std::pair<int, int> pixel_range(double min, double max, int size)
{
    const double lo = std::clamp(std::ceil(min - 0.5), 0.0, static_cast<double>(size));
    const double hi = std::clamp(std::floor(max - 0.5), -1.0, static_cast<double>(size - 1));
    return {static_cast<int>(lo), static_cast<int>(hi)};
}

std::uint8_t to_byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

void append_u32(std::string& out, std::uint32_t v)
{
    for (int shift = 24; shift >= 0; shift -= 8)
        out += static_cast<char>((v >> shift) & 0xFF);
}

void append_chunk(std::string& out, const char* type, const std::string& data)
{
    append_u32(out, static_cast<std::uint32_t>(data.size()));
    const std::string body = std::string(type, 4) + data;
    out += body;
    append_u32(out, static_cast<std::uint32_t>(
                        crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

int paeth(int a, int b, int c)
{
    const int p = a + b - c;
    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc)
        return a;
    return pb <= pc ? b : c;
}

/// The filtered scanlines of PNG filter method 0: each row gets the filter type (0-4) with the smallest sum of
/// absolute signed residuals, the usual heuristic.
std::string filtered_scanlines(const Image& image)
{
    const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
    std::string out;
    out.reserve((stride + 1) * static_cast<std::size_t>(image.height));
    std::vector<std::uint8_t> zero(stride, 0), candidate(stride), best(stride);
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t* row = image.rgb.data() + y * stride;
        const std::uint8_t* prev = y > 0 ? row - stride : zero.data();
        long best_cost = std::numeric_limits<long>::max();
        int best_type = 0;
        for (int type = 0; type <= 4; ++type) {
            long cost = 0;
            for (std::size_t i = 0; i < stride; ++i) {
                const int a = i >= 3 ? row[i - 3] : 0, b = prev[i], c = i >= 3 ? prev[i - 3] : 0;
                int predictor = 0;
                switch (type) {
                case 1: predictor = a; break;
                case 2: predictor = b; break;
                case 3: predictor = (a + b) / 2; break;
                case 4: predictor = paeth(a, b, c); break;
                default: break;
                }
                candidate[i] = static_cast<std::uint8_t>(row[i] - predictor);
                cost += std::abs(static_cast<int>(static_cast<std::int8_t>(candidate[i])));
            }
            if (cost < best_cost) {
                best_cost = cost;
                best_type = type;
                best.swap(candidate);
            }
        }
        out += static_cast<char>(best_type);
        out.append(reinterpret_cast<const char*>(best.data()), stride);
    }
    return out;
}

} // namespace

std::array<std::uint8_t, 3> Image::pixel(int x, int y) const
{
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

Rasterizer::Rasterizer(int width, int height, const Vec3& background) : width_(width), height_(height)
{
    if (width <= 0 || height <= 0)
        throw InvalidInput("rasterizer: the picture size must be positive");
    const std::size_t n = static_cast<std::size_t>(width) * height;
    color_.assign(n, background);
    depth_.assign(n, kInf);
}

std::size_t Rasterizer::fill_triangle(const Vec3& a, const Vec3& b0, const Vec3& c0, const Vec3& color)
{
    if (!a.allFinite() || !b0.allFinite() || !c0.allFinite())
        return 0;
    double area = edge_function(a, b0, c0.x(), c0.y());
    const bool flip = area < 0.0;
    const Vec3& b = flip ? c0 : b0;
    const Vec3& c = flip ? b0 : c0;
    area = std::abs(area);
    if (!(area > 0.0))
        return 0;
    const bool own_ab = owns_edge(a, b), own_bc = owns_edge(b, c), own_ca = owns_edge(c, a);
    const auto [x0, x1] = pixel_range(std::min({a.x(), b.x(), c.x()}), std::max({a.x(), b.x(), c.x()}), width_);
    const auto [y0, y1] = pixel_range(std::min({a.y(), b.y(), c.y()}), std::max({a.y(), b.y(), c.y()}), height_);
    std::size_t written = 0;
    for (int y = y0; y <= y1; ++y) {
        const double py = y + 0.5;
        for (int x = x0; x <= x1; ++x) {
            const double px = x + 0.5;
            const double wa = edge_function(b, c, px, py), wb = edge_function(c, a, px, py),
                         wc = edge_function(a, b, px, py);
            if (!inside(wa, own_bc) || !inside(wb, own_ca) || !inside(wc, own_ab))
                continue;
            const double z = (wa * a.z() + wb * b.z() + wc * c.z()) / area;
            const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
            if (z < depth_[i]) {
                depth_[i] = z;
                color_[i] = color;
                ++written;
            }
        }
    }
    return written;
}

void Rasterizer::draw_line(const Vec3& a, const Vec3& b, const Vec3& color, double width, double depth_bias)
{
    if (!a.allFinite() || !b.allFinite() || !(width > 0.0))
        return;
    const double r = 0.5 * width;
    const auto [x0, x1] = pixel_range(std::min(a.x(), b.x()) - r, std::max(a.x(), b.x()) + r, width_);
    const auto [y0, y1] = pixel_range(std::min(a.y(), b.y()) - r, std::max(a.y(), b.y()) + r, height_);
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double len2 = dx * dx + dy * dy;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const double px = x + 0.5 - a.x(), py = y + 0.5 - a.y();
            const double t = len2 > 0.0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
            const double ex = px - t * dx, ey = py - t * dy;
            if (ex * ex + ey * ey > r * r)
                continue;
            const double z = a.z() + t * (b.z() - a.z());
            const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
            if (z - depth_bias <= depth_[i])
                color_[i] = color;
        }
    }
}

double Rasterizer::depth(int x, int y) const { return depth_[static_cast<std::size_t>(y) * width_ + x]; }

const Vec3& Rasterizer::color(int x, int y) const { return color_[static_cast<std::size_t>(y) * width_ + x]; }

Image Rasterizer::image(int downsample) const
{
    if (downsample < 1 || downsample > width_ || downsample > height_)
        throw InvalidInput("rasterizer: downsampling factor out of range");
    Image out;
    out.width = width_ / downsample;
    out.height = height_ / downsample;
    out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
    const double weight = 1.0 / (downsample * downsample);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            Vec3 sum = Vec3::Zero();
            for (int j = 0; j < downsample; ++j)
                for (int i = 0; i < downsample; ++i)
                    sum += color(x * downsample + i, y * downsample + j);
            const std::size_t o = (static_cast<std::size_t>(y) * out.width + x) * 3;
            for (int k = 0; k < 3; ++k)
                out.rgb[o + k] = to_byte(sum[k] * weight);
        }
    }
    return out;
}

Vec3 View::project(const Vec3& p) const
{
    const Vec3 d = p - center;
    return {0.5 * width + scale * d.dot(right), 0.5 * height - scale * d.dot(up), d.dot(forward)};
}

View fit_view(const std::vector<Vec3>& points, const Vec3& direction, const Vec3& up, int width, int height,
              double margin)
{
    if (points.empty())
        throw InvalidInput("fit_view: no points");
    if (width <= 0 || height <= 0)
        throw InvalidInput("fit_view: the picture size must be positive");
    View v;
    v.width = width;
    v.height = height;
    if (!(direction.norm() > 0.0))
        throw InvalidInput("fit_view: zero view direction");
    v.forward = direction.normalized();
    const Vec3 right = v.forward.cross(up);
    if (!(right.norm() > 1e-12 * up.norm()))
        throw InvalidInput("fit_view: the up direction is parallel to the view direction");
    v.right = right.normalized();
    v.up = v.right.cross(v.forward);
    double rmin = kInf, rmax = -kInf, umin = kInf, umax = -kInf;
    for (const Vec3& p : points) {
        rmin = std::min(rmin, p.dot(v.right));
        rmax = std::max(rmax, p.dot(v.right));
        umin = std::min(umin, p.dot(v.up));
        umax = std::max(umax, p.dot(v.up));
    }
    v.center = 0.5 * (rmin + rmax) * v.right + 0.5 * (umin + umax) * v.up;
    const double fill = std::max(1.0 - 2.0 * margin, 1e-3);
    double scale = kInf;
    if (rmax > rmin)
        scale = std::min(scale, fill * width / (rmax - rmin));
    if (umax > umin)
        scale = std::min(scale, fill * height / (umax - umin));
    v.scale = std::isfinite(scale) ? scale : 1.0;
    return v;
}

std::vector<std::array<int, 2>> mesh_edges(const PolygonMesh& mesh)
{
    std::vector<std::array<int, 2>> edges;
    for (const std::vector<int>& face : mesh.faces)
        for (std::size_t k = 0; k < face.size(); ++k) {
            const int a = face[k], b = face[(k + 1) % face.size()];
            edges.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

Image render_mesh(const PolygonMesh& mesh, const View& view, const MeshStyle& style)
{
    if (!style.face_colors.empty() && style.face_colors.size() != mesh.faces.size())
        throw InvalidInput("render_mesh: face_colors must have one entry per face");
    const int n = static_cast<int>(mesh.points.size());
    auto check = [n](int i) {
        if (i < 0 || i >= n)
            throw InvalidInput("render_mesh: vertex index out of range");
    };
    const int s = std::max(style.supersample, 1);
    Rasterizer raster(view.width * s, view.height * s, style.background);
    std::vector<Vec3> screen(mesh.points.size());
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        const Vec3 q = view.project(mesh.points[i]);
        screen[i] = {q.x() * s, q.y() * s, q.z()};
    }
    const Vec3 light = (-view.forward + 0.35 * view.up - 0.25 * view.right).normalized();
    const Vec3 gray(0.82, 0.82, 0.82);
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        for (int v : face)
            check(v);
        if (face.size() < 3)
            continue;
        Vec3 normal = Vec3::Zero(); // Newell's normal of the polygon
        for (std::size_t k = 0; k < face.size(); ++k)
            normal += mesh.points[face[k]].cross(mesh.points[face[(k + 1) % face.size()]]);
        const double len = normal.norm();
        const double lit = len > 0.0 ? std::abs(normal.dot(light)) / len : 0.0;
        const Vec3 base = style.face_colors.empty() ? gray : style.face_colors[f];
        const Vec3 shade = base * (style.ambient + (1.0 - style.ambient) * lit);
        for (std::size_t k = 1; k + 1 < face.size(); ++k)
            raster.fill_triangle(screen[face[0]], screen[face[k]], screen[face[k + 1]], shade);
    }
    // Lines are kept where they are at most a small depth behind the surface: their own faces.
    const double diagonal = bounding_box_diagonal(mesh.points);
    const double bias = 0.003 * diagonal + 1.5 * std::max(style.edge_width, style.line_width) / view.scale;
    if (style.polygon_edges)
        for (const auto& [a, b] : mesh_edges(mesh))
            raster.draw_line(screen[a], screen[b], style.edge_color, style.edge_width * s, bias);
    for (const auto& [a, b] : style.lines) {
        check(a);
        check(b);
        raster.draw_line(screen[a], screen[b], style.line_color, style.line_width * s, bias);
    }
    return raster.image(s);
}

std::string encode_png(const Image& image)
{
    if (image.width <= 0 || image.height <= 0 ||
        image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
        throw InvalidInput("encode_png: the image size does not match its pixels");
    std::string out = "\x89PNG\r\n\x1a\n";
    std::string header;
    append_u32(header, static_cast<std::uint32_t>(image.width));
    append_u32(header, static_cast<std::uint32_t>(image.height));
    header += std::string{'\x08', '\x02', '\x00', '\x00', '\x00'}; // 8 bits, RGB, deflate, filter 0, no interlace
    append_chunk(out, "IHDR", header);
    const std::string raw = filtered_scanlines(image);
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    std::string packed(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                  static_cast<uLong>(raw.size()), 9) != Z_OK)
        throw Error("encode_png: zlib compression failed");
    packed.resize(size);
    append_chunk(out, "IDAT", packed);
    append_chunk(out, "IEND", "");
    return out;
}

std::string base64(std::string_view bytes)
{
    static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t left = bytes.size() - i;
        std::uint32_t v = static_cast<std::uint8_t>(bytes[i]) << 16;
        if (left > 1)
            v |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
        if (left > 2)
            v |= static_cast<std::uint8_t>(bytes[i + 2]);
        out += kDigits[(v >> 18) & 63];
        out += kDigits[(v >> 12) & 63];
        out += left > 1 ? kDigits[(v >> 6) & 63] : '=';
        out += left > 2 ? kDigits[v & 63] : '=';
    }
    return out;
}

} // namespace remesh::eval
