#include "ins/simulator.h"

#include "ins/earth.h"

#include <array>
#include <cmath>
#include <random>

namespace verstak::ins {

bool GnssSpec::available(double t) const
{
    if (period <= 0.0)
        return false;
    for (const auto& [start, end] : outages)
        if (t >= start && t < end)
            return false;
    return true;
}

std::size_t stepCount(const SimulationSpec& spec)
{
    return static_cast<std::size_t>(std::llround(spec.duration / spec.step));
}

ModelContext contextAt(const TrajectoryPoint& p)
{
    ModelContext c;
    c.g = normalGravity(p.latitude);
    c.R = kMeanRadius;
    c.aE = p.aE;
    c.aN = p.aN;
    c.tanLat = std::tan(p.latitude);
    return c;
}

template <class Model>
Simulation<Model> simulate(const Model& model, const SimulationSpec& spec, const typename Model::State& x0,
                           std::uint64_t seed)
{
    constexpr int N = Model::N;
    Simulation<Model> sim;
    sim.step = spec.step;
    const std::size_t steps = stepCount(spec);
    sim.trajectory = sampleTrajectory(spec.trajectory, spec.step, steps);
    sim.context.reserve(steps + 1);
    for (const auto& p : sim.trajectory)
        sim.context.push_back(contextAt(p));

    std::mt19937_64 random(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    const double T = spec.step;
    const typename Model::State forcing = model.forcing(spec.truth);
    const typename Model::Matrix Qc = model.Qc();
    const double markovDecay = std::exp(-T * spec.truth.mu());
    const double markovStep = spec.truth.markovSigma * std::sqrt(1.0 - markovDecay * markovDecay);
    const auto H = model.H();
    // The Markov drift states are the ones that decay (−μ on the diagonal of F).
    std::array<bool, N> markovRow{};
    const typename Model::Matrix F0 = model.F(ModelContext{});
    for (int i = 0; i < N; ++i)
        markovRow[i] = F0(i, i) < 0.0;

    sim.truth.reserve(steps + 1);
    typename Model::State x = x0;
    DiscreteModel<Model> linear{Model::Matrix::Identity(), Model::Matrix::Zero()};
    typename Model::Matrix noiseFactor = Model::Matrix::Zero();
    bool haveLinear = false;
    ModelContext linearContext;
    const double gnssEvery = spec.gnss.period;
    long long nextFix = 0;
    for (std::size_t k = 0; k <= steps; ++k)
    {
        sim.truth.push_back(x);
        const double t = static_cast<double>(k) * T;
        if (gnssEvery > 0.0 && t + 1e-9 >= static_cast<double>(nextFix) * gnssEvery)
        {
            ++nextFix;
            if (spec.gnss.available(t))
            {
                Measurement<Model> m;
                m.step = k;
                m.z = H * x;
                for (int i = 0; i < Model::M; ++i)
                    m.z(i) += spec.gnss.velocityNoise * normal(random);
                sim.measurements.push_back(m);
            }
        }
        if (k == steps)
            break;
        const ModelContext& c = sim.context[k];
        typename Model::State w;
        for (int i = 0; i < N; ++i)
            w(i) = normal(random);
        if (spec.truthModel == TruthModel::Linear)
        {
            if (!haveLinear || !(c == linearContext))
            {
                linear = discretise(model, c, T, Discretisation::Exact);
                const Eigen::LDLT<typename Model::Matrix> ldlt(linear.Qd);
                // Qd = Pᵀ L D Lᵀ P: a factor that also works for the zero rows of a singular Qd.
                const typename Model::State d = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
                noiseFactor = ldlt.transpositionsP().transpose() * typename Model::Matrix(ldlt.matrixL()) * d.asDiagonal();
                linearContext = c;
                haveLinear = true;
            }
            x = linear.Phi * x + noiseFactor * w + forcing * T;
            continue;
        }
        x = rk4Step(model, x, c, T, forcing);
        // White sensor noise over the step; the Markov drift's exact discrete innovation
        // (its decay is in the RK4 step).
        for (int i = 0; i < N; ++i)
            x(i) += (markovRow[i] ? markovStep : std::sqrt(Qc(i, i) * T)) * w(i);
    }
    return sim;
}

template Simulation<ChannelModel> simulate(const ChannelModel&, const SimulationSpec&, const ChannelModel::State&,
                                           std::uint64_t);
template Simulation<PlatformModel> simulate(const PlatformModel&, const SimulationSpec&, const PlatformModel::State&,
                                            std::uint64_t);

} // namespace verstak::ins
