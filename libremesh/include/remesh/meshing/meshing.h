// Post-processing of a region's planar mesh (pairing of odd faces, Laplacian relaxation in the parameter domain, lifting to 3D) and pairing across regions of the stitched mesh (paper Section 7).
#pragma once

#include "remesh/core/element_energy.h"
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
