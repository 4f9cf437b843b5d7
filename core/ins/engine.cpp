#include "ins/engine.h"

#include "common/error.h"
#include "ins/earth.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <random>

namespace verstak::ins {

namespace {

using Clock = std::chrono::steady_clock;

double elapsedNs(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double, std::nano>(b - a).count();
}

template <class Model>
typename Model::State initialSigma(const Model& model, const InitialErrors& s)
{
    if constexpr (Model::N == ChannelModel::N)
        return model.initialSigma(s.velocity, s.tilt);
    else
        return model.initialSigma(s.velocity, s.tilt, s.azimuth);
}

template <class Model>
typename Model::State trueInitialState(const Study& study, const Model& filterModel, std::uint64_t seed)
{
    typename Model::State x = Model::State::Zero();
    if (study.drawInitialErrors)
    {
        std::mt19937_64 random(seed ^ 0x9e3779b97f4a7c15ULL);
        std::normal_distribution<double> normal(0.0, 1.0);
        const typename Model::State sigma = initialSigma(filterModel, study.filterSigma);
        for (int i = 0; i < Model::N; ++i)
            x(i) = sigma(i) * normal(random);
        return x;
    }
    const InitialErrors& e = study.initialErrors;
    if constexpr (Model::N == ChannelModel::N)
        x << e.velocity, e.tilt, 0.0, study.simulation.truth.accelBias;
    else
        x << e.velocity, e.velocity, e.tilt, e.tilt, e.azimuth, 0.0, 0.0, 0.0;
    return x;
}

/// eᵀ P⁻¹ e over the states the filter is uncertain about (P_ii > 0).
template <int N>
double normalisedError(const Eigen::Matrix<double, N, 1>& e, const Eigen::Matrix<double, N, N>& P, int& dof)
{
    std::vector<int> used;
    for (int i = 0; i < N; ++i)
        if (P(i, i) > 1e-300)
            used.push_back(i);
    dof = static_cast<int>(used.size());
    Eigen::MatrixXd Ps(dof, dof);
    Eigen::VectorXd es(dof);
    for (int a = 0; a < dof; ++a)
    {
        es(a) = e(used[static_cast<std::size_t>(a)]);
        for (int b = 0; b < dof; ++b)
            Ps(a, b) = P(used[static_cast<std::size_t>(a)], used[static_cast<std::size_t>(b)]);
    }
    return es.dot(Ps.ldlt().solve(es));
}

template <class Model>
Json runEstimators(const Study& study, int run, bool full, Progress& progress)
{
    constexpr int N = Model::N, M = Model::M;
    Model truthModel, filterModel;
    truthModel.grade = study.simulation.truth;
    filterModel.grade = study.filterGrade;
    const std::uint64_t seed = study.simulation.seed + static_cast<std::uint64_t>(run);
    const typename Model::State x0 = trueInitialState(study, filterModel, seed);
    const Simulation<Model> sim = simulate(truthModel, study.simulation, x0, seed);
    const std::size_t steps = sim.truth.size() - 1;
    const double T = sim.step;
    const std::size_t decimation =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(1.0 / (study.outputRate * T))));
    const double overhead = clockOverheadNs();
    const auto ids = Model::stateIds();

    Json record;
    record["run"] = run;
    if (full)
    {
        Json time = Json::array(), east = Json::array(), north = Json::array();
        Json truth = Json::object();
        for (std::size_t k = 0; k <= steps; k += decimation)
        {
            time.push_back(sim.trajectory[k].t);
            east.push_back(sim.trajectory[k].east);
            north.push_back(sim.trajectory[k].north);
            for (int i = 0; i < N; ++i)
                truth[ids[static_cast<std::size_t>(i)]].push_back(sim.truth[k](i));
        }
        record["time_s"] = time;
        record["truth"] = truth;
        record["track"] = {{"east_m", east}, {"north_m", north}};
        Json epochs = Json::array();
        for (const auto& m : sim.measurements)
            epochs.push_back(sim.trajectory[m.step].t);
        record["gnss_epochs_s"] = epochs;
    }

    typename Model::State P0diag = initialSigma(filterModel, study.filterSigma).cwiseAbs2();
    const typename Model::Matrix P0 = P0diag.asDiagonal();
    const Eigen::Matrix<double, M, M> R =
        Eigen::Matrix<double, M, M>::Identity() * study.filterVelocityNoise * study.filterVelocityNoise;
    const double aidingPeriod = study.simulation.gnss.period > 0.0 ? study.simulation.gnss.period : 1.0;
    const double totalRuns = static_cast<double>(study.monteCarloRuns);
    const double estimatorsCount = static_cast<double>(study.estimators.size());

    Json estimators = Json::array();
    for (std::size_t e = 0; e < study.estimators.size(); ++e)
    {
        const EstimatorSpec& spec = study.estimators[e];
        Filter<Model> filter(filterModel, spec, study.discretisation, Model::State::Zero(), P0, R, aidingPeriod);
        Json out;
        out["id"] = estimatorId(spec.kind);
        Json estimate = Json::object(), sigma = Json::object(), mode = Json::array();
        Json epochT = Json::array(), innovation = Json::object(), bound = Json::object(), nisSeries = Json::array(),
             neesSeries = Json::array();
        Eigen::Matrix<double, N, 1> errorSquares = Eigen::Matrix<double, N, 1>::Zero(),
                                    truthSquares = Eigen::Matrix<double, N, 1>::Zero();
        double predictNs = 0.0, updateNs = 0.0, rebuildNs = 0.0, nisSum = 0.0, neesSum = 0.0;
        std::size_t predictions = 0, updates = 0, nisInside = 0, neesInside = 0;
        std::size_t nextMeasurement = 0;
        int neesDof = N, boundsDof = -1;
        const std::array<double, 2> nisBounds = {chiSquareQuantile(M, 0.025), chiSquareQuantile(M, 0.975)};
        std::array<double, 2> neesBounds{};
        const auto started = Clock::now();
        for (std::size_t k = 0; k <= steps; ++k)
        {
            const double t = static_cast<double>(k) * T;
            if (k > 0)
            {
                const auto a = Clock::now();
                filter.predict(sim.context[k - 1], T, t);
                const auto b = Clock::now();
                predictNs += elapsedNs(a, b) - overhead;
                ++predictions;
            }
            if (nextMeasurement < sim.measurements.size() && sim.measurements[nextMeasurement].step == k)
            {
                const auto a = Clock::now();
                const auto r = filter.update(sim.measurements[nextMeasurement].z, t);
                const auto b = Clock::now();
                updateNs += elapsedNs(a, b) - overhead - filter.lastRebuildNanoseconds();
                rebuildNs += filter.lastRebuildNanoseconds();
                ++updates;
                ++nextMeasurement;
                const typename Model::State err = sim.truth[k] - filter.estimate();
                const double nees = normalisedError<N>(err, filter.P(), neesDof);
                nisSum += r.nis;
                neesSum += nees;
                if (neesDof != boundsDof)
                {
                    boundsDof = neesDof;
                    neesBounds = {chiSquareQuantile(neesDof, 0.025), chiSquareQuantile(neesDof, 0.975)};
                }
                nisInside += r.nis >= nisBounds[0] && r.nis <= nisBounds[1];
                neesInside += nees >= neesBounds[0] && nees <= neesBounds[1];
                nisSeries.push_back(r.nis);
                neesSeries.push_back(nees);
                if (full)
                {
                    epochT.push_back(t);
                    for (int j = 0; j < M; ++j)
                    {
                        innovation[ids[static_cast<std::size_t>(j)]].push_back(r.innovation(j));
                        bound[ids[static_cast<std::size_t>(j)]].push_back(3.0 * std::sqrt(r.S(j, j)));
                    }
                }
            }
            const typename Model::State estimateNow = filter.estimate();
            const typename Model::State err = sim.truth[k] - estimateNow;
            errorSquares += err.cwiseAbs2();
            truthSquares += sim.truth[k].cwiseAbs2();
            if (full && k % decimation == 0)
            {
                for (int i = 0; i < N; ++i)
                {
                    estimate[ids[static_cast<std::size_t>(i)]].push_back(estimateNow(i));
                    sigma[ids[static_cast<std::size_t>(i)]].push_back(std::sqrt(std::max(0.0, filter.P()(i, i))));
                }
                mode.push_back(filter.mode());
            }
            if (k % 2000 == 0)
                progress.report((run + (static_cast<double>(e) + static_cast<double>(k) / steps) / estimatorsCount) /
                                    totalRuns,
                                estimatorLabel(spec.kind) + ", run " + std::to_string(run + 1));
        }
        const double totalMs = elapsedNs(started, Clock::now()) * 1e-6;
        const double samples = static_cast<double>(steps + 1);
        Json rms = Json::object();
        double measuredError = 0.0, measuredTruth = 0.0;
        for (int i = 0; i < N; ++i)
            rms[ids[static_cast<std::size_t>(i)]] = std::sqrt(errorSquares(i) / samples);
        for (int j = 0; j < M; ++j)
        {
            measuredError += errorSquares(j);
            measuredTruth += truthSquares(j);
        }
        Json metrics;
        metrics["rms_error"] = rms;
        metrics["rms_velocity_error_mps"] = std::sqrt(measuredError / (samples * M));
        metrics["rms_velocity_truth_mps"] = std::sqrt(measuredTruth / (samples * M));
        metrics["correction_accuracy_pct"] =
            measuredTruth > 0.0 ? 100.0 * (1.0 - std::sqrt(measuredError / measuredTruth)) : 0.0;
        metrics["divergence_events"] = filter.divergenceEvents().size();
        metrics["updates"] = updates;
        metrics["predictions"] = predictions;
        metrics["anis"] = updates ? nisSum / updates : 0.0;
        metrics["anees"] = updates ? neesSum / updates : 0.0;
        metrics["nees_dof"] = neesDof;
        metrics["nis_inside_95_pct"] = updates ? 100.0 * nisInside / updates : 0.0;
        metrics["nees_inside_95_pct"] = updates ? 100.0 * neesInside / updates : 0.0;
        metrics["ns_per_prediction"] = predictions ? std::max(0.0, predictNs / predictions) : 0.0;
        metrics["ns_per_update"] = updates ? std::max(0.0, updateNs / updates) : 0.0;
        metrics["model_rebuilds"] = filter.rebuilds().size();
        metrics["ns_per_model_rebuild"] = filter.rebuilds().empty() ? 0.0 : rebuildNs / filter.rebuilds().size();
        metrics["total_ms"] = totalMs;
        out["metrics"] = metrics;
        out["nis"] = nisSeries;
        out["nees"] = neesSeries;
        if (full)
        {
            out["estimate"] = estimate;
            out["sigma"] = sigma;
            out["mode"] = mode;
            out["innovations"] = {{"time_s", epochT}, {"value", innovation}, {"bound3", bound}};
            Json switches = Json::array();
            for (const auto& s : filter.switches())
                switches.push_back({{"time_s", s.t}, {"mode", s.mode}, {"reason", s.reason}});
            out["switches"] = switches;
            Json events = Json::array();
            for (double t : filter.divergenceEvents())
                events.push_back(t);
            out["divergence_events_s"] = events;
            Json rebuilds = Json::array();
            for (const auto& r : filter.rebuilds())
                rebuilds.push_back({{"time_s", r.t}, {"ns", r.nanoseconds}, {"models", r.models}, {"terms", r.terms},
                                    {"criterion", r.criterion}});
            out["gmdh_rebuilds"] = rebuilds;
        }
        estimators.push_back(out);
    }
    record["estimators"] = estimators;
    return record;
}

} // namespace

double clockOverheadNs()
{
    static const double overhead = [] {
        std::vector<double> samples;
        for (int i = 0; i < 2001; ++i)
        {
            const auto a = Clock::now();
            const auto b = Clock::now();
            samples.push_back(elapsedNs(a, b));
        }
        std::nth_element(samples.begin(), samples.begin() + 1000, samples.end());
        return samples[1000];
    }();
    return overhead;
}

Json runRange(const Study& study, int first, int count, Progress& progress)
{
    Json part;
    part["first"] = first;
    Json runs = Json::array();
    for (int run = first; run < first + count; ++run)
    {
        Json r = study.model == ModelKind::Channel ? runEstimators<ChannelModel>(study, run, run == 0, progress)
                                                    : runEstimators<PlatformModel>(study, run, run == 0, progress);
        runs.push_back(std::move(r));
    }
    part["runs"] = runs;
    return part;
}

Json mergeRuns(const Study& study, const std::vector<Json>& parts)
{
    Json result;
    std::vector<const Json*> runs;
    for (const auto& part : parts)
        for (const auto& r : part.at("runs"))
            runs.push_back(&r);
    if (runs.empty() || runs.front()->at("run").get<int>() != 0)
        throw NumericError("ins: the Monte Carlo parts do not start with run 0");
    const Json& first = *runs.front();
    result["domain"] = "ins";
    result["name"] = study.name;
    result["model"] = study.model == ModelKind::Channel ? "channel" : "platform";
    result["discretisation"] = study.discretisation == Discretisation::Exact ? "exact" : "euler";
    const bool channel = study.model == ModelKind::Channel;
    Json ids = Json::array(), units = Json::array();
    if (channel)
        for (std::size_t i = 0; i < ChannelModel::N; ++i)
        {
            ids.push_back(ChannelModel::stateIds()[i]);
            units.push_back(ChannelModel::stateUnits()[i]);
        }
    else
        for (std::size_t i = 0; i < PlatformModel::N; ++i)
        {
            ids.push_back(PlatformModel::stateIds()[i]);
            units.push_back(PlatformModel::stateUnits()[i]);
        }
    result["state_ids"] = ids;
    result["state_units"] = units;
    result["measured"] = channel ? Json{"dV"} : Json{"dVE", "dVN"};
    for (const char* key : {"time_s", "truth", "track", "gnss_epochs_s"})
        result[key] = first.at(key);
    result["clock_overhead_ns"] = clockOverheadNs();

    const int count = static_cast<int>(runs.size());
    const int measured = channel ? ChannelModel::M : PlatformModel::M;
    Json estimators = Json::array();
    Json anees = Json::object(), anis = Json::object();
    int neesDof = 0;
    for (std::size_t e = 0; e < first.at("estimators").size(); ++e)
    {
        Json out = first.at("estimators")[e];
        const std::string id = out.at("id");
        EstimatorKind kind = EstimatorKind::Kf;
        parseEstimatorKind(id, kind);
        out["label"] = estimatorLabel(kind);
        // Monte Carlo: per-epoch averages over the runs, in run order, and mean metrics.
        const std::size_t epochs = out.at("nees").size();
        std::vector<double> neesMean(epochs, 0.0), nisMean(epochs, 0.0);
        double rmsVelocity = 0.0, accuracy = 0.0, events = 0.0;
        for (const Json* r : runs)
        {
            const Json& re = r->at("estimators")[e];
            for (std::size_t i = 0; i < epochs && i < re.at("nees").size(); ++i)
            {
                neesMean[i] += re.at("nees")[i].get<double>() / count;
                nisMean[i] += re.at("nis")[i].get<double>() / count;
            }
            rmsVelocity += re.at("metrics").at("rms_velocity_error_mps").get<double>() / count;
            accuracy += re.at("metrics").at("correction_accuracy_pct").get<double>() / count;
            events += re.at("metrics").at("divergence_events").get<double>() / count;
        }
        neesDof = out.at("metrics").at("nees_dof").get<int>();
        anees[id] = neesMean;
        anis[id] = nisMean;
        out["monte_carlo"] = {{"mean_rms_velocity_error_mps", rmsVelocity},
                              {"mean_correction_accuracy_pct", accuracy},
                              {"mean_divergence_events", events}};
        out.erase("nees");
        out.erase("nis");
        estimators.push_back(out);
    }
    result["estimators"] = estimators;
    Json epochT = Json::array();
    if (!first.at("estimators").empty())
        epochT = first.at("estimators")[0].at("innovations").at("time_s");
    result["monte_carlo"] = {
        {"runs", count},
        {"epoch_time_s", epochT},
        {"anees", anees},
        {"anis", anis},
        {"nees_dof", neesDof},
        {"anees_bounds_95", neesDof > 0 ? Json{chiSquareQuantile(neesDof * count, 0.025) / count,
                                               chiSquareQuantile(neesDof * count, 0.975) / count}
                                        : Json::array()},
        {"anis_bounds_95", {chiSquareQuantile(measured * count, 0.025) / count,
                            chiSquareQuantile(measured * count, 0.975) / count}}};
    return result;
}

} // namespace verstak::ins
