// Debug output of the parametrization (paper Section 4): one SVG per region with its parameter triangles, boundary cubics, constraint points and tangents.
#pragma once

#include "remesh/param/domain.h"

#include <string>

namespace quadmesh {

struct ParamSvgOptions {
    int size = 900;              ///< width and height of each picture in pixels
    bool triangles = true;       ///< draw the parameter triangles of the region
    double tangent_length = 0.6; ///< drawn tangent length, in units of the mean constraint spacing of the region
};

/// Writes `dir`/region_<r>.svg for every region (creating `dir`): the region's parameter-domain triangles
/// (grey; flipped ones red), the 2D pre-image cubic of every boundary arc (blue), the straight boundary
/// edges between constraint points (dashed), anchors (red) and inner samples (orange) and their tangents
/// (green). Throws remesh::IoError if a file cannot be written.
void write_param_svgs(const std::string& dir, const remesh::ParamResult& result, const ParamSvgOptions& options = {});

} // namespace quadmesh
