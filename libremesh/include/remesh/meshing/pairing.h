// Pairing of odd faces into quads, within a region's planar mesh and across the regions of the stitched mesh (beyond the paper, Section 7).
#pragma once

#include "remesh/core/math.h"
#include "remesh/core/element_energy.h"
#include "remesh/core/mesh.h"
#include "remesh/selection/selection.h"

namespace remesh {

/// Beyond the paper: neighbouring odd faces (a triangle next to a triangle or a pentagon, two pentagons) whose
/// union splits by diagonals into quads of less energy (equation 2, the selection's rating) are replaced by those
/// quads. No point moves or appears, the region's boundary edges stay, and a T-joint inside the union can become
/// a corner. The selection cannot reach these quads: their diagonals are straight, not candidate curves, and a
/// boundary point the pair shares may carry two of its curves.
struct PairingOptions {
    ElementEnergyOptions energy;   ///< the rating of faces (equation 2 and the triangle / pentagon measure)
    double min_angle_deg = 10.0;   ///< every interior angle of the quads lies in [min_angle_deg, max_angle_deg]
    double max_angle_deg = 170.0;
    double max_dihedral_deg = kFeatureAngleDeg; ///< across regions: the normals of the two faces differ by at most this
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

} // namespace remesh
