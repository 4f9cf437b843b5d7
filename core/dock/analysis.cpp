#include "dock/analysis.h"

#include "common/error.h"
#include "common/threads.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <exception>
#include <mutex>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

namespace verstak::dock {

double ErrorSource::variance() const
{
    return distribution == Distribution::Normal ? (limit / 3.0) * (limit / 3.0) : limit * limit / 3.0;
}

// ---- the chain ---------------------------------------------------------------------------

MeasurementChain::MeasurementChain(const Study& study, std::size_t point, std::size_t commonPointsUsed)
    : study_(study), point_(study.points.at(point)), nominal_(toDock(study.pose, point_.drawing))
{
    const ErrorLimits& e = study.errors;
    const char* const offsetNames[] = {"Δa", "Δb", "Δc"};
    const char* const attitudeNames[] = {"Δψ", "Δϑ", "Δγ"};
    const char* const drawingNames[] = {"Δx1", "Δy1", "Δz1"};
    for (int i = 0; i < 3; ++i)
        sources_.push_back({offsetNames[i], e.offset(i), e.poseDistribution});
    for (int i = 0; i < 3; ++i)
        sources_.push_back({attitudeNames[i], e.attitude(i), e.poseDistribution});
    for (int i = 0; i < 3; ++i)
        sources_.push_back({drawingNames[i], e.drawing(i), e.drawingDistribution});
    const bool network = study.approach == Approach::Network;
    auto addSightings = [&](const std::vector<std::size_t>& stations, const std::string& suffix) {
        for (const std::size_t k : stations)
        {
            sources_.push_back({"δA " + study.stations[k].name + suffix, e.angle, e.angleDistribution});
            sources_.push_back({"δφ " + study.stations[k].name + suffix, e.angle, e.angleDistribution});
            if (network)
            {
                const char* const axes[] = {"Δx0 ", "Δy0 ", "Δz0 "};
                for (int axis = 0; axis < 3; ++axis)
                    sources_.push_back({axes[axis] + study.stations[k].name + suffix, e.station(axis),
                                        e.stationDistribution});
            }
        }
    };
    addSightings(point_.stations, "");
    tied_ = study.approach == Approach::Isolated && point_.base != 0;
    if (tied_)
    {
        for (std::size_t k = 0; k < study.stations.size(); ++k)
            if (study.stations[k].base == 0)
                referenceStations_.push_back(k);
        commonPoints_ = std::min(commonPointsUsed, study.commonPoints.size());
        for (std::size_t i = 0; i < commonPoints_; ++i)
        {
            addSightings(referenceStations_, " @ " + study.commonPoints[i].name);
            addSightings(point_.stations, " @ " + study.commonPoints[i].name);
        }
    }
}

Vec3 MeasurementChain::measure(const std::vector<std::size_t>& stations, const Vec3& target, const double*& cursor,
                               bool stationErrors) const
{
    std::vector<Ray> rays;
    rays.reserve(stations.size());
    for (const std::size_t k : stations)
    {
        const Vec3& believed = study_.stations[k].position;
        const double dA = cursor[0], dPhi = cursor[1];
        cursor += 2;
        Vec3 actual = believed;
        if (stationErrors)
        {
            actual += Vec3(cursor[0], cursor[1], cursor[2]);
            cursor += 3;
        }
        SightAngles read = sightAngles(actual, target);
        read.azimuth += dA;
        read.elevation += dPhi;
        rays.push_back({believed, sightDirection(read)});
    }
    const auto hit = intersect(rays);
    if (!hit)
        throw NumericError("point '" + point_.name + "': the lines of sight became parallel under the errors");
    return hit->point;
}

Vec3 MeasurementChain::evaluate(const double* errors) const
{
    Pose pose = study_.pose;
    pose.offset += Vec3(errors[0], errors[1], errors[2]);
    pose.yaw += errors[3];
    pose.pitch += errors[4];
    pose.roll += errors[5];
    const Vec3 actual = toDock(pose, point_.drawing + Vec3(errors[6], errors[7], errors[8]));
    const double* cursor = errors + 9;
    const bool network = study_.approach == Approach::Network;
    Vec3 measured = measure(point_.stations, actual, cursor, network);
    if (tied_)
    {
        // The base's own frame coincides with the dock frame in the simulation; the tie is
        // still estimated from the (erroneous) common-point measurements of both bases.
        std::vector<Vec3> local, reference;
        for (std::size_t i = 0; i < commonPoints_; ++i)
        {
            const Vec3& mark = study_.commonPoints[i].position;
            reference.push_back(measure(referenceStations_, mark, cursor, false));
            local.push_back(measure(point_.stations, mark, cursor, false));
        }
        const auto tie = fitSimilarity(local, reference);
        if (!tie)
            throw NumericError("point '" + point_.name + "': the common points do not determine the Helmert tie");
        measured = tie->apply(measured);
    }
    return measured - nominal_;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> MeasurementChain::jacobian() const
{
    const std::size_t n = sources_.size();
    Eigen::Matrix<double, 3, Eigen::Dynamic> J = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, static_cast<Eigen::Index>(n));
    std::vector<double> errors(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const double step = 1e-3 * sources_[i].limit;
        if (!(step > 0.0))
            continue;
        errors[i] = step;
        const Vec3 plus = evaluate(errors.data());
        errors[i] = -step;
        const Vec3 minus = evaluate(errors.data());
        errors[i] = 0.0;
        J.col(static_cast<Eigen::Index>(i)) = (plus - minus) / (2.0 * step);
    }
    return J;
}

// ---- (1) worst case, (2) linear ------------------------------------------------------------

WorstCase worstCase(const Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian, const std::vector<ErrorSource>& sources)
{
    std::vector<Vec3> terms; // each term of (7) at its passport limit
    for (std::size_t i = 0; i < sources.size(); ++i)
        if (sources[i].limit > 0.0)
            terms.push_back(jacobian.col(static_cast<Eigen::Index>(i)) * sources[i].limit);
    WorstCase result;
    result.terms = terms.size();
    if (terms.empty())
        return result;
    if (terms.size() <= 20)
    {
        // All sign combinations in Gray-code order: one term flips per step.
        Vec3 sum = Vec3::Zero();
        for (const Vec3& t : terms)
            sum -= t;
        std::vector<bool> positive(terms.size(), false);
        result.min = result.max = sum;
        const std::uint64_t combinations = std::uint64_t{1} << terms.size();
        for (std::uint64_t step = 1; step < combinations; ++step)
        {
            const std::size_t flip = static_cast<std::size_t>(std::countr_zero(step));
            sum += (positive[flip] ? -2.0 : 2.0) * terms[flip];
            positive[flip] = !positive[flip];
            result.min = result.min.cwiseMin(sum);
            result.max = result.max.cwiseMax(sum);
        }
        result.enumerated = true;
    }
    else
    {
        // Too many terms to enumerate: the extremes of a linear form over the sign box are
        // ±Σ|term| per axis, attained by choosing each sign to match.
        Vec3 range = Vec3::Zero();
        for (const Vec3& t : terms)
            range += t.cwiseAbs();
        result.min = -range;
        result.max = range;
    }
    return result;
}

LinearPropagation propagate(const Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobian,
                            const std::vector<ErrorSource>& sources)
{
    Eigen::VectorXd variances(static_cast<Eigen::Index>(sources.size()));
    for (std::size_t i = 0; i < sources.size(); ++i)
        variances(static_cast<Eigen::Index>(i)) = sources[i].variance();
    LinearPropagation result;
    result.covariance = jacobian * variances.asDiagonal() * jacobian.transpose();
    result.covariance = 0.5 * (result.covariance + result.covariance.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(result.covariance);
    result.semiAxes = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    result.axes = eigen.eigenvectors();
    return result;
}

// ---- (3) Monte Carlo -----------------------------------------------------------------------

namespace {

struct Summary
{
    Vec3 mean, std, low, high;
};

/// JCGM 101 §7.7.2: q = pM (rounded), r = (M − q)/2, interval [y_(r), y_(r+q)] (1-based).
std::pair<double, double> coverageInterval(std::vector<double>& values, double coverage)
{
    const long long M = static_cast<long long>(values.size());
    const long long q = static_cast<long long>(std::floor(coverage * static_cast<double>(M) + 0.5));
    const long long r = std::max<long long>(1, (M - q + 1) / 2);
    const long long lowIndex = r - 1, highIndex = std::min(M - 1, r + q - 1);
    std::nth_element(values.begin(), values.begin() + lowIndex, values.end());
    const double low = values[static_cast<std::size_t>(lowIndex)];
    std::nth_element(values.begin(), values.begin() + highIndex, values.end());
    return {low, values[static_cast<std::size_t>(highIndex)]};
}

Summary summarise(const std::vector<Vec3>& trials, std::size_t from, std::size_t to, double coverage)
{
    Summary s;
    const double count = static_cast<double>(to - from);
    std::vector<double> axis(to - from);
    for (int a = 0; a < 3; ++a)
    {
        double sum = 0.0;
        for (std::size_t t = from; t < to; ++t)
            sum += trials[t](a);
        const double mean = sum / count;
        double squares = 0.0;
        for (std::size_t t = from; t < to; ++t)
        {
            const double d = trials[t](a) - mean;
            squares += d * d;
            axis[t - from] = trials[t](a);
        }
        s.mean(a) = mean;
        s.std(a) = std::sqrt(squares / std::max(1.0, count - 1.0));
        const auto [low, high] = coverageInterval(axis, coverage);
        s.low(a) = low;
        s.high(a) = high;
    }
    return s;
}

double spreadOfMeans(const std::vector<double>& values)
{
    const double h = static_cast<double>(values.size());
    double mean = 0.0;
    for (const double v : values)
        mean += v;
    mean /= h;
    double squares = 0.0;
    for (const double v : values)
        squares += (v - mean) * (v - mean);
    return std::sqrt(squares / (h * (h - 1.0))); // JCGM 101 (13): s of the average of h values
}

/// Run blocks [firstBlock, firstBlock + blocks) of trials into `trials` on `threads` threads.
void runBlocks(const MeasurementChain& chain, const MonteCarloSettings& settings, std::uint64_t stream,
               long long firstBlock, long long blocks, std::vector<Vec3>& trials, int threads,
               const Progress* progress)
{
    const auto& sources = chain.sources();
    std::atomic<long long> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&]() {
        std::vector<double> errors(sources.size());
        try
        {
            for (long long b = next++; b < blocks; b = next++)
            {
                if (progress)
                    progress->checkCancelled();
                const long long block = firstBlock + b;
                std::seed_seq seed{static_cast<std::uint32_t>(settings.seed), static_cast<std::uint32_t>(settings.seed >> 32),
                                   static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32),
                                   static_cast<std::uint32_t>(block), static_cast<std::uint32_t>(block >> 32)};
                std::mt19937_64 generator(seed);
                std::uniform_real_distribution<double> uniform(-1.0, 1.0);
                std::normal_distribution<double> normal(0.0, 1.0);
                for (long long t = 0; t < kMonteCarloBlock; ++t)
                {
                    for (std::size_t i = 0; i < sources.size(); ++i)
                    {
                        const ErrorSource& s = sources[i];
                        // Passport values are limits of error (spec): rectangular within ±limit,
                        // or normal with σ = limit/3.
                        errors[i] = s.limit == 0.0 ? 0.0
                                    : s.distribution == Distribution::Normal ? s.limit / 3.0 * normal(generator)
                                                                             : s.limit * uniform(generator);
                    }
                    const Vec3 e = chain.evaluate(errors.data());
                    if (!e.allFinite())
                        throw NumericError("Monte Carlo produced a non-finite point");
                    trials[static_cast<std::size_t>(block * kMonteCarloBlock + t)] = e;
                }
            }
        }
        catch (...)
        {
            std::lock_guard lock(failureMutex);
            if (!failure)
                failure = std::current_exception();
            next = blocks;
        }
    };
    const int count = std::max(1, std::min<int>(threads, static_cast<int>(blocks)));
    runOnThreads(count, [&](int) { worker(); }, [&] { next = blocks; });
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace

MonteCarloResult monteCarlo(const MeasurementChain& chain, const MonteCarloSettings& settings, std::uint64_t stream,
                            Progress* progress)
{
    const auto started = std::chrono::steady_clock::now();
    const int threads = resolveThreadCount(settings.threads);
    // §7.9.4: batch size M = max(J, 10⁴) with J the smallest integer ≥ 100/(1 − p),
    // rounded up to whole blocks.
    const long long J = static_cast<long long>(std::ceil(100.0 / (1.0 - settings.coverage) - 1e-9));
    const long long blocksPerBatch = (std::max(J, 10'000LL) + kMonteCarloBlock - 1) / kMonteCarloBlock;
    const long long batchSize = blocksPerBatch * kMonteCarloBlock;
    const long long maxBatches = std::max(2LL, settings.maxTrials / batchSize);

    std::vector<Vec3> trials;
    std::vector<Summary> batches;
    MonteCarloResult result;
    for (long long h = 0; h < maxBatches; ++h)
    {
        trials.resize(static_cast<std::size_t>((h + 1) * batchSize));
        runBlocks(chain, settings, stream, h * blocksPerBatch, blocksPerBatch, trials, threads, progress);
        batches.push_back(summarise(trials, static_cast<std::size_t>(h * batchSize),
                                    static_cast<std::size_t>((h + 1) * batchSize), settings.coverage));
        if (batches.size() < 2)
            continue;
        // §7.9.4 c–h: the standard deviations of the h batch values of y, u(y), y_low and
        // y_high; stable once twice each is within the numerical tolerance δ (§7.9.2).
        bool stable = true;
        for (int a = 0; a < 3; ++a)
        {
            double tolerance = 0.0;
            if (settings.tolerance)
                tolerance = *settings.tolerance;
            else
            {
                double u = 0.0;
                for (const auto& b : batches)
                    u += b.std(a);
                u /= static_cast<double>(batches.size());
                if (u > 0.0)
                    tolerance = 0.5 * std::pow(10.0, std::floor(std::log10(u)) - (settings.significantDigits - 1));
            }
            result.tolerance(a) = tolerance;
            std::vector<double> means, stds, lows, highs;
            for (const auto& b : batches)
            {
                means.push_back(b.mean(a));
                stds.push_back(b.std(a));
                lows.push_back(b.low(a));
                highs.push_back(b.high(a));
            }
            for (const auto* values : {&means, &stds, &lows, &highs})
                stable = stable && 2.0 * spreadOfMeans(*values) <= tolerance;
        }
        if (progress)
            progress->checkCancelled();
        if (stable)
        {
            result.converged = true;
            break;
        }
    }
    const Summary all = summarise(trials, 0, trials.size(), settings.coverage);
    result.mean = all.mean;
    result.std = all.std;
    result.low = all.low;
    result.high = all.high;
    result.trials = static_cast<long long>(trials.size());
    result.batches = static_cast<int>(batches.size());
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

// ---- closed forms --------------------------------------------------------------------------

Mat3 intersectionCovariance(const std::vector<Vec3>& stations, const Vec3& point, double angleVariance,
                            const Vec3& stationVariance)
{
    Mat3 normal = Mat3::Zero();
    Mat3 spread = Mat3::Zero();
    for (const Vec3& station : stations)
    {
        const Vec3 d = point - station;
        const double rho = std::hypot(d.x(), d.y());
        const double r = d.norm();
        const Vec3 u = d / r;
        const double cosA = d.x() / rho, sinA = d.y() / rho;
        const double cosPhi = rho / r, sinPhi = d.z() / r;
        const Vec3 eA(-sinA, cosA, 0.0);
        const Vec3 ePhi(-sinPhi * cosA, -sinPhi * sinA, cosPhi);
        const Mat3 projector = Mat3::Identity() - u * u.transpose();
        normal += projector;
        // ΔA, Δφ of the article move the line of sight at S by ρ·ΔA along e_A and r·Δφ
        // along e_φ; a station error ΔT moves it by −P ΔT.
        spread += angleVariance * (rho * rho * eA * eA.transpose() + r * r * ePhi * ePhi.transpose());
        spread += projector * stationVariance.asDiagonal() * projector;
    }
    const Mat3 inverse = normal.inverse();
    return inverse * spread * inverse.transpose();
}

double planeIntersectionError(double S1, double S2, double angle, double sigmaAngle)
{
    const std::vector<Vec3> stations = {Vec3(S1, 0.0, 0.0), Vec3(S2 * std::cos(angle), S2 * std::sin(angle), 0.0)};
    const Mat3 C = intersectionCovariance(stations, Vec3::Zero(), sigmaAngle * sigmaAngle, Vec3::Zero());
    return std::sqrt(C(0, 0) + C(1, 1));
}

} // namespace verstak::dock
