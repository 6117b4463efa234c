// Internal to compose/: what a refinement round of the pipeline (pipeline.cpp, beyond the paper) keeps of the maps, candidates and selections of Sections 4-6 for the regions the next round leaves unchanged.
#pragma once

#include "remesh/compose/pipeline.h"

#include <cstddef>
#include <vector>

namespace remesh::detail {

/// What a round of the refinement computed for its regions, for the next round: a region the bisections left
/// whole keeps its map, and one whose domain is unchanged too (its boundary samples, angles and tangents) its
/// candidates and selection, which depend on the domain alone, so that a refinement costs only the regions it
/// touched and gives what computing everything again would.
struct EarlierRound {
    std::vector<RegionParam> params;
    std::vector<RegionDomain> domains;
    std::vector<CandidateSet> candidates;
    std::vector<SelectionResult> selections; ///< as selected, before the lifting edited their meshes

    /// Copies the maps and candidates of `res` (a round that is over, which may still be the one returned); domains
    /// and selections are kept by the round itself, before the lifting edits them. Empties the whole if the round
    /// failed before its selection.
    void keep(const RemeshResult& res);

    /// For every domain of `now`, the index of an earlier region with the same domain (each taken once), or -1.
    std::vector<int> match(const std::vector<RegionDomain>& now) const;
};

} // namespace remesh::detail
