// Tests of the HTML report page: self-contained, its pictures decode and are not blank, the input's segmentation transferred from the result, the worst faces.
#include "remesh/evaluation/html_report.h"

#include "remesh/core/errors.h"
#include "remesh/evaluation/raster.h"
#include "stb_png.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

using namespace remesh;
using namespace remesh::eval;

namespace {

/// The side of the cube [0, s]^3 a face lies on (0..5: -x, +x, -y, +y, -z, +z), from its centroid.
int cube_side(const PolygonMesh& m, std::size_t f, double s)
{
    Vec3 c = Vec3::Zero();
    for (int v : m.faces[f])
        c += m.points[v] / static_cast<double>(m.faces[f].size());
    for (int k = 0; k < 3; ++k) {
        if (std::abs(c[k]) < 1e-9)
            return 2 * k;
        if (std::abs(c[k] - s) < 1e-9)
            return 2 * k + 1;
    }
    return -1;
}

/// A quad cube whose faces carry the label of their side, and its triangulated input without labels.
struct CubePair {
    PolygonMesh result, input;
    CubePair() : result(test::make_cube(3, 2.0, true)), input(test::make_cube(6, 2.0))
    {
        for (std::size_t f = 0; f < result.faces.size(); ++f)
            result.face_region.push_back(cube_side(result, f, 2.0));
    }
};

ReportOptions quick_html_options()
{
    ReportOptions o;
    o.samples = 2000;
    return o;
}

std::vector<std::string> png_uris(const std::string& html)
{
    const std::string tag = "data:image/png;base64,";
    std::vector<std::string> out;
    for (std::size_t at = html.find(tag); at != std::string::npos; at = html.find(tag, at + 1)) {
        const std::size_t begin = at + tag.size(), end = html.find('"', begin);
        out.push_back(html.substr(begin, end - begin));
    }
    return out;
}

std::string from_base64(const std::string& text)
{
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z')
            return c - 'A';
        if (c >= 'a' && c <= 'z')
            return c - 'a' + 26;
        if (c >= '0' && c <= '9')
            return c - '0' + 52;
        return c == '+' ? 62 : c == '/' ? 63 : -1;
    };
    std::string out;
    unsigned bits = 0;
    int count = 0;
    for (char c : text) {
        const int v = value(c);
        if (v < 0)
            break;
        bits = (bits << 6) | static_cast<unsigned>(v);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out += static_cast<char>((bits >> count) & 0xFF);
        }
    }
    return out;
}

std::size_t count(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

/// Decodes every picture of a page: the declared size, and more than two colors (not blank).
void expect_pictures(const std::string& html, std::size_t expected, const HtmlReportOptions& o)
{
    const std::vector<std::string> uris = png_uris(html);
    ASSERT_EQ(uris.size(), expected);
    for (const std::string& uri : uris) {
        const std::string png = from_base64(uri);
        int w = 0, h = 0, n = 0;
        unsigned char* px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                                  static_cast<int>(png.size()), &w, &h, &n, 3);
        ASSERT_NE(px, nullptr);
        EXPECT_EQ(w, o.image_width);
        EXPECT_EQ(h, o.image_height);
        std::set<int> colors;
        std::size_t background = 0;
        for (int i = 0; i < w * h; ++i) {
            colors.insert((px[3 * i] << 16) | (px[3 * i + 1] << 8) | px[3 * i + 2]);
            background += px[3 * i] == 255 && px[3 * i + 1] == 255 && px[3 * i + 2] == 255;
        }
        stbi_image_free(px);
        EXPECT_GT(colors.size(), 2u);
        // The mesh fills a good part of the picture and leaves background around it.
        EXPECT_GT(background, static_cast<std::size_t>(w * h) / 10);
        EXPECT_LT(background, static_cast<std::size_t>(w * h) * 9 / 10);
    }
}

} // namespace

TEST(HtmlReport, InputSegmentationTransferredFromTheClosestResultFace)
{
    const CubePair cube;
    SegmentationSource source = SegmentationSource::none;
    const std::vector<int> labels = input_segmentation(cube.input, cube.result, &source);
    EXPECT_EQ(source, SegmentationSource::transferred_from_result);
    ASSERT_EQ(labels.size(), cube.input.faces.size());
    for (std::size_t f = 0; f < labels.size(); ++f)
        EXPECT_EQ(labels[f], cube_side(cube.input, f, 2.0)) << f;

    PolygonMesh labeled = cube.input;
    labeled.face_region.assign(labeled.faces.size(), 7);
    EXPECT_EQ(input_segmentation(labeled, cube.result, &source), labeled.face_region);
    EXPECT_EQ(source, SegmentationSource::input_labels);

    PolygonMesh unlabeled = cube.result;
    unlabeled.face_region.clear();
    EXPECT_TRUE(input_segmentation(cube.input, unlabeled, &source).empty());
    EXPECT_EQ(source, SegmentationSource::none);
}

TEST(HtmlReport, WorstFacesByDecreasingEnergy)
{
    CubePair cube;
    // Push some vertices off the cube so that the energies differ.
    for (std::size_t i = 0; i < cube.result.points.size(); i += 5)
        cube.result.points[i] += Vec3(0.13, -0.07, 0.05) * static_cast<double>(i % 3);
    const Report r = evaluate(cube.result, nullptr, quick_html_options());
    const std::vector<int> worst = worst_faces(r, 10);
    ASSERT_EQ(worst.size(), 10u);
    const std::set<int> chosen(worst.begin(), worst.end());
    EXPECT_EQ(chosen.size(), worst.size());
    for (std::size_t i = 1; i < worst.size(); ++i)
        EXPECT_GE(r.faces.energy[worst[i - 1]], r.faces.energy[worst[i]]);
    for (std::size_t f = 0; f < cube.result.faces.size(); ++f)
        if (!chosen.count(static_cast<int>(f)))
            EXPECT_LE(r.faces.energy[f], r.faces.energy[worst.back()]);
    EXPECT_EQ(worst_faces(r, 1000).size(), cube.result.faces.size());
}

TEST(HtmlReport, PageIsSelfContainedWithDecodablePictures)
{
    const CubePair cube;
    const Report r = evaluate(cube.result, &cube.input, quick_html_options());
    HtmlReportOptions o;
    o.image_width = 120;
    o.image_height = 90;
    o.title = "cube <test>";
    o.facts = {{"input", "a&b.obj"}};
    const std::string html = html_report(r, cube.result, &cube.input, o);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("<title>cube &lt;test&gt;</title>"), std::string::npos);
    EXPECT_NE(html.find("a&amp;b.obj"), std::string::npos);
    // Nothing is fetched: no external sources, links or style sheets.
    for (const char* external : {"src=\"http", "href=\"http", "src=\"//", "@import", "<link"})
        EXPECT_EQ(html.find(external), std::string::npos) << external;
    // Four rows of three views: segmentation, result, face types, worst elements.
    expect_pictures(html, 12, o);
    EXPECT_EQ(count(html, "<svg class=\"chart\""), 5u);
    EXPECT_EQ(html.find("id=\"viewer\" data-state=\"loading\""), std::string::npos); // no viewer given

    // Without the input: no segmentation row.
    const Report alone = evaluate(cube.result, nullptr, quick_html_options());
    expect_pictures(html_report(alone, cube.result, nullptr, o), 9, o);

    PolygonMesh other = cube.result;
    other.faces.pop_back();
    other.face_region.pop_back();
    EXPECT_THROW(html_report(r, other, &cube.input, o), InvalidInput);
}

TEST(HtmlReport, InlinedScriptsCannotCloseTheirElement)
{
    const CubePair cube;
    const Report r = evaluate(cube.result, nullptr, quick_html_options());
    HtmlReportOptions o;
    o.image_width = 60;
    o.image_height = 45;
    o.result_glb = "glTF-bytes";
    o.viewer_scripts = {"var a = '</script><b>';", "var THREE = {};"};
    const std::string html = html_report(r, cube.result, nullptr, o);
    EXPECT_NE(html.find("id=\"viewer\" data-state=\"loading\""), std::string::npos);
    EXPECT_EQ(count(html, "<script"), count(html, "</script>"));
    EXPECT_NE(html.find("var a = '<\\/script><b>';"), std::string::npos);
    EXPECT_NE(html.find(base64("glTF-bytes")), std::string::npos);
}
