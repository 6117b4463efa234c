// Internal to compose/: the method on components that fit the sample spacing (pipeline.cpp, paper Sections 3-7) and what the handling of components and face counts around it (components.cpp) shares with it.
#pragma once

#include "remesh/compose/pipeline.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <string_view>

namespace remesh::detail {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Throws InvalidInput for bad options or an input the method cannot take (no faces, a diagonal out of range).
void check_remesh_options(const TriMesh& input, const RemeshOptions& options);

/// Section 3: the VSA segmentation of options (its region count chosen from the surface at options.delta when
/// options.regions is 0), or the given labels.
Segmentation segment_surface(const TriMesh& input, const RemeshOptions& options);

/// The method on a surface whose components all fit the sample spacing (Sections 3-7).
RemeshResult remesh_fitting(const TriMesh& input, const RemeshOptions& options);

/// All components: those that fit the sample spacing together, each of the others at a spacing of its own
/// (components.cpp).
RemeshResult remesh_components(const TriMesh& input, const RemeshOptions& options);

/// The largest sample spacing (mesh units) that every component of `input` fits, so that remesh_components remeshes
/// them all together: the smallest bounding-box diagonal or width of a component (components.cpp).
double widest_spacing_all_components_fit(const TriMesh& input);

/// One run at options.delta: remesh_components, or (quads_only) remesh_all_quads (components.cpp).
RemeshResult remesh_once(const TriMesh& input, const RemeshOptions& options);

/// target_faces: runs at the delta the boundary samples predict for that count (face_count.cpp).
RemeshResult remesh_to_face_count(const TriMesh& input, const RemeshOptions& options);

/// The segmentation graph's options at `spacing` (mesh units): its corner windows and arc fit tolerance.
GraphOptions graph_options(const RemeshOptions& options, double spacing);

/// The constraints' options of options.delta and experimental.paper_spacing (progress not set).
ConstraintOptions constraint_options(const RemeshOptions& options);

/// options.vsa with the run's seed and threads (regions and progress not set).
inline VsaOptions vsa_options(const RemeshOptions& options)
{
    VsaOptions vsa = options.vsa;
    vsa.seed = options.seed;
    vsa.threads = options.threads;
    return vsa;
}

/// quads_only: the mesh of remesh_components at twice the spacing, split into quads on the input (all_quads.cpp).
RemeshResult remesh_all_quads(const TriMesh& input, const RemeshOptions& options);

/// Splits res.mesh into quads whose new points lie on `input` and its sharp edges, and relaxes them there.
void split_into_quads_on_input(const TriMesh& input, const RemeshOptions& options, RemeshResult& res);

/// Serializes progress reports from worker threads.
class StageProgress {
public:
    StageProgress(const ProgressCallback& cb, std::string_view stage, int total) : cb_(cb), stage_(stage), total_(total)
    {
        report_progress(cb_, stage_, 0.0);
    }
    void step()
    {
        const int done = ++done_;
        if (!cb_)
            return;
        std::lock_guard lock(mutex_);
        cb_(stage_, total_ > 0 ? static_cast<double>(done) / total_ : 1.0);
    }

private:
    const ProgressCallback& cb_;
    std::string_view stage_;
    int total_;
    std::atomic<int> done_{0};
    std::mutex mutex_;
};

} // namespace remesh::detail
