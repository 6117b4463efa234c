// Defect reduction of the stitched mesh: merges, rotations, splits and shifts that lower the count of irregular faces and vertices (beyond the paper; its Table 1 counts them, Section 7).
#pragma once

#include "remesh/core/math.h"
#include "remesh/core/mesh.h"
#include "remesh/meshing/near_surface.h"

namespace remesh {

/// Beyond the paper: local moves on the stitched mesh that lower the number of faces and vertices of valence other
/// than 4 (the irregular elements Table 1 counts). A merge removes an edge between two faces (a triangle beside a quad
/// whose shared edge ends at two vertices of valence 5 becomes a pentagon with two regular vertices); a rotation
/// replaces the edge between two faces by another diagonal of their union (two quads whose shared edge ends at
/// vertices of valence 5 and whose opposite corners have valence 3); a split adds a diagonal to a face of five or
/// more vertices (a quad with two T-joints on neighbouring sides loses both); a shift moves a T-joint on (a vertex
/// of three edges u - v - x along one face and v - w into two faces beside it: v - w goes and v is dissolved, so a
/// pentagon through v becomes a quad, and a triangle beside v a quad too); a vertex of two edges is dissolved from
/// its two faces. No vertex moves or appears, only dissolved T-joints and vertices of two edges go; feature edges stay (u - v - x on a feature becomes u - x), and so does the valence of every vertex on
/// the mesh boundary.
struct DefectOptions {
    double min_angle_deg = 10.0;    ///< every corner of a face a move makes, in the face's best-fit plane, lies in
    double max_angle_deg = 170.0;   ///< [min_angle_deg, max_angle_deg] for triangles and quads (convex quads, as pairing)
    double max_t_joint_angle_deg = 190.0; ///< ... and in [min_angle_deg, this] for larger faces (a T-joint is near 180)
    double max_dihedral_deg = kFeatureAngleDeg; ///< a merge or rotation: the two faces' normals differ by at most this
    int max_face_size = 5;          ///< no move makes a face of more vertices; larger faces are split first
    int max_valence = 5;            ///< no move raises a vertex to more edges than this; vertices of more edges lose them first
    int max_rounds = 20;            ///< rounds of non-overlapping moves, best first
    int lookahead_passes = 10;      ///< passes of the lookahead: a move that removes no defect, kept with the improving
                                    ///< moves it makes possible around it when together they remove defects (0 = off)
    int lookahead_trials = 1000;    ///< moves tried as the first of such a pair, per pass
    int lookahead_depth = 2;        ///< 2: when a first move and its improving moves remove no defect in total, a
                                    ///< second such move around it is tried with its own (1: pairs only)
    int lookahead_seconds = 10;     ///< second moves tried per first move (lookahead_depth 2)
    double max_surface_distance = kInf; ///< every face a move makes lies within this distance (in the mesh's units)
                                    ///< of the mesh before the reduction, whichever way it is triangulated, and does
                                    ///< not turn against it there (kInf: no bound)
    const NearSurface* surface = nullptr; ///< if given, the surface the mesh approximates (the input) takes the place
                                    ///< of the mesh before the reduction, and its radius that of max_surface_distance
    bool prefer_quads = true;       ///< at an equal defect count, fewer irregular faces count as better: a move that
                                    ///< trades two triangles or pentagons for two irregular vertices is made
};

struct DefectResult {
    int merges = 0;          ///< edges removed between two faces
    int rotations = 0;       ///< edges between two faces replaced by another diagonal of their union
    int splits = 0;          ///< diagonals added
    int shifts = 0;          ///< T-joints moved on: the edge into the faces beside it removed and the vertex dissolved
    int dissolved = 0;       ///< vertices of two edges removed from their two faces
    int vertices_removed = 0; ///< points dropped (shifts and dissolved vertices); the others keep their order
    int defects_removed = 0; ///< irregular faces plus irregular vertices fewer than before
    int face_defects_removed = 0; ///< of those, irregular faces (may be negative)
    int excess_removed = 0;  ///< edges beyond max_valence plus vertices beyond max_face_size fewer than before
    int lookahead_pairs = 0; ///< trials kept by the lookahead: a first move with the moves it enabled (counted above too)
};

/// Merges, rotations, splits and shifts: first those that lower the excess valence (edges beyond max_valence, vertices beyond
/// max_face_size) at the cost of one defect at most, then those that remove defects without raising it (or, with
/// prefer_quads, trade irregular faces for as many irregular vertices); the best first (then the one whose new faces
/// have corners closest to their regular polygon's), in rounds of moves on disjoint faces and vertices, until none
/// is left; then the lookahead's passes, each followed by such rounds. Every face a move makes is a simple polygon
/// in its best-fit plane with corners in the allowed range, its corners turn the same way in 3D (no folded quad),
/// and it stays within max_surface_distance of the surface (DefectOptions::surface, or the mesh before). The merged
/// face takes the region of the lower face index; a split's new face takes its face's region. Dissolved T-joints are
/// dropped from `points` (and `normals`), the other points keep their order. Throws InvalidInput for an empty
/// corner range, max_face_size below 3, a max_surface_distance that is not positive, a lookahead_depth other than 1
/// or 2, or a vertex index out of range.
DefectResult reduce_defects(PolygonMesh& mesh, const DefectOptions& options = {});

} // namespace remesh
