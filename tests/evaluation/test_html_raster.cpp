// Tests of the HTML report's software rasterizer: pixel coverage, shared edges, depth order, views, PNG encoding (decoded by stb_image) and base64.
#include "remesh/evaluation/raster.h"

#include "remesh/core/errors.h"
#include "stb_png.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <string>

using namespace remesh;
using namespace remesh::eval;

namespace {

const Vec3 kWhite(1, 1, 1), kRed(1, 0, 0), kBlue(0, 0, 1);

/// Signed area test in long double, independent of the rasterizer's edge functions.
long double side(const Vec3& a, const Vec3& b, long double x, long double y)
{
    return (static_cast<long double>(b.x()) - a.x()) * (y - a.y()) -
           (static_cast<long double>(b.y()) - a.y()) * (x - a.x());
}

bool strictly_inside(const Vec3& a, const Vec3& b, const Vec3& c, long double x, long double y)
{
    const long double s1 = side(a, b, x, y), s2 = side(b, c, x, y), s3 = side(c, a, x, y);
    return (s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0);
}

/// CRC-32 of PNG (ISO 3309), bit by bit.
std::uint32_t crc32_bitwise(const std::string& bytes)
{
    std::uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char byte : bytes) {
        crc ^= byte;
        for (int k = 0; k < 8; ++k)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xFFFFFFFFu;
}

std::uint32_t read_u32(const std::string& s, std::size_t at)
{
    return (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

} // namespace

TEST(Rasterizer, TriangleCoversExactlyThePixelsWhoseCentersAreInside)
{
    Rasterizer r(24, 20, kWhite);
    const Vec3 a(1.3, 1.7, 1.0), b(21.2, 3.4, 1.0), c(6.6, 17.9, 1.0);
    const std::size_t written = r.fill_triangle(a, b, c, kRed);
    std::size_t expected = 0;
    for (int y = 0; y < r.height(); ++y)
        for (int x = 0; x < r.width(); ++x) {
            const bool in = strictly_inside(a, b, c, x + 0.5L, y + 0.5L);
            expected += in;
            EXPECT_EQ(std::isfinite(r.depth(x, y)), in) << x << "," << y;
            EXPECT_EQ(r.color(x, y), in ? kRed : kWhite);
        }
    EXPECT_EQ(written, expected);
    EXPECT_GT(expected, 100u);
    // Orientation does not matter.
    Rasterizer r2(24, 20, kWhite);
    EXPECT_EQ(r2.fill_triangle(a, c, b, kRed), expected);
}

TEST(Rasterizer, TrianglesSharingAnEdgeCoverEachPixelOnce)
{
    // A 10 x 10 square split along its diagonal, whose line passes through pixel centers; the second
    // triangle is nearer, so a pixel claimed by both would be written twice.
    for (bool flip : {false, true}) {
        Rasterizer r(16, 16, kWhite);
        const Vec3 p0(2, 2, 2), p1(12, 2, 2), p2(12, 12, 2), p3(2, 12, 2);
        const Vec3 q0(2, 2, 1), q2(12, 12, 1), q3(2, 12, 1);
        std::size_t sum = flip ? r.fill_triangle(p0, p2, p1, kRed) : r.fill_triangle(p0, p1, p2, kRed);
        sum += flip ? r.fill_triangle(q0, q2, q3, kBlue) : r.fill_triangle(q0, q3, q2, kBlue);
        EXPECT_EQ(sum, 100u);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const bool in = x >= 2 && x < 12 && y >= 2 && y < 12;
                EXPECT_EQ(std::isfinite(r.depth(x, y)), in) << x << "," << y;
            }
        (void)p3;
    }
}

TEST(Rasterizer, NearerSurfaceWinsWhateverTheDrawingOrder)
{
    const Vec3 a(0, 0, 5), b(20, 0, 5), c(0, 20, 5);    // far
    const Vec3 d(0, 0, 1), e(20, 0, 1), f(20, 20, 1);   // near
    for (bool near_first : {false, true}) {
        Rasterizer r(20, 20, kWhite);
        if (near_first) {
            r.fill_triangle(d, e, f, kBlue);
            r.fill_triangle(a, b, c, kRed);
        } else {
            r.fill_triangle(a, b, c, kRed);
            r.fill_triangle(d, e, f, kBlue);
        }
        for (int y = 0; y < 20; ++y)
            for (int x = 0; x < 20; ++x) {
                const bool in_near = strictly_inside(d, e, f, x + 0.5L, y + 0.5L);
                const bool in_far = strictly_inside(a, b, c, x + 0.5L, y + 0.5L);
                if (in_near)
                    EXPECT_EQ(r.color(x, y), kBlue) << x << "," << y;
                else if (in_far)
                    EXPECT_EQ(r.color(x, y), kRed) << x << "," << y;
            }
    }
}

TEST(Rasterizer, DepthIsTheTrianglesPlane)
{
    // z = 0.5 + 0.25 x - 0.125 y on the triangle.
    auto plane = [](double x, double y) { return 0.5 + 0.25 * x - 0.125 * y; };
    const Vec3 a(0, 0, plane(0, 0)), b(30, 1, plane(30, 1)), c(3, 28, plane(3, 28));
    Rasterizer r(32, 32, kWhite);
    r.fill_triangle(a, b, c, kRed);
    int checked = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            if (std::isfinite(r.depth(x, y))) {
                EXPECT_NEAR(r.depth(x, y), plane(x + 0.5, y + 0.5), 1e-12);
                ++checked;
            }
    EXPECT_GT(checked, 300);
}

TEST(Rasterizer, LinesAreHiddenBehindSurfaces)
{
    Rasterizer r(20, 20, kWhite);
    r.fill_triangle({0, 0, 1}, {40, 0, 1}, {0, 40, 1}, kRed); // covers the whole picture
    r.draw_line({0, 5.5, 0.5}, {20, 5.5, 0.5}, kBlue, 1.0, 0.0);  // in front
    r.draw_line({0, 12.5, 3.0}, {20, 12.5, 3.0}, kBlue, 1.0, 0.0); // behind
    r.draw_line({0, 15.5, 1.2}, {20, 15.5, 1.2}, kBlue, 1.0, 0.5); // behind by less than the bias
    for (int x = 0; x < 20; ++x) {
        EXPECT_EQ(r.color(x, 5), kBlue);
        EXPECT_EQ(r.color(x, 12), kRed);
        EXPECT_EQ(r.color(x, 15), kBlue);
        EXPECT_EQ(r.color(x, 4), kRed);  // the band is one pixel wide
        EXPECT_EQ(r.depth(x, 5), 1.0);   // lines do not write depth
    }
}

TEST(Rasterizer, DownsamplingAveragesBlocks)
{
    Rasterizer r(4, 2, Vec3(0, 0, 0));
    r.fill_triangle({0, 0, 0}, {2, 0, 0}, {2, 2, 0}, kWhite);
    r.fill_triangle({0, 0, 0}, {2, 2, 0}, {0, 2, 0}, kWhite); // left 2 x 2 block white
    const Image im = r.image(2);
    ASSERT_EQ(im.width, 2);
    ASSERT_EQ(im.height, 1);
    EXPECT_EQ(im.pixel(0, 0), (std::array<std::uint8_t, 3>{255, 255, 255}));
    EXPECT_EQ(im.pixel(1, 0), (std::array<std::uint8_t, 3>{0, 0, 0}));
    EXPECT_THROW(r.image(0), InvalidInput);
    EXPECT_THROW(Rasterizer(0, 4, kWhite), InvalidInput);
}

TEST(View, FitKeepsThePointsInsideTheMargin)
{
    const PolygonMesh cube = test::make_cube(2, 3.0);
    for (const Vec3& dir : {Vec3(-1, -0.5, -2), Vec3(0.3, 1.0, 0.2), Vec3(1, 0, 0)}) {
        const View v = fit_view(cube.points, dir, Vec3::UnitY(), 200, 100, 0.1);
        EXPECT_NEAR(v.right.dot(v.up), 0.0, 1e-12);
        EXPECT_NEAR(v.forward.dot(dir.normalized()), 1.0, 1e-12);
        EXPECT_NEAR(v.right.cross(v.up).dot(-v.forward), 1.0, 1e-12); // right-handed, forward into the screen
        double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
        for (const Vec3& p : cube.points) {
            const Vec3 q = v.project(p);
            xmin = std::min(xmin, q.x()), xmax = std::max(xmax, q.x());
            ymin = std::min(ymin, q.y()), ymax = std::max(ymax, q.y());
            // Moving along the view direction changes only the depth.
            const Vec3 q2 = v.project(p + 2.0 * dir);
            EXPECT_NEAR(q2.x(), q.x(), 1e-9);
            EXPECT_NEAR(q2.y(), q.y(), 1e-9);
            EXPECT_NEAR(q2.z() - q.z(), 2.0 * dir.norm(), 1e-9);
        }
        EXPECT_GE(xmin, 20.0 - 1e-9);
        EXPECT_LE(xmax, 180.0 + 1e-9);
        EXPECT_GE(ymin, 10.0 - 1e-9);
        EXPECT_LE(ymax, 90.0 + 1e-9);
        // One of the two extents fills its side less the margin.
        EXPECT_TRUE(std::abs((xmax - xmin) - 160.0) < 1e-6 || std::abs((ymax - ymin) - 80.0) < 1e-6);
    }
    EXPECT_THROW(fit_view({}, Vec3::UnitZ(), Vec3::UnitY(), 10, 10), InvalidInput);
    EXPECT_THROW(fit_view(cube.points, Vec3::UnitY(), Vec3::UnitY(), 10, 10), InvalidInput);
}

TEST(RenderMesh, FrontFaceOfACubeHidesTheBackAndUpIsUp)
{
    PolygonMesh cube = test::make_cube(1, 2.0, true); // 6 quads
    ASSERT_EQ(cube.faces.size(), 6u);
    MeshStyle style;
    style.supersample = 1;
    style.ambient = 1.0; // unshaded, so the face colors come out exactly
    Vec3 center = Vec3::Zero();
    for (const Vec3& p : cube.points)
        center += p / static_cast<double>(cube.points.size());
    // Color each face by the axis and sign of its outward direction.
    int front = -1, top = -1;
    for (std::size_t f = 0; f < cube.faces.size(); ++f) {
        Vec3 c = Vec3::Zero();
        for (int v : cube.faces[f])
            c += cube.points[v] / 4.0;
        const Vec3 d = c - center;
        style.face_colors.push_back(d.z() > 0.5 ? kRed : d.y() > 0.5 ? kBlue : Vec3(0, 1, 0));
        if (d.z() > 0.5)
            front = static_cast<int>(f);
        if (d.y() > 0.5)
            top = static_cast<int>(f);
    }
    ASSERT_GE(front, 0);
    ASSERT_GE(top, 0);
    // Looking along -z from above (+z side, tilted down): front (+z) face in the lower middle, top face above it.
    const View v = fit_view(cube.points, Vec3(0, -0.5, -1), Vec3::UnitY(), 80, 80, 0.05);
    const Image im = render_mesh(cube, v, style);
    const Vec3 front_center = v.project(center + Vec3(0, 0, 1.0)), top_center = v.project(center + Vec3(0, 1.0, 0));
    EXPECT_LT(top_center.y(), front_center.y());
    EXPECT_EQ(im.pixel(static_cast<int>(front_center.x()), static_cast<int>(front_center.y())),
              (std::array<std::uint8_t, 3>{255, 0, 0}));
    EXPECT_EQ(im.pixel(static_cast<int>(top_center.x()), static_cast<int>(top_center.y())),
              (std::array<std::uint8_t, 3>{0, 0, 255}));
    EXPECT_EQ(im.pixel(0, 0), (std::array<std::uint8_t, 3>{255, 255, 255}));
    style.face_colors.pop_back();
    EXPECT_THROW(render_mesh(cube, v, style), InvalidInput);
}

TEST(Png, DecodesToTheSamePixelsWithValidChunks)
{
    // A picture with flat areas, gradients and noise, so that every scanline filter gets chosen somewhere.
    Image im;
    im.width = 67;
    im.height = 41;
    im.rgb.resize(static_cast<std::size_t>(im.width) * im.height * 3);
    std::mt19937 rng(7);
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            for (int k = 0; k < 3; ++k) {
                std::uint8_t v = 0;
                if (y < 10)
                    v = 200;
                else if (y < 20)
                    v = static_cast<std::uint8_t>(x * 3 + k * 40);
                else if (y < 30)
                    v = static_cast<std::uint8_t>(rng() & 0xFF);
                else
                    v = static_cast<std::uint8_t>((x + y) * (k + 1));
                im.rgb[(static_cast<std::size_t>(y) * im.width + x) * 3 + k] = v;
            }
    const std::string png = encode_png(im);
    int w = 0, h = 0, channels = 0;
    unsigned char* decoded = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                                   static_cast<int>(png.size()), &w, &h, &channels, 3);
    ASSERT_NE(decoded, nullptr) << stbi_failure_reason();
    EXPECT_EQ(w, im.width);
    EXPECT_EQ(h, im.height);
    EXPECT_EQ(channels, 3);
    EXPECT_TRUE(std::equal(im.rgb.begin(), im.rgb.end(), decoded));
    stbi_image_free(decoded);

    // Signature, then IHDR first, IEND last, every CRC right.
    ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    std::vector<std::string> types;
    std::size_t at = 8;
    while (at + 12 <= png.size()) {
        const std::uint32_t length = read_u32(png, at);
        ASSERT_LE(at + 12 + length, png.size());
        const std::string body = png.substr(at + 4, 4 + length);
        EXPECT_EQ(read_u32(png, at + 8 + length), crc32_bitwise(body)) << body.substr(0, 4);
        types.push_back(body.substr(0, 4));
        if (types.size() == 1) {
            EXPECT_EQ(read_u32(png, at + 8), static_cast<std::uint32_t>(im.width));
            EXPECT_EQ(read_u32(png, at + 12), static_cast<std::uint32_t>(im.height));
        }
        at += 12 + length;
    }
    EXPECT_EQ(at, png.size());
    ASSERT_GE(types.size(), 3u);
    EXPECT_EQ(types.front(), "IHDR");
    EXPECT_EQ(types.back(), "IEND");

    Image bad = im;
    bad.rgb.pop_back();
    EXPECT_THROW(encode_png(bad), InvalidInput);
}

TEST(Base64, Rfc4648Vectors)
{
    EXPECT_EQ(base64(""), "");
    EXPECT_EQ(base64("f"), "Zg==");
    EXPECT_EQ(base64("fo"), "Zm8=");
    EXPECT_EQ(base64("foo"), "Zm9v");
    EXPECT_EQ(base64("foob"), "Zm9vYg==");
    EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
    EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
    EXPECT_EQ(base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(MeshEdges, EachEdgeOnceSatisfyingEuler)
{
    const std::pair<PolygonMesh, long> cases[] = {
        {test::make_cube(3, 1.0, true), 2}, {test::make_cube(4, 2.0), 2}, {test::make_torus(8, 6), 0}};
    for (const auto& [m, expected_euler] : cases) {
        const std::vector<std::array<int, 2>> edges = mesh_edges(m);
        std::set<std::array<int, 2>> unique(edges.begin(), edges.end());
        EXPECT_EQ(unique.size(), edges.size());
        for (const auto& [a, b] : edges)
            EXPECT_LT(a, b);
        // Closed surfaces: every edge has two face sides, and V - E + F is 2 (sphere) or 0 (torus).
        std::size_t sides = 0;
        for (const auto& f : m.faces)
            sides += f.size();
        EXPECT_EQ(sides, 2 * edges.size());
        const long euler = static_cast<long>(m.points.size()) - static_cast<long>(edges.size()) +
                           static_cast<long>(m.faces.size());
        EXPECT_EQ(euler, expected_euler);
    }
}
