// What a refinement round of the pipeline keeps for the next (beyond the paper): the maps, candidates and selections of Sections 4-6 of the regions it leaves unchanged.
#include "compose/earlier_round.h"

#include <functional>
#include <unordered_map>

namespace remesh::detail {

namespace {

/// A hash of a domain's point positions, equal for equal domains.
std::size_t domain_key(const RegionDomain& d)
{
    std::size_t key = d.loops.size();
    const auto mix = [&](double x) { key = key * 1000003u ^ std::hash<double>{}(x); };
    for (const DomainLoop& loop : d.loops)
        for (const BoundaryPoint& p : loop.points) {
            mix(p.uv.x());
            mix(p.uv.y());
        }
    return key;
}

/// Equal in everything the candidates and the selection read: points (position, angle, tangents) and curves
/// (not the sample ids or arc indices, which a refinement renumbers).
bool same_domain(const RegionDomain& a, const RegionDomain& b)
{
    if (a.loops.size() != b.loops.size())
        return false;
    for (std::size_t l = 0; l < a.loops.size(); ++l) {
        const DomainLoop &x = a.loops[l], &y = b.loops[l];
        if (x.points.size() != y.points.size() || x.curves.size() != y.curves.size())
            return false;
        for (std::size_t i = 0; i < x.points.size(); ++i)
            if (x.points[i].uv != y.points[i].uv || x.points[i].alpha != y.points[i].alpha ||
                x.points[i].tangents != y.points[i].tangents)
                return false;
        for (std::size_t i = 0; i < x.curves.size(); ++i)
            if (x.curves[i].reversed != y.curves[i].reversed || x.curves[i].first_point != y.curves[i].first_point ||
                x.curves[i].curve.p != y.curves[i].curve.p)
                return false;
    }
    return true;
}

} // namespace

void EarlierRound::keep(const RemeshResult& res)
{
    params = res.param.params;
    candidates = res.candidates;
    if (candidates.size() != domains.size() || selections.size() != domains.size()) // the round failed before its selection
        *this = {};
}

std::vector<int> EarlierRound::match(const std::vector<RegionDomain>& now) const
{
    std::vector<int> earlier(now.size(), -1);
    if (domains.empty())
        return earlier;
    std::unordered_multimap<std::size_t, int> by_key;
    for (std::size_t r = 0; r < domains.size(); ++r)
        by_key.emplace(domain_key(domains[r]), static_cast<int>(r));
    std::vector<char> taken(domains.size(), 0);
    for (std::size_t r = 0; r < now.size(); ++r) {
        const auto [first, end] = by_key.equal_range(domain_key(now[r]));
        for (auto it = first; it != end; ++it)
            if (!taken[it->second] && same_domain(domains[it->second], now[r])) {
                earlier[r] = it->second;
                taken[it->second] = 1;
                break;
            }
    }
    return earlier;
}

} // namespace remesh::detail
