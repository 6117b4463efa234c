// Splitting faces that visit a vertex twice (bridges to unreached holes, pinches at anchors) into simple polygons, in the plane and after stitching (paper Section 7).
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/selection/selection.h"

namespace remesh {

/// Splits every face that visits a vertex twice into simple polygons: a face that runs along one of its sides twice,
/// once each way (a bridge: the face of an annulus whose hole no selected curve reaches, traversed as outer loop,
/// bridge, inner loop, bridge back), or that touches itself at one vertex (a hole whose boundary meets the outer one
/// there), by the shortest chord between its two loops that crosses none of its sides and leaves both parts
/// counter-clockwise. Such a face is no polygon of the surface (its vertex appears twice); split, the region
/// is a conforming mesh. Returns the number of chords added (faces left as they are where no chord fits).
int split_bridged_faces(RegionMesh2D& mesh);

/// The same for the stitched mesh, each face in its best-fit plane: a region whose boundary touches itself at an
/// anchor (its hole meets its outer loop there) gives a face that visits that vertex twice in 3D only. New parts
/// keep the face's region label. Returns the number of chords added.
int split_pinched_faces(PolygonMesh& mesh);

} // namespace remesh
