// Cage fitting (beyond the paper): control points solved by sparse least squares so that the Catmull-Clark limit surface and the input come close both ways, with a fold guard that keeps every quad of the cage valid.
#include "remesh/subdiv/fit.h"

#include "remesh/core/errors.h"
#include "subdiv/fold_guard.h"
#include "subdiv/point_grid.h"
#include "subdiv/stencils.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace remesh {

namespace {

using Matrix = Eigen::SparseMatrix<double>;
using Points = subdiv_detail::CagePoints;

constexpr const char* kFitStage = "cage fitting";
constexpr int kMaxSampleLevels = 5;
constexpr int kMaxPasses = 4;

void check_options(const FitOptions& options, const ClosestPointFunction& closest)
{
    if (!closest)
        throw InvalidInput("cage fitting needs a closest-point function");
    if (options.sample_levels < 1 || options.sample_levels > kMaxSampleLevels)
        throw InvalidInput("fit sample_levels must be in [1, " + std::to_string(kMaxSampleLevels) + "], got " +
                           std::to_string(options.sample_levels));
    if (options.iterations < 0)
        throw InvalidInput("fit iterations must be >= 0, got " + std::to_string(options.iterations));
    if (options.passes < 1 || options.passes > kMaxPasses)
        throw InvalidInput("fit passes must be in [1, " + std::to_string(kMaxPasses) + "], got " +
                           std::to_string(options.passes));
    if (!(options.lambda >= 0.0) || !std::isfinite(options.lambda))
        throw InvalidInput("fit lambda must be finite and >= 0, got " + std::to_string(options.lambda));
    if (!(options.tolerance >= 0.0))
        throw InvalidInput("fit tolerance must be >= 0, got " + std::to_string(options.tolerance));
    if (!(options.max_weighting >= 0.0) || !std::isfinite(options.max_weighting))
        throw InvalidInput("fit max_weighting must be finite and >= 0, got " + std::to_string(options.max_weighting));
    if (!(options.input_weight >= 0.0) || !std::isfinite(options.input_weight))
        throw InvalidInput("fit input_weight must be finite and >= 0, got " + std::to_string(options.input_weight));
    if (!(options.min_scaled_jacobian >= 0.0 && options.min_scaled_jacobian < 1.0))
        throw InvalidInput("fit min_scaled_jacobian must be in [0, 1), got " + std::to_string(options.min_scaled_jacobian));
}

/// The umbrella Laplacian of the cage's edge graph: (L P)_v = P_v - mean of P over v's neighbours.
Matrix umbrella_laplacian(const PolygonMesh& cage)
{
    std::vector<std::set<int>> neighbours(cage.num_vertices());
    for (const auto& face : cage.faces)
        for (std::size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            neighbours[a].insert(b);
            neighbours[b].insert(a);
        }
    std::vector<Eigen::Triplet<double>> entries;
    for (std::size_t v = 0; v < neighbours.size(); ++v) {
        const int row = static_cast<int>(v);
        entries.emplace_back(row, row, 1.0);
        for (int u : neighbours[v])
            entries.emplace_back(row, u, -1.0 / static_cast<double>(neighbours[v].size()));
    }
    const int n = static_cast<int>(cage.num_vertices());
    Matrix l(n, n);
    l.setFromTriplets(entries.begin(), entries.end());
    return l;
}

Points to_matrix(const std::vector<Vec3>& points)
{
    Points m(static_cast<Eigen::Index>(points.size()), 3);
    for (std::size_t i = 0; i < points.size(); ++i)
        m.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
    return m;
}

/// The closest input points of the samples, their distances, and their mean and max.
FitError project_samples(const Points& samples, const ClosestPointFunction& closest, Points& targets,
                         Eigen::VectorXd& distances)
{
    targets.resize(samples.rows(), 3);
    distances.resize(samples.rows());
    FitError error;
    for (Eigen::Index i = 0; i < samples.rows(); ++i) {
        const Vec3 s = samples.row(i).transpose();
        const Vec3 t = closest(s);
        if (!t.allFinite())
            throw InvalidInput("the closest-point function returned a non-finite point for sample " + std::to_string(i));
        targets.row(i) = t.transpose();
        distances[i] = (t - s).norm();
        error.mean += distances[i];
        error.max = std::max(error.max, distances[i]);
    }
    if (samples.rows() > 0)
        error.mean /= static_cast<double>(samples.rows());
    return error;
}

/// The unit normals of the quads of the sample mesh around each sample (CSR: first[i] .. first[i + 1]).
struct IncidentNormals {
    std::vector<int> first;
    std::vector<Vec3> normals;
};

IncidentNormals incident_normals(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& faces)
{
    IncidentNormals r;
    r.first.assign(points.size() + 1, 0);
    for (const auto& f : faces)
        for (int v : f)
            ++r.first[v + 1];
    for (std::size_t i = 0; i < points.size(); ++i)
        r.first[i + 1] += r.first[i];
    r.normals.assign(r.first.back(), Vec3::Zero());
    std::vector<int> filled(r.first.begin(), r.first.end() - 1);
    for (const auto& f : faces) {
        // The quad's normal: the cross product of its diagonals.
        const Vec3 n = (points[f[2]] - points[f[0]]).cross(points[f[3]] - points[f[1]]);
        const double l = n.norm();
        for (int v : f)
            r.normals[filled[v]++] = l > 0.0 ? Vec3(n / l) : Vec3::Zero();
    }
    return r;
}

/// The input side: for every input sample its nearest limit sample and, as its target, its foot on the
/// normal line of that sample through the plane of the sample's quad that passes closest to it (so the
/// pull moves the limit surface across, not along, itself, and a crease sample is judged by the side the
/// input point lies on). The distance of an input sample is the one to that plane. Fills the input-side errors.
void pull_targets(const Points& samples, const std::vector<std::array<int, 4>>& faces, std::span<const Vec3> input,
                  std::vector<int>& nearest, Points& targets, Eigen::VectorXd& distances, FitError& error)
{
    const auto n = static_cast<Eigen::Index>(input.size());
    nearest.assign(input.size(), -1);
    targets.resize(n, 3);
    distances.resize(n);
    if (input.empty() || samples.rows() == 0)
        return;
    std::vector<Vec3> points(static_cast<std::size_t>(samples.rows()));
    Vec3 lo = samples.row(0).transpose(), hi = lo;
    for (Eigen::Index i = 0; i < samples.rows(); ++i) {
        points[i] = samples.row(i).transpose();
        lo = lo.cwiseMin(points[i]);
        hi = hi.cwiseMax(points[i]);
    }
    const IncidentNormals around = incident_normals(points, faces);
    // Points on a surface in a box of diagonal d are about d * sqrt(2 / n) apart: cells of twice that.
    const double diag = (hi - lo).norm();
    const double cell = diag > 0 ? 2.0 * diag * std::sqrt(2.0 / static_cast<double>(points.size())) : 1.0;
    const subdiv_detail::PointGrid grid(points, cell);
    for (Eigen::Index q = 0; q < n; ++q) {
        const Vec3& p = input[static_cast<std::size_t>(q)];
        const int i = grid.nearest(p);
        nearest[static_cast<std::size_t>(q)] = i;
        const Vec3 offset = p - points[i];
        Vec3 step = offset; // without a quad normal: the point itself
        for (int k = around.first[i]; k < around.first[i + 1]; ++k) {
            const Vec3& normal = around.normals[k];
            if (normal.squaredNorm() > 0.0 && (k == around.first[i] || std::abs(normal.dot(offset)) < step.norm()))
                step = normal * normal.dot(offset);
        }
        targets.row(q) = (points[i] + step).transpose();
        distances[q] = step.norm();
        error.input_mean += distances[q];
        error.input_max = std::max(error.input_max, distances[q]);
    }
    error.input_mean /= static_cast<double>(input.size());
}

/// Weights that grow with the distance, towards a smaller maximum: 1 + (distance / mean)^exponent
/// (recomputed from the current distances each time, so they do not run away); 1 without reweighting.
void reweight(Eigen::VectorXd& weights, const Eigen::VectorXd& distances, double exponent)
{
    weights = Eigen::VectorXd::Ones(distances.size());
    if (exponent <= 0.0 || distances.size() == 0)
        return;
    const double mean = distances.mean();
    if (!(mean > 0.0))
        return;
    for (Eigen::Index i = 0; i < weights.size(); ++i)
        weights[i] += std::pow(distances[i] / mean, exponent);
}

/// The weighted least-squares problem min sum_i w_i |A_i P - T_i|^2 + f |L D|^2 + D^T S D of the
/// displacement D = P - P_cage, with the shape term S of the fold guard (zero without it).
class CageFitter {
public:
    CageFitter(Matrix stencils, const Matrix& laplacian, const Points& cage_points, double lambda)
        : a_(std::move(stencils)), at_(a_.transpose()), ltl_(Matrix(laplacian.transpose()) * laplacian),
          cage_points_(cage_points)
    {
        // Scale the fairness weight by the sample count per control point so lambda does not depend on it.
        fairness_ = lambda * samples_per_control_point();
        fairness_rhs_ = fairness_ * (ltl_ * cage_points);
    }

    Points samples(const Points& controls) const { return a_ * controls; }
    Eigen::Index num_samples() const { return a_.rows(); }
    double samples_per_control_point() const { return static_cast<double>(a_.rows()) / static_cast<double>(a_.cols()); }

    /// Measures the displacement of the fairness and shape terms from `points` from now on.
    void anchor(const Points& points)
    {
        cage_points_ = points;
        fairness_rhs_ = fairness_ * (ltl_ * points);
    }

    /// Sets the per-sample weights (> 0) and targets of the following solves.
    void set_data(const Eigen::VectorXd& weights, const Points& targets)
    {
        data_ = Matrix(at_ * weights.asDiagonal() * a_) + fairness_ * ltl_;
        data_rhs_ = at_ * (weights.asDiagonal() * targets) + fairness_rhs_;
    }

    /// The control points for the data of set_data() and the shape term `shape`.
    Points solve(const Matrix& shape)
    {
        const Matrix normal = data_ + shape;
        if (!analyzed_) {
            solver_.analyzePattern(normal);
            analyzed_ = true;
        }
        solver_.factorize(normal);
        if (solver_.info() != Eigen::Success)
            throw SolverFailure("cage fitting: the least-squares normal equations could not be factored");
        const Points rhs = data_rhs_ + shape * cage_points_;
        Points p = solver_.solve(rhs);
        if (solver_.info() != Eigen::Success || !p.allFinite())
            throw SolverFailure("cage fitting: the least-squares solve failed");
        return p;
    }

private:
    Matrix a_, at_, ltl_, data_;
    Points cage_points_, fairness_rhs_, data_rhs_;
    double fairness_ = 0.0;
    Eigen::SimplicialLDLT<Matrix> solver_;
    bool analyzed_ = false;
};

/// The fold guard (beyond the paper): every quad keeps its scaled Jacobian at or above its floor,
/// min(options.min_scaled_jacobian, half its value in the unfitted cage; one and a half times that value when
/// it is negative), and does not turn over (subdiv_detail::FaceLimits). A quad that a solve takes beyond
/// gets a shape term that holds its shape (it moves as a translation), growing (up to a cap) with each
/// solve that still does; whatever a few solves leave beyond, the step from the last valid points stops short of
/// (subdiv_detail::step_without_folds).
class FoldGuard {
public:
    FoldGuard(const PolygonMesh& cage, const Points& cage_points, const FitOptions& options, double scale)
        : faces_(cage.faces), weights_(cage.faces.size(), 0.0), enabled_(options.prevent_folds),
          initial_weight_(kInitialShapeWeight * scale), num_vertices_(static_cast<int>(cage.num_vertices()))
    {
        limits_ = subdiv_detail::face_limits(cage_points, faces_, options.min_scaled_jacobian);
        shape_ = subdiv_detail::shape_matrix(faces_, weights_, num_vertices_);
    }

    /// The next control points after `previous` (valid) for the fitter's current data.
    Points step(CageFitter& fitter, const Points& previous)
    {
        Points p = fitter.solve(shape_);
        if (!enabled_)
            return p;
        for (int round = 0; round < kShapeRounds; ++round) {
            const std::vector<int> beyond = subdiv_detail::faces_beyond(p, faces_, limits_);
            if (beyond.empty())
                return p;
            for (int f : beyond) {
                stiffened_ += weights_[f] == 0.0;
                weights_[f] = weights_[f] == 0.0 ? initial_weight_
                                                 : std::min(weights_[f] * kShapeGrowth, initial_weight_ * kMaxShapeGrowth);
            }
            shape_ = subdiv_detail::shape_matrix(faces_, weights_, num_vertices_);
            p = fitter.solve(shape_);
        }
        int held = 0;
        p = subdiv_detail::step_without_folds(previous, p, faces_, limits_, held);
        held_back_ += held;
        return p;
    }

    /// Drops the shape terms (for a pass that measures displacements from a new cage).
    void relax()
    {
        std::fill(weights_.begin(), weights_.end(), 0.0);
        shape_ = subdiv_detail::shape_matrix(faces_, weights_, num_vertices_);
    }

    int stiffened_faces() const { return stiffened_; }
    int held_back_vertices() const { return held_back_; }

private:
    static constexpr double kInitialShapeWeight = 0.1; // times the samples per control point
    static constexpr double kShapeGrowth = 3.0;        // per solve that leaves the quad beyond its limits
    static constexpr double kMaxShapeGrowth = 1e4;     // the largest weight, times the initial one
    static constexpr int kShapeRounds = 6;             // solves per iteration before the step is cut short

    std::vector<std::vector<int>> faces_;
    subdiv_detail::FaceLimits limits_;
    std::vector<double> weights_;
    bool enabled_;
    double initial_weight_;
    int num_vertices_;
    Matrix shape_;
    int stiffened_ = 0, held_back_ = 0;
};

/// The smallest scaled Jacobian of the quads of a cage and how many are <= 0.
CageShape cage_shape(const PolygonMesh& cage, const Points& points)
{
    CageShape shape;
    for (const auto& face : cage.faces) {
        if (face.size() != 4)
            continue;
        const double sj = subdiv_detail::face_scaled_jacobian(points, face);
        shape.min_scaled_jacobian = std::min(shape.min_scaled_jacobian, sj);
        shape.folded_quads += !(sj > 0.0);
    }
    return shape;
}

/// The data of one fit: the samples on both sides, their weights, and the next solve's weights and targets.
class FitState {
public:
    FitState(const CageFitter& fitter, std::vector<std::array<int, 4>> faces, const ClosestPointFunction& closest,
             std::span<const Vec3> input, const FitOptions& options)
        : fitter_(fitter), faces_(std::move(faces)), closest_(closest), input_(input), options_(options),
          exponent_(options.max_weighting)
    {
    }

    /// The reweighting exponent of the following measure() calls (options.max_weighting at first).
    void set_exponent(double exponent) { exponent_ = exponent; }

    /// The errors of the samples of `controls`; prepares the weights and targets of the next solve.
    FitError measure(const Points& controls)
    {
        const Points samples = fitter_.samples(controls);
        Eigen::VectorXd limit_distance, input_distance;
        std::vector<int> nearest;
        Points pulled;
        FitError error = project_samples(samples, closest_, targets_, limit_distance);
        if (!input_.empty())
            pull_targets(samples, faces_, input_, nearest, pulled, input_distance, error);
        reweight(limit_weight_, limit_distance, exponent_);
        reweight(input_weight_, input_distance, exponent_);
        weights_ = limit_weight_;
        targets_ = (targets_.array().colwise() * weights_.array()).matrix();
        // The input samples' total weight is input_weight times the limit samples' count.
        const double w = input_.empty() ? 0.0
                                        : options_.input_weight * static_cast<double>(samples.rows()) /
                                              static_cast<double>(input_.size());
        for (std::size_t q = 0; q < input_.size(); ++q) {
            const double wq = w * input_weight_[static_cast<Eigen::Index>(q)];
            weights_[nearest[q]] += wq;
            targets_.row(nearest[q]) += wq * pulled.row(static_cast<Eigen::Index>(q));
        }
        targets_ = (targets_.array().colwise() / weights_.array()).matrix();
        return error;
    }

    const Eigen::VectorXd& weights() const { return weights_; }
    const Points& targets() const { return targets_; }

private:
    const CageFitter& fitter_;
    std::vector<std::array<int, 4>> faces_;
    const ClosestPointFunction& closest_;
    std::span<const Vec3> input_;
    const FitOptions& options_;
    double exponent_;
    Eigen::VectorXd limit_weight_, input_weight_, weights_;
    Points targets_;
};

/// What the fit minimizes: the sum of the two mean distances, or with reweighting the larger maximum.
double score(const FitError& e, const FitOptions& o)
{
    return o.max_weighting > 0.0 ? std::max(e.max, e.input_max) : e.mean + e.input_mean;
}

/// The rounds of pass `pass` of a fit: the first pass, which does most of the work, takes 3/5 of
/// options.iterations (rounded up; all of them when it is the only pass), the others share the rest evenly.
int pass_rounds(const FitOptions& options, int pass)
{
    if (options.passes == 1)
        return options.iterations;
    const int first = (3 * options.iterations + 4) / 5, later = options.passes - 1;
    if (pass == 0)
        return first;
    return (options.iterations - first + later - pass) / later;
}

/// One pass of project / solve rounds from `best` (valid), pass_rounds() at most; keeps in `best` and
/// result.after the iterate of the best score. Stops when two rounds in a row improve the best score by less
/// than the tolerance (with reweighting the score is a maximum, which does not fall every round).
void run_pass(CageFitter& fitter, FoldGuard& guard, FitState& state, const FitOptions& options, int pass,
              FitResult& result, Points& best)
{
    const int rounds = pass_rounds(options, pass);
    const double total = std::max(1, options.iterations);
    Points current = best;
    int stalled = 0;
    for (int it = 0; it < rounds && stalled < 2; ++it) {
        fitter.set_data(state.weights(), state.targets());
        current = guard.step(fitter, current);
        const FitError error = state.measure(current);
        result.history.push_back(error);
        ++result.iterations;
        const double best_score = score(result.after, options), now = score(error, options);
        stalled = now < best_score * (1.0 - options.tolerance) ? 0 : stalled + 1;
        if (now < best_score) {
            result.after = error;
            best = current;
        }
        report_progress(options.progress, kFitStage, std::min(1.0, result.iterations / total));
    }
}

} // namespace

FitResult fit_cage(const PolygonMesh& cage, const ClosestPointFunction& closest_point_on_input, const FitOptions& options)
{
    return fit_cage(cage, closest_point_on_input, std::span<const Vec3>{}, options);
}

FitResult fit_cage(const PolygonMesh& cage, const ClosestPointFunction& closest_point_on_input,
                   std::span<const Vec3> input_samples, const FitOptions& options)
{
    check_options(options, closest_point_on_input);
    validate_cage(cage);
    for (std::size_t i = 0; i < input_samples.size(); ++i)
        if (!input_samples[i].allFinite())
            throw InvalidInput("cage fitting: input sample " + std::to_string(i) + " is not finite");
    report_progress(options.progress, kFitStage, 0.0);

    const Points cage_points = to_matrix(cage.points);
    std::vector<std::array<int, 4>> sample_faces;
    CageFitter fitter(subdiv_detail::limit_stencil_matrix(cage, options.sharp, options.sample_levels, &sample_faces),
                      umbrella_laplacian(cage), cage_points, options.lambda);
    FoldGuard guard(cage, cage_points, options, fitter.samples_per_control_point());
    FitResult result;
    result.samples = static_cast<int>(fitter.num_samples());
    FitState state(fitter, std::move(sample_faces), closest_point_on_input, input_samples, options);
    Points best = cage_points;
    result.before = result.after = state.measure(cage_points);
    for (int pass = 0; pass < options.passes; ++pass) {
        if (pass > 0) { // from the best cage so far, its displacements measured from it, reweighted harder
            fitter.anchor(best);
            guard.relax();
            state.set_exponent(options.max_weighting * std::pow(2.0, pass));
            state.measure(best);
        }
        run_pass(fitter, guard, state, options, pass, result, best);
    }
    result.shape_before = cage_shape(cage, cage_points);
    result.shape_after = cage_shape(cage, best);
    result.stiffened_faces = guard.stiffened_faces();
    result.held_back_vertices = guard.held_back_vertices();

    result.cage = cage;
    for (std::size_t v = 0; v < cage.num_vertices(); ++v)
        result.cage.points[v] = best.row(static_cast<Eigen::Index>(v)).transpose();
    result.cage.normals.clear(); // the cage's normals no longer match its moved points
    report_progress(options.progress, kFitStage, 1.0);
    return result;
}

std::vector<Vec3> surface_points(const PolygonMesh& mesh)
{
    std::vector<Vec3> points = mesh.points;
    points.reserve(mesh.points.size() + mesh.faces.size());
    const int n = static_cast<int>(mesh.points.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        Vec3 c = Vec3::Zero();
        for (int v : mesh.faces[f]) {
            if (v < 0 || v >= n)
                throw InvalidInput("surface points: face " + std::to_string(f) + " uses vertex index " +
                                   std::to_string(v) + ", out of range [0, " + std::to_string(n) + ")");
            c += mesh.points[v];
        }
        if (!mesh.faces[f].empty())
            points.push_back(c / static_cast<double>(mesh.faces[f].size()));
    }
    return points;
}

} // namespace remesh
