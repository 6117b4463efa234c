// Splitting faces that visit a vertex twice (bridges to unreached holes, pinches at anchors) into simple polygons, in the plane and after stitching, and faces of many sides (paper Section 7).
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

/// Splits every simple face of more than `max_sides` vertices (left where a region is too thin for the curves the
/// sample spacing allows, and far from flat there) in its best-fit plane by the chord that halves its vertices most
/// evenly, crossing none of its sides, on no edge of the mesh and cutting off no quad that is not convex in 3D,
/// until no part has more than `max_sides` vertices or no chord fits. New parts keep the face's region label. Returns the number of chords added; throws
/// InvalidInput for max_sides < 3.
int split_large_faces(PolygonMesh& mesh, int max_sides);

} // namespace remesh
