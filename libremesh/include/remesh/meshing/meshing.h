// Post-processing of a region's planar mesh (pairing of odd faces, Laplacian relaxation in the parameter domain, lifting to 3D) and pairing across regions of the stitched mesh (paper Section 7).
#pragma once

#include "remesh/core/element_energy.h"
#include "remesh/core/math.h"
#include "remesh/meshing/near_surface.h"
#include "remesh/core/mesh.h"
#include "remesh/param/lscm.h"
#include "remesh/selection/selection.h"

#include <memory>
#include <vector>

namespace remesh {

struct RelaxOptions {
    int max_iterations = 100;   ///< cap on Laplacian sweeps
    double step = 0.5;          ///< damping of each move towards the neighbours' average
    double tolerance = 1e-6;    ///< stop when the largest move is below this times the mean edge length
};

struct RelaxResult {
    int iterations = 0;
    int moves_rejected = 0;     ///< moves undone because they would flip a face
};

/// Laplacian smoothing of the interior vertices (loop == -1) of `mesh`; boundary points are fixed and no
/// face is ever flipped.
RelaxResult relax(RegionMesh2D& mesh, const RelaxOptions& options = {});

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

/// Beyond the paper: neighbouring odd faces (a triangle next to a triangle or a pentagon, two pentagons) whose
/// union splits by diagonals into quads of less energy (equation 2, the selection's rating) are replaced by those
/// quads. No point moves or appears, the region's boundary edges stay, and a T-joint inside the union can become
/// a corner. The selection cannot reach these quads: their diagonals are straight, not candidate curves, and a
/// boundary point the pair shares may carry two of its curves.
struct PairingOptions {
    ElementEnergyOptions energy;   ///< the rating of faces (equation 2 and the triangle / pentagon measure)
    double min_angle_deg = 10.0;   ///< every interior angle of the quads lies in [min_angle_deg, max_angle_deg]
    double max_angle_deg = 170.0;
    double max_dihedral_deg = 40.0; ///< across regions: the normals of the two faces differ by at most this
};

struct PairingResult {
    int pairs = 0;  ///< pairs of odd faces replaced by quads
    int splits = 0; ///< single faces of 6 or 8 vertices (T-joints included) split into quads
};

/// Replaces pairs of odd faces of `mesh` by quads, the pair whose split lowers the energy most first, each face in
/// one pair at most; a face of 6 or 8 vertices (a quad with two T-joints, say) is split into quads on its own when
/// that lowers the energy. Throws InvalidInput for a face index out of range or an empty angle range.
PairingResult pair_irregular_faces(RegionMesh2D& mesh, const PairingOptions& options = {});

/// The same for a stitched mesh, across region boundaries: two odd faces of different regions (face_region) that
/// share an edge which is not a feature edge, and whose normals differ by max_dihedral_deg at most, are replaced by the quads of least energy their union splits into,
/// rated in the plane that fits the union best, when that lowers the energy and both ends of the shared edge keep
/// three edges. The quads take the first face's region. Without face_region nothing changes. Throws InvalidInput
/// for a face index out of range or an empty angle range.
PairingResult pair_odd_faces_across_regions(PolygonMesh& mesh, const PairingOptions& options = {});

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
    double max_dihedral_deg = 40.0; ///< a merge or rotation: the two faces' normals differ by at most this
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

/// Locates parameter positions in a region's parameter triangles and maps them to 3D.
class RegionLifter {
public:
    RegionLifter(const TriMesh& mesh, const RegionParam& param);
    /// The 3D point of a parameter position: barycentric in the containing triangle, or the barycentric
    /// extrapolation of the closest triangle for a point outside the domain.
    Vec3 lift(const Vec2& uv) const;

private:
    struct Impl;
    std::shared_ptr<const Impl> impl_;
};

} // namespace remesh
