// Software rasterizer of the HTML report: depth-buffered flat-shaded polygons and lines in orthographic views, PNG and base64 encoding (no GPU).
#pragma once

#include "remesh/core/mesh.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace remesh::eval {

/// An 8-bit RGB picture: rows from the top, 3 bytes per pixel.
struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
    std::array<std::uint8_t, 3> pixel(int x, int y) const;
};

/// A depth-buffered rasterizer in screen coordinates: x to the right and y downwards in pixels (pixel (i, j)
/// covers [i, i+1] x [j, j+1] and is sampled at its center), z the depth (smaller is nearer). Colors are RGB
/// in [0, 1]. Throws InvalidInput for a size that is not positive.
class Rasterizer {
public:
    Rasterizer(int width, int height, const Vec3& background);

    int width() const { return width_; }
    int height() const { return height_; }

    /// Writes color and depth at the pixels whose centers lie inside the triangle (either orientation) where
    /// the linearly interpolated depth is nearer than the buffer's. A center on an edge shared by two
    /// triangles belongs to exactly one of them (a tie rule on the edge's direction, like the top-left rule).
    /// Degenerate and non-finite triangles draw nothing. Returns the number of pixels written.
    std::size_t fill_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& color);

    /// Colors the pixels whose centers are within width / 2 of the segment where the segment's interpolated
    /// depth minus depth_bias is not behind the buffer (lines do not write depth).
    void draw_line(const Vec3& a, const Vec3& b, const Vec3& color, double width, double depth_bias);

    double depth(int x, int y) const;       ///< +infinity where nothing was filled
    const Vec3& color(int x, int y) const;

    /// The picture reduced by an integer factor (the mean of each factor x factor block); the size is
    /// rounded down. Throws InvalidInput for a factor below 1 or larger than the picture.
    Image image(int downsample = 1) const;

private:
    int width_, height_;
    std::vector<Vec3> color_;
    std::vector<double> depth_;
};

/// An orthographic view: screen x along `right`, screen y along -`up` (pixels), depth along `forward`.
struct View {
    Vec3 right = Vec3::UnitX(), up = Vec3::UnitY(), forward = -Vec3::UnitZ(); ///< orthonormal, right-handed
    Vec3 center = Vec3::Zero();  ///< the scene point at the middle of the picture
    double scale = 1.0;          ///< pixels per scene unit
    int width = 1, height = 1;   ///< picture size in pixels

    /// Screen x, y (pixels) and depth of a scene point.
    Vec3 project(const Vec3& p) const;
};

/// The view looking along `direction` (from the eye into the scene) with `up` projected to the screen's
/// upward direction, scaled and centered so the points fill the picture less a margin (a fraction of its
/// size on each side). Throws InvalidInput for no points, a zero direction or an up parallel to it.
View fit_view(const std::vector<Vec3>& points, const Vec3& direction, const Vec3& up, int width, int height,
              double margin = 0.04);

/// How render_mesh draws a polygon mesh.
struct MeshStyle {
    std::vector<Vec3> face_colors;            ///< one per face; empty: all faces light gray
    bool polygon_edges = false;               ///< outline every face (each edge once)
    std::vector<std::array<int, 2>> lines;    ///< further segments, as vertex index pairs
    Vec3 edge_color{0.12, 0.12, 0.12};        ///< color of the face outlines
    Vec3 line_color{0.05, 0.05, 0.05};        ///< color of `lines`
    double edge_width = 1.0;                  ///< in pixels of the final picture
    double line_width = 1.6;
    Vec3 background{1.0, 1.0, 1.0};
    int supersample = 2;                      ///< rendered this many times larger, then averaged (antialiasing)
    double ambient = 0.35;                    ///< shade = color * (ambient + (1 - ambient) * |n . light|)
};

/// The undirected edges of the faces (consecutive vertices), each once as (smaller, larger) index, sorted.
std::vector<std::array<int, 2>> mesh_edges(const PolygonMesh& mesh);

/// Flat-shaded picture of a polygon mesh (polygons fan-triangulated from their first vertex, both sides lit by a
/// light near the eye). Throws InvalidInput for face_colors of the wrong length or indices out of range.
Image render_mesh(const PolygonMesh& mesh, const View& view, const MeshStyle& style = {});

/// The picture as a PNG file (8-bit RGB, zlib-compressed, adaptive scanline filters).
std::string encode_png(const Image& image);

/// Standard base64 (RFC 4648, with padding), e.g. for data: URIs.
std::string base64(std::string_view bytes);

} // namespace remesh::eval
