// Private to remesh_subdiv: the primvar types OpenSubdiv's PrimvarRefiner interpolates (points, and stencils over the control points).
#pragma once

#include "remesh/core/mesh.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace remesh::subdiv_detail {

/// A point as a Far primvar (Clear / AddWithWeight), in double precision.
struct Point3 {
    Vec3 p = Vec3::Zero();
    void Clear() { p.setZero(); }
    void AddWithWeight(const Point3& src, double weight) { p += weight * src.p; }
};

/// A point as a linear combination of the control points: (control index, weight) pairs. Refining these
/// instead of points yields the stencil of every refined or limit point.
struct Stencil {
    std::vector<std::pair<int, double>> terms;
    void Clear() { terms.clear(); }
    void AddWithWeight(const Stencil& src, double weight)
    {
        if (weight == 0.0)
            return;
        for (const auto& [index, w] : src.terms)
            terms.emplace_back(index, weight * w);
    }
    /// Merges repeated control indices (call after a level is complete, to keep the stencils short).
    void compact()
    {
        std::sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        std::size_t out = 0;
        for (std::size_t i = 0; i < terms.size(); ++i) {
            if (out > 0 && terms[out - 1].first == terms[i].first)
                terms[out - 1].second += terms[i].second;
            else
                terms[out++] = terms[i];
        }
        terms.resize(out);
    }
};

} // namespace remesh::subdiv_detail
