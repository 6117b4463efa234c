// Cage fitting: control points solved by sparse least squares so that the Catmull-Clark limit samples reach their closest input points.
#include "remesh/subdiv/fit.h"

#include "remesh/core/errors.h"
#include "subdiv/stencils.h"

#include <Eigen/SparseCholesky>

#include <cmath>
#include <set>

namespace remesh {

namespace {

using Matrix = Eigen::SparseMatrix<double>;
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3>;

constexpr const char* kStage = "cage fitting";
constexpr int kMaxSampleLevels = 5;

void check_options(const FitOptions& options, const ClosestPointFunction& closest)
{
    if (!closest)
        throw InvalidInput("cage fitting needs a closest-point function");
    if (options.sample_levels < 1 || options.sample_levels > kMaxSampleLevels)
        throw InvalidInput("fit sample_levels must be in [1, " + std::to_string(kMaxSampleLevels) + "], got " +
                           std::to_string(options.sample_levels));
    if (options.iterations < 0)
        throw InvalidInput("fit iterations must be >= 0, got " + std::to_string(options.iterations));
    if (!(options.lambda >= 0.0) || !std::isfinite(options.lambda))
        throw InvalidInput("fit lambda must be finite and >= 0, got " + std::to_string(options.lambda));
    if (!(options.tolerance >= 0.0))
        throw InvalidInput("fit tolerance must be >= 0, got " + std::to_string(options.tolerance));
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

/// The closest input points of the samples, and the mean and max sample distance to them.
FitError project_samples(const Points& samples, const ClosestPointFunction& closest, Points& targets)
{
    targets.resize(samples.rows(), 3);
    FitError error;
    for (Eigen::Index i = 0; i < samples.rows(); ++i) {
        const Vec3 s = samples.row(i).transpose();
        const Vec3 t = closest(s);
        if (!t.allFinite())
            throw InvalidInput("the closest-point function returned a non-finite point for sample " + std::to_string(i));
        targets.row(i) = t.transpose();
        const double d = (t - s).norm();
        error.mean += d;
        error.max = std::max(error.max, d);
    }
    if (samples.rows() > 0)
        error.mean /= static_cast<double>(samples.rows());
    return error;
}

/// The least-squares problem min |A P - T|^2 + w |L (P - P_cage)|^2, its normal matrix factored once.
class CageFitter {
public:
    CageFitter(Matrix stencils, const Matrix& laplacian, const Points& cage_points, double lambda)
        : a_(std::move(stencils)), at_(a_.transpose())
    {
        // Scale the fairness weight by the sample count per control point so lambda does not depend on it.
        const double w = lambda * static_cast<double>(a_.rows()) / static_cast<double>(a_.cols());
        const Matrix ltl = Matrix(laplacian.transpose()) * laplacian;
        const Matrix normal = Matrix(at_ * a_) + w * ltl;
        fairness_rhs_ = w * (ltl * cage_points);
        solver_.compute(normal);
        if (solver_.info() != Eigen::Success)
            throw SolverFailure("cage fitting: the least-squares normal equations could not be factored");
    }

    Points samples(const Points& controls) const { return a_ * controls; }

    Points solve(const Points& targets) const
    {
        const Points rhs = at_ * targets + fairness_rhs_;
        Points p = solver_.solve(rhs);
        if (solver_.info() != Eigen::Success || !p.allFinite())
            throw SolverFailure("cage fitting: the least-squares solve failed");
        return p;
    }

private:
    Matrix a_, at_;
    Points fairness_rhs_;
    Eigen::SimplicialLDLT<Matrix> solver_;
};

} // namespace

FitResult fit_cage(const PolygonMesh& cage, const ClosestPointFunction& closest_point_on_input, const FitOptions& options)
{
    check_options(options, closest_point_on_input);
    validate_cage(cage);
    report_progress(options.progress, kStage, 0.0);

    const Points cage_points = to_matrix(cage.points);
    const CageFitter fitter(subdiv_detail::limit_stencil_matrix(cage, options.sharp, options.sample_levels),
                            umbrella_laplacian(cage), cage_points, options.lambda);
    FitResult result;
    Points targets, best = cage_points;
    const Points first_samples = fitter.samples(cage_points);
    result.samples = static_cast<int>(first_samples.rows());
    result.before = result.after = project_samples(first_samples, closest_point_on_input, targets);

    FitError previous = result.before;
    for (int it = 0; it < options.iterations; ++it) {
        const Points controls = fitter.solve(targets);
        const FitError error = project_samples(fitter.samples(controls), closest_point_on_input, targets);
        result.history.push_back(error);
        result.iterations = it + 1;
        if (error.mean < result.after.mean) {
            result.after = error;
            best = controls;
        }
        report_progress(options.progress, kStage, static_cast<double>(it + 1) / options.iterations);
        if (previous.mean - error.mean <= options.tolerance * previous.mean)
            break;
        previous = error;
    }

    result.cage = cage;
    for (std::size_t v = 0; v < cage.num_vertices(); ++v)
        result.cage.points[v] = best.row(static_cast<Eigen::Index>(v)).transpose();
    result.cage.normals.clear(); // the cage's normals no longer match its moved points
    report_progress(options.progress, kStage, 1.0);
    return result;
}

} // namespace remesh
