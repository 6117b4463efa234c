// Private to remesh_subdiv: the Far topology of a cage (creases and corners from feature edges) and capture of OpenSubdiv's diagnostics.
#include "subdiv/far_topology.h"

#include "remesh/core/errors.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <opensubdiv/sdc/crease.h>
#include <opensubdiv/sdc/options.h>

#include <algorithm>
#include <mutex>
#include <set>

namespace remesh::subdiv_detail {

namespace {

std::recursive_mutex& far_mutex()
{
    static std::recursive_mutex mutex;
    return mutex;
}

/// The capture receiving Far's messages; non-null only while a FarDiagnostics is alive (under far_mutex).
FarDiagnostics*& active_capture()
{
    static FarDiagnostics* active = nullptr;
    return active;
}

} // namespace

FarDiagnostics::FarDiagnostics()
{
    far_mutex().lock();
    previous_ = active_capture();
    active_capture() = this;
    Far::SetErrorCallback(&FarDiagnostics::on_error);
    Far::SetWarningCallback(&FarDiagnostics::on_warning);
}

FarDiagnostics::~FarDiagnostics()
{
    active_capture() = previous_;
    if (!previous_) {
        Far::SetErrorCallback(nullptr);
        Far::SetWarningCallback(nullptr);
    }
    far_mutex().unlock();
}

void FarDiagnostics::on_error(Far::ErrorType type, const char* message)
{
    if (FarDiagnostics* capture = active_capture())
        capture->errors_.push_back(std::string(type == Far::FAR_RUNTIME_ERROR ? "" : "internal: ") +
                                   (message ? message : "(no message)"));
}

void FarDiagnostics::on_warning(const char* message)
{
    if (FarDiagnostics* capture = active_capture())
        capture->warnings_.emplace_back(message ? message : "(no message)");
}

void FarDiagnostics::throw_if_error(const std::string& what) const
{
    if (!errors_.empty())
        throw Error("OpenSubdiv failed " + what + ": " + errors_.front() +
                    (errors_.size() > 1 ? " (and " + std::to_string(errors_.size() - 1) + " more)" : ""));
}

SharpTags sharp_tags(const PolygonMesh& cage, const CreaseOptions& options)
{
    SharpTags tags;
    if (!options.creases)
        return tags;
    std::set<std::array<int, 2>> unique;
    for (const auto& [a, b] : cage.feature_edges)
        unique.insert({std::min(a, b), std::max(a, b)});
    std::vector<int> creases_at(cage.num_vertices(), 0);
    for (const auto& e : unique) {
        tags.creases.push_back(e);
        ++creases_at[e[0]];
        ++creases_at[e[1]];
    }
    for (std::size_t v = 0; v < creases_at.size(); ++v)
        if (creases_at[v] >= 3 || (creases_at[v] == 1 && options.corners_at_crease_ends))
            tags.corners.push_back(static_cast<int>(v));
    return tags;
}

std::unique_ptr<Far::TopologyRefiner> build_refiner(const PolygonMesh& cage, const SharpTags& tags,
                                                    const CreaseOptions& options, int levels,
                                                    const FarDiagnostics& diagnostics)
{
    std::vector<int> sizes, indices;
    sizes.reserve(cage.num_faces());
    for (const auto& face : cage.faces) {
        sizes.push_back(static_cast<int>(face.size()));
        indices.insert(indices.end(), face.begin(), face.end());
    }
    std::vector<int> crease_pairs;
    for (const auto& e : tags.creases)
        crease_pairs.insert(crease_pairs.end(), e.begin(), e.end());
    const float infinite = OpenSubdiv::Sdc::Crease::SHARPNESS_INFINITE;
    const std::vector<float> crease_weights(tags.creases.size(), infinite);
    const std::vector<float> corner_weights(tags.corners.size(), infinite);

    Far::TopologyDescriptor desc;
    desc.numVertices = static_cast<int>(cage.num_vertices());
    desc.numFaces = static_cast<int>(cage.num_faces());
    desc.numVertsPerFace = sizes.data();
    desc.vertIndicesPerFace = indices.data();
    desc.numCreases = static_cast<int>(tags.creases.size());
    desc.creaseVertexIndexPairs = crease_pairs.data();
    desc.creaseWeights = crease_weights.data();
    desc.numCorners = static_cast<int>(tags.corners.size());
    desc.cornerVertexIndices = tags.corners.data();
    desc.cornerWeights = corner_weights.data();

    OpenSubdiv::Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(options.boundary_corners ? OpenSubdiv::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER
                                                             : OpenSubdiv::Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    sdc.SetCreasingMethod(OpenSubdiv::Sdc::Options::CREASE_UNIFORM);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    std::unique_ptr<Far::TopologyRefiner> refiner(
        Factory::Create(desc, Factory::Options(OpenSubdiv::Sdc::SCHEME_CATMARK, sdc)));
    diagnostics.throw_if_error("to build the cage topology");
    if (!refiner)
        throw TopologyError("OpenSubdiv refused the cage topology");

    Far::TopologyRefiner::UniformOptions uniform(levels);
    uniform.fullTopologyInLastLevel = true;
    refiner->RefineUniform(uniform);
    diagnostics.throw_if_error("to refine the cage");
    return refiner;
}

bool all_quads(const PolygonMesh& cage)
{
    return std::all_of(cage.faces.begin(), cage.faces.end(), [](const auto& f) { return f.size() == 4; });
}

} // namespace remesh::subdiv_detail
