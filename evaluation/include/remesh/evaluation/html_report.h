// The visual HTML report of a remeshing result: the report's numbers, SVG histograms, software-rendered pictures and an optional interactive 3D view in one self-contained page.
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/core/progress.h"
#include "remesh/evaluation/report.h"

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace remesh::eval {

struct HtmlReportOptions {
    std::string title = "quadmesh report";        ///< page title and heading
    std::vector<std::pair<std::string, std::string>> facts; ///< name/value lines under the heading (files, settings)
    int image_width = 360, image_height = 270;    ///< size of each picture in pixels
    int supersample = 2;                          ///< antialiasing factor of the rasterizer
    std::size_t worst_faces = 0;                  ///< faces highlighted as the worst; 0: max(10, 1% of the faces)
    int histogram_bins = 36;                      ///< bins of the continuous histograms
    std::function<Vec3(int)> region_color;        ///< RGB in [0, 1] of a region label; empty: the page's own palette
    std::string result_glb;                       ///< the result as .glb bytes for the interactive view; empty: no view
    std::vector<std::string> viewer_scripts;      ///< JavaScript sources inlined in order before the view (three.js UMD build, OrbitControls, GLTFLoader)
    std::string viewer_note;                      ///< shown instead of the interactive view when it is left out
    ProgressCallback progress;                    ///< called between the pictures
};

/// Where the region labels of the input picture come from.
enum class SegmentationSource {
    input_labels,            ///< the input's own face_region
    transferred_from_result, ///< each input face takes the region of the result face closest to its centroid
    none                     ///< neither mesh has region labels
};

/// Per-face region labels of the input: its own face_region when it has one per face, else (when the result has
/// labels) the region of the result face closest to each input face's centroid, else empty. Throws
/// InvalidInput for invalid meshes.
std::vector<int> input_segmentation(const PolygonMesh& input, const PolygonMesh& result,
                                    SegmentationSource* source = nullptr);

/// The worst faces of a report: indices by decreasing E(f) (infinite first, ties by index), at most count.
std::vector<int> worst_faces(const Report& report, std::size_t count);

/// The self-contained page (pictures as PNG data URIs, histograms as inline SVG, no external requests).
/// report must come from evaluate(result, input, ...); input may be null. Throws InvalidInput when the report's
/// per-face arrays do not match result, or for invalid meshes.
std::string html_report(const Report& report, const PolygonMesh& result, const PolygonMesh* input,
                        const HtmlReportOptions& options = {});

} // namespace remesh::eval
