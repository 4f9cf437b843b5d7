// bench_ins: steps per second of every INS estimator on the article's simulation (8-state
// platform model, 35 000 predictions at 100 Hz, 351 GPS updates) and of the 4-state
// channel KF, against a NumPy implementation of the same 8-state Euler KF on the very
// same contexts and measurements (tests/bench/ins_numpy.py), in the same run.
//
//   bench_ins [--python-peer tests/bench/ins_numpy.py] [--python EXE] [--repeat N]
//
// A step is one prediction plus, at GPS epochs, one update. Both sides print the final
// δV_E estimate of the KF, so agreement is visible next to speed. Then the strapdown
// mechanisation alone and the loosely coupled 15-state filter (mechanisation, covariance
// propagation at the IMU rate, GNSS updates at 4 Hz) on the real walking log.
#include "ins/earth.h"
#include "ins/estimators.h"
#include "ins/loose.h"
#include "ins/simulator.h"
#include "ins/study.h"
#include "io/json.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace verstak;
using namespace verstak::ins;

constexpr double kArcMinuteBench = kDegree / 60.0;

namespace {

std::string fixed(double v, int digits)
{
    std::ostringstream out;
    out << std::fixed << std::setprecision(digits) << v;
    return out.str();
}

template <class Model>
struct Prepared
{
    Model filterModel;
    Simulation<Model> sim;
    typename Model::Matrix P0;
    double sigmaV = 0.1;
};

/// Best of `repeat` runs: seconds for all steps and the final estimate.
template <class Model>
std::pair<double, typename Model::State> timeFilter(const Prepared<Model>& p, const Study& study,
                                                    const EstimatorSpec& spec, int repeat)
{
    double best = 1e300;
    typename Model::State last = Model::State::Zero();
    const Eigen::Matrix<double, Model::M, Model::M> R =
        Eigen::Matrix<double, Model::M, Model::M>::Identity() * p.sigmaV * p.sigmaV;
    for (int r = 0; r < repeat; ++r)
    {
        Filter<Model> filter(p.filterModel, spec, study.discretisation, Model::State::Zero(), p.P0, R, 1.0);
        const auto start = std::chrono::steady_clock::now();
        std::size_t next = 0;
        const double T = p.sim.step;
        for (std::size_t k = 0; k < p.sim.truth.size(); ++k)
        {
            if (k > 0)
                filter.predict(p.sim.context[k - 1], T, static_cast<double>(k) * T);
            if (next < p.sim.measurements.size() && p.sim.measurements[next].step == k)
                filter.update(p.sim.measurements[next++].z, static_cast<double>(k) * T);
        }
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        last = filter.x();
    }
    return {best, last};
}

template <class Model>
Prepared<Model> prepare(const Study& study)
{
    Prepared<Model> p;
    Model truth;
    truth.grade = study.simulation.truth;
    p.filterModel.grade = study.filterGrade;
    typename Model::State x0 = Model::State::Zero();
    typename Model::State sigma;
    if constexpr (Model::N == 8)
    {
        x0 << 0.5, 0.5, 3 * kArcMinuteBench, 3 * kArcMinuteBench, 180 * kArcMinuteBench, 0, 0, 0;
        sigma = p.filterModel.initialSigma(study.filterSigma.velocity, study.filterSigma.tilt, study.filterSigma.azimuth);
    }
    else
    {
        x0 << 0.5, 3 * kArcMinuteBench, 0, study.simulation.truth.accelBias;
        sigma = p.filterModel.initialSigma(study.filterSigma.velocity, study.filterSigma.tilt);
    }
    p.sim = simulate(truth, study.simulation, x0, study.simulation.seed);
    p.P0 = sigma.cwiseAbs2().asDiagonal();
    p.sigmaV = study.filterVelocityNoise;
    return p;
}

} // namespace

int main(int argc, char** argv)
{
    std::string peer = std::string(VERSTAK_SOURCE_DIR) + "/tests/bench/ins_numpy.py";
    std::string python = "/usr/bin/python3";
    int repeat = 5;
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string option = argv[i];
        if (option == "--python-peer")
            peer = argv[i + 1];
        else if (option == "--python")
            python = argv[i + 1];
        else if (option == "--repeat")
            repeat = std::max(1, std::stoi(argv[i + 1]));
        else
        {
            std::cerr << "unknown option " << option << "\n";
            return 2;
        }
    }
    try
    {
        const std::string path = std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/ins/article.json";
        const Study study = parseStudy(loadJsonFile(path), path);
        const Prepared<PlatformModel> platform = prepare<PlatformModel>(study);
        const double steps = static_cast<double>(platform.sim.truth.size());

        std::cout << "bench_ins — article.json: " << platform.sim.truth.size() << " steps of " << study.simulation.step
                  << " s, " << platform.sim.measurements.size() << " GPS updates\n\n";
        std::cout << "| estimator | model | steps/s (C++) | NumPy steps/s | C++ / NumPy |\n|---|---|---|---|---|\n";

        // ---- the NumPy peer: the same Euler KF on the same data ----
        const auto dir = std::filesystem::temp_directory_path() / ("bench_ins_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        {
            Json data;
            data["step"] = platform.sim.step;
            data["R"] = study.filterVelocityNoise * study.filterVelocityNoise;
            data["mu"] = study.filterGrade.mu();
            data["Qc"] = toJson(Eigen::MatrixXd(platform.filterModel.Qc()));
            data["P0"] = toJson(Eigen::MatrixXd(platform.P0));
            Json context = Json::array();
            for (const auto& c : platform.sim.context)
                context.push_back({c.g, c.R, c.aE, c.aN, c.tanLat});
            data["context"] = context;
            Json measurements = Json::array();
            for (const auto& m : platform.sim.measurements)
                measurements.push_back({m.step, m.z(0), m.z(1)});
            data["measurements"] = measurements;
            std::ofstream(dir / "data.json") << data.dump();
        }
        Json peerResult;
        std::string peerError;
        if (FILE* pipe = ::popen((python + " " + peer + " " + (dir / "data.json").string()).c_str(), "r"))
        {
            std::string output;
            char buffer[4096];
            while (std::fgets(buffer, sizeof buffer, pipe))
                output += buffer;
            const int status = ::pclose(pipe);
            try
            {
                if (status != 0)
                    throw std::runtime_error("exit status " + std::to_string(status));
                peerResult = Json::parse(output);
            }
            catch (const std::exception& error)
            {
                peerError = std::string("NumPy peer failed: ") + error.what();
            }
        }
        else
            peerError = "cannot start " + python;
        std::filesystem::remove_all(dir);
        const bool havePeer = peerError.empty();
        const double peerRate = havePeer ? steps / peerResult["seconds"].get<double>() : 0.0;

        double kfFinal = 0.0;
        for (const auto& spec : study.estimators)
        {
            const auto [seconds, last] = timeFilter(platform, study, spec, repeat);
            const double rate = steps / seconds;
            const bool kf = spec.kind == EstimatorKind::Kf;
            if (kf)
                kfFinal = last(0);
            std::cout << "| " << estimatorLabel(spec.kind) << " | platform, 8 states | " << fixed(rate, 0) << " | "
                      << (kf && havePeer ? fixed(peerRate, 0) : "") << " | "
                      << (kf && havePeer ? fixed(rate / peerRate, 1) + "×" : "") << " |\n";
        }
        Study channelStudy = study;
        channelStudy.model = ModelKind::Channel;
        const Prepared<ChannelModel> channel = prepare<ChannelModel>(channelStudy);
        EstimatorSpec kf;
        const auto [channelSeconds, channelLast] = timeFilter(channel, channelStudy, kf, repeat);
        std::cout << "| KF | channel, 4 states | " << fixed(steps / channelSeconds, 0) << " | | |\n";
        (void)channelLast;
        // ---- mechanisation and the loosely coupled filter on the walking log ----
        const std::string walk = std::string(VERSTAK_SOURCE_DIR) + "/resources/recordings/ins/walk-0827/";
        const ImuLog imu = readImuLog(walk + "imu_1730.csv", ImuFormat::RawWithTag);
        const GnssLog gnss = readGnssLog(walk + "gnss_1730_sf.pos", GnssFormat::Pos);
        std::vector<ImuIncrement> increments;
        for (std::size_t k = 1; k < imu.samples.size(); ++k)
            increments.push_back(incrementBetween(imu.samples[k - 1], imu.samples[k]));
        NavState initial;
        initial.lat = gnss.fixes.front().lat;
        initial.lon = gnss.fixes.front().lon;
        initial.h = gnss.fixes.front().h;
        double bestMechanisation = 1e300, bestLoose = 1e300;
        long looseSteps = 0;
        for (int r = 0; r < repeat; ++r)
        {
            Strapdown ins(initial);
            const auto start = std::chrono::steady_clock::now();
            for (const ImuIncrement& inc : increments)
                ins.step(inc);
            bestMechanisation = std::min(
                bestMechanisation, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
            const auto looseStart = std::chrono::steady_clock::now();
            const LooseRun run = runLoose(imu, gnss, AlignmentSpec{}, LooseFilterSpec{}, {}, 1.0);
            bestLoose = std::min(bestLoose, std::chrono::duration<double>(std::chrono::steady_clock::now() - looseStart).count());
            looseSteps = run.cost.steps;
        }
        std::cout << "| strapdown mechanisation | walk-0827, " << increments.size() << " raw IMU steps | "
                  << fixed(static_cast<double>(increments.size()) / bestMechanisation, 0) << " | | |\n";
        std::cout << "| loosely coupled NKF | 15 states, GNSS at 4 Hz | " << fixed(static_cast<double>(looseSteps) / bestLoose, 0)
                  << " | | |\n\n";
        std::cout << "final δV_E of the KF: C++ " << fixed(kfFinal, 9) << " m/s";
        if (havePeer)
            std::cout << ", NumPy " << fixed(peerResult["final_dVE"].get<double>(), 9) << " m/s";
        else
            std::cout << "  (" << peerError << ")";
        std::cout << "\n";
        return havePeer ? 0 : 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "bench_ins: " << e.what() << "\n";
        return 1;
    }
}
