// Which regions a remeshed surface leaves too far from its input, or the input from it (beyond the paper: the bound on the distance that drives the refinement of the segmentation of Section 3).
#pragma once

#include "remesh/core/mesh.h"

#include <vector>

namespace remesh {

/// What far_from_input finds.
struct FarFromInput {
    std::vector<int> regions; ///< the regions of the far faces on both sides, sorted, each once
    int faces = 0;            ///< faces of the mesh with a point farther than the tolerance from the input
    int input_faces = 0;      ///< input faces with a corner farther than the tolerance from the mesh
};

/// The regions farther than `tolerance` from one another's surface: the face_region labels of the faces of `mesh`
/// with a point farther than it from `input`, and the `input_region` labels of the input faces with a corner farther
/// than it from `mesh`. A face is probed on every triangulation a reader may choose (the fan from its centroid, the
/// fan from its first corner, a quad's other diagonal), to within a quarter of the tolerance (split into four
/// where its centroid does not bound its distance); `mesh` as a surface is the fan from the first corner of each
/// face, as the evaluation measures it. Throws InvalidInput for a tolerance that is not positive and finite or an
/// `input_region` of another size than the input's faces.
FarFromInput far_from_input(const TriMesh& input, const std::vector<int>& input_region, const PolygonMesh& mesh,
                            double tolerance);

} // namespace remesh
