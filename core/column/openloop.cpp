#include "column/openloop.h"

#include "column/plant.h"
#include "common/error.h"
#include "numerics/ode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace verstak::column {
namespace {

/// The plant in open loop (flows actuation) with piecewise-constant input offsets.
class OpenLoopPlant
{
public:
    OpenLoopPlant(const Study& study, const DesignPoint& point) : study_(study), schedule_(study)
    {
        plant_ = std::make_unique<Plant>(point.mixture, point.columns,
                                         [this](double t, double& F, std::vector<double>& z) { feed(t, F, z); },
                                         Actuation::Flows);
        y0_ = plant_->initialState(point.profiles, {}, {});
        offsets_.assign(point.columns.size(), {});
        holdups_ = plant_->holdupStates();
    }

    Plant& plant() { return *plant_; }
    const Eigen::VectorXd& designState() const { return y0_; }
    int holdups() const { return holdups_; }

    void clearOffsets()
    {
        for (std::size_t c = 0; c < offsets_.size(); ++c)
            setFlowOffset(static_cast<int>(c), {});
        feedFlowOffset_ = 0.0;
        feedComponent_ = -1;
        feedFractionOffset_ = 0.0;
    }
    void setFlowOffset(int c, const FlowOffsets& o)
    {
        offsets_[static_cast<std::size_t>(c)] = o;
        plant_->setFlowOffsets(c, o);
    }
    /// Input `name` ("L", "V", "D", "B" of a column, "F", "z_F", "x_<component>") offset by v.
    void setInput(const Experiment& e, double v)
    {
        if (e.input == "F") {
            feedFlowOffset_ = v;
            return;
        }
        if (e.input == "z_F" || e.input.rfind("x_", 0) == 0) {
            feedComponent_ = e.input == "z_F" ? 0 : plant_->mixture().index(e.input.substr(2));
            feedFractionOffset_ = v;
            return;
        }
        FlowOffsets o = offsets_[static_cast<std::size_t>(e.column)];
        (e.input == "L" ? o.L : e.input == "V" ? o.V : e.input == "D" ? o.D : o.B) = v;
        setFlowOffset(e.column, o);
    }

    /// dy/dt of the holdup states at y (the other states as in y).
    Eigen::VectorXd holdupRhs(const Eigen::VectorXd& y) const
    {
        Eigen::VectorXd dydt(y.size());
        plant_->rhs(0.0, y, dydt);
        return dydt.head(holdups_);
    }

    /// Light key of column c in its distillate (which = 0) or bottoms (1) and its gradient.
    double output(const Eigen::VectorXd& y, int c, int which, Eigen::RowVectorXd* gradient = nullptr) const
    {
        const ColumnDesign& d = plant_->design(c);
        const int o = plant_->unitOffset(c, which == 0 ? 0 : d.stages + 1);
        const int nc = plant_->components();
        const double total = y.segment(o, nc).sum();
        const double x = y[o + d.lightKey] / total;
        if (gradient) {
            gradient->setZero(holdups_);
            for (int i = 0; i < nc; ++i)
                (*gradient)[o + i] = ((i == d.lightKey ? 1.0 : 0.0) - x) / total;
        }
        return x;
    }

    /// Vessels whose total holdup is fixed (ideal level control): their units' offsets.
    std::vector<int> fixedTotals() const
    {
        std::vector<int> units;
        for (int c = 0; c < plant_->columns(); ++c) {
            const ColumnDesign& d = plant_->design(c);
            if (d.level == LevelControl::Ideal) {
                units.push_back(plant_->unitOffset(c, 0));
                units.push_back(plant_->unitOffset(c, d.stages + 1));
            }
        }
        return units;
    }

    Eigen::MatrixXd jacobian(const Eigen::VectorXd& y) const
    {
        Eigen::MatrixXd J(holdups_, holdups_);
        for (int j = 0; j < holdups_; ++j) {
            const double h = 1e-6 * std::max(std::abs(y[j]), 1e-3 * smallestHoldup());
            Eigen::VectorXd up = y, down = y;
            up[j] += h;
            down[j] -= h;
            if (down[j] < 0.0) {   // a trace component: one-sided
                J.col(j) = (holdupRhs(up) - holdupRhs(y)) / h;
                continue;
            }
            J.col(j) = (holdupRhs(up) - holdupRhs(down)) / (2.0 * h);
        }
        return J;
    }

    /// Replace each fixed-total vessel's last component equation by "total = design".
    void constrain(Eigen::MatrixXd* J, Eigen::VectorXd* r, const Eigen::VectorXd& y) const
    {
        const int nc = plant_->components();
        for (int o : fixedTotals()) {
            const int row = o + nc - 1;
            if (J) {
                J->row(row).setZero();
                J->row(row).segment(o, nc).setOnes();
            }
            if (r)
                (*r)[row] = y.segment(o, nc).sum() - y0_.segment(o, nc).sum();
        }
    }

    /// Newton on the steady state of the plant with its present inputs, from y.
    bool settle(Eigen::VectorXd& y) const
    {
        const double tolerance = 1e-13 * plant_->design(0).F / 3600.0;
        Eigen::VectorXd r = holdupRhs(y);
        constrain(nullptr, &r, y);
        for (int iteration = 0; iteration < 30; ++iteration) {
            const double norm = r.lpNorm<Eigen::Infinity>();
            if (norm < tolerance)
                return true;
            Eigen::MatrixXd J = jacobian(y);
            constrain(&J, nullptr, y);
            const Eigen::VectorXd step = J.partialPivLu().solve(-r);
            if (!step.allFinite())
                return false;
            bool better = false;
            double scale = 1.0;
            for (int k = 0; k < 12 && !better; ++k, scale *= 0.5) {
                Eigen::VectorXd next = y;
                next.head(holdups_) += scale * step;
                if ((next.head(holdups_).array() < 0.0).any())
                    continue;
                Eigen::VectorXd trial = holdupRhs(next);
                constrain(nullptr, &trial, next);
                if (trial.allFinite() && trial.lpNorm<Eigen::Infinity>() < norm) {
                    y = next;
                    r = trial;
                    better = true;
                }
            }
            if (!better)
                return false;
        }
        return r.lpNorm<Eigen::Infinity>() < tolerance;
    }

    std::unique_ptr<OdeStepper> stepper(const Eigen::VectorXd& y, double t0) const
    {
        OdeOptions options;
        options.relativeTolerance = std::min(study_.relativeTolerance, 1e-8);
        options.absoluteTolerance = std::min(study_.absoluteTolerance, 1e-11);
        options.maxSteps = 200000;
        options.upperBandwidth = options.lowerBandwidth = 2 * plant_->components() - 1;
        const Plant* plant = plant_.get();
        return std::make_unique<OdeStepper>(
            [plant](double t, const Eigen::VectorXd& s, Eigen::VectorXd& d) { plant->rhs(t, s, d); }, t0, y, options);
    }

private:
    void feed(double t, double& F, std::vector<double>& z) const
    {
        schedule_.at(t, F, z);
        F = std::max(F + feedFlowOffset_, 0.0);
        if (feedComponent_ >= 0) {
            z[static_cast<std::size_t>(feedComponent_)] += feedFractionOffset_;
            double rest = 1.0;
            for (std::size_t i = 0; i + 1 < z.size(); ++i)
                rest -= z[i];
            z.back() = rest;
        }
        double sum = 0.0;
        for (double& v : z) {
            v = std::max(v, 0.0);
            sum += v;
        }
        for (double& v : z)
            v /= sum;
    }
    double smallestHoldup() const
    {
        double m = plant_->design(0).stageHoldup;
        for (int c = 0; c < plant_->columns(); ++c)
            m = std::min({m, plant_->design(c).stageHoldup, plant_->design(c).drumHoldup,
                          plant_->design(c).reboilerHoldup});
        return m;
    }

    const Study& study_;
    FeedSchedule schedule_;
    std::unique_ptr<Plant> plant_;
    Eigen::VectorXd y0_;
    std::vector<FlowOffsets> offsets_;
    int holdups_ = 0;
    double feedFlowOffset_ = 0.0;
    int feedComponent_ = -1;
    double feedFractionOffset_ = 0.0;
};

std::string inputName(const Experiment& e)
{
    const bool columnInput = e.input == "L" || e.input == "V" || e.input == "D" || e.input == "B";
    return columnInput ? e.input + std::to_string(e.column + 1) : e.input;
}

std::string experimentLabel(const Experiment& e)
{
    static const char* signals[] = {"step", "pulse", "PRBS"};
    const bool flow = e.input.rfind("x_", 0) != 0 && e.input != "z_F";
    std::string label = e.input + " " + signals[static_cast<int>(e.signal)] + " " + (e.amplitude > 0 ? "+" : "") +
                        formatNumber(e.amplitude, 4) + (flow ? " kmol/h" : " mol/mol");
    if (e.input == "L" || e.input == "V" || e.input == "D" || e.input == "B")
        label += ", column " + std::to_string(e.column + 1);
    return label;
}

/// The times at which an experiment's input changes, within (0, duration).
std::vector<double> switchTimes(const Experiment& e, double duration)
{
    std::vector<double> times{e.start_s};
    if (e.signal == Experiment::Signal::Pulse)
        times.push_back(e.start_s + e.width_s);
    if (e.signal == Experiment::Signal::Prbs)
        for (double t = e.start_s + e.bit_s; t < duration; t += e.bit_s)
            times.push_back(t);
    times.erase(std::remove_if(times.begin(), times.end(), [&](double t) { return t >= duration; }), times.end());
    return times;
}

double designValue(const DesignPoint& point, const Study& study, const Experiment& e)
{
    const ColumnDesign& d = point.columns[static_cast<std::size_t>(e.column)];
    if (e.input == "L")
        return d.L;
    if (e.input == "V")
        return d.V;
    if (e.input == "D")
        return d.D;
    if (e.input == "B")
        return d.W;
    if (e.input == "F")
        return study.scenario.feed_kmol_h;
    const int component = e.input == "z_F" ? 0 : point.mixture.index(e.input.substr(2));
    return study.scenario.feed[static_cast<std::size_t>(component)];
}

ExperimentResponse runExperiment(OpenLoopPlant& olp, const Study& study, const DesignPoint& point, const Experiment& e,
                                 Progress& progress, double from, double to)
{
    ExperimentResponse r;
    r.label = experimentLabel(e);
    r.input = inputName(e);
    const int columns = olp.plant().columns();
    for (auto* series : {&r.xd, &r.xw, &r.drumLevel, &r.reboilerLevel, &r.distillate, &r.bottoms})
        series->assign(static_cast<std::size_t>(columns), {});
    olp.clearOffsets();
    const double base = designValue(point, study, e);
    const double duration = study.scenario.duration_s;
    const std::vector<double> switches = switchTimes(e, duration);
    auto stepper = olp.stepper(olp.designState(), 0.0);
    double value = 0.0;
    auto record = [&](double t) {
        const Eigen::VectorXd& y = stepper->state();
        r.t_s.push_back(t);
        r.value.push_back(base + value);
        for (int c = 0; c < columns; ++c) {
            const ColumnReading reading = olp.plant().read(c, t, y);
            const ColumnDesign& d = olp.plant().design(c);
            const auto lk = static_cast<std::size_t>(d.lightKey);
            const auto k = static_cast<std::size_t>(c);
            r.xd[k].push_back(reading.xD[lk]);
            r.xw[k].push_back(reading.xB[lk]);
            r.drumLevel[k].push_back(50.0 * reading.drumHoldup / d.drumHoldup);
            r.reboilerLevel[k].push_back(50.0 * reading.reboilerHoldup / d.reboilerHoldup);
            r.distillate[k].push_back(reading.distillate);
            r.bottoms[k].push_back(reading.bottoms);
        }
    };
    record(0.0);
    std::vector<double> recordTimes;
    for (double t = study.record_s; t < duration - 1e-9; t += study.record_s)
        recordTimes.push_back(t);
    recordTimes.push_back(duration);
    std::size_t next = 0;
    for (double target : recordTimes) {
        while (next < switches.size() && switches[next] <= target) {
            stepper->advanceTo(switches[next]);
            value = experimentValue(e, switches[next]);
            olp.setInput(e, value);
            stepper->reset(switches[next], stepper->state());
            ++next;
        }
        stepper->advanceTo(target);
        record(target);
        progress.report(from + (to - from) * target / duration, r.label + ": " + formatNumber(target / 60.0, 4) + " of " +
                                                                    formatNumber(duration / 60.0, 4) + " min");
    }
    olp.clearOffsets();
    return r;
}

IdentificationResult identify(OpenLoopPlant& olp, const Study& study, Progress& progress, double from, double to)
{
    IdentificationResult id;
    Plant& plant = olp.plant();
    const int columns = plant.columns();
    const int n = olp.holdups();
    // Dense Jacobian and eigenvalues: n² memory, n³ work.
    constexpr int kMostStates = 2500;
    if (n > kMostStates)
        throw InputError("identification", "the linearised model would have " + std::to_string(n) +
                                               " states (components × units of every column); the dense "
                                               "eigenvalue analysis takes at most " + std::to_string(kMostStates) +
                                               ": set identification.enabled to false or use fewer stages");
    olp.clearOffsets();
    Eigen::VectorXd y0 = olp.designState();
    if (!olp.settle(y0))
        throw NumericError("identification: the design point is not a steady state of the open-loop plant");

    // Linearised model at the design point.
    Eigen::MatrixXd A = olp.jacobian(y0);
    Eigen::EigenSolver<Eigen::MatrixXd> solver(A, false);
    if (solver.info() != Eigen::Success)
        throw NumericError("identification: the eigenvalues of the Jacobian did not converge");
    // Structural zeros (totals held by ideal level control) carry no dynamics.
    double scale = 0.0;
    for (int i = 0; i < n; ++i)
        scale = std::max(scale, std::abs(solver.eigenvalues()[i]));
    for (int i = 0; i < n; ++i)
        if (std::abs(solver.eigenvalues()[i]) > 1e-10 * scale)
            id.eigenvalues.push_back(solver.eigenvalues()[i]);
    std::sort(id.eigenvalues.begin(), id.eigenvalues.end(),
              [](const std::complex<double>& a, const std::complex<double>& b) { return a.real() > b.real(); });
    if (id.eigenvalues.empty() || !(id.eigenvalues.front().real() < 0.0))
        throw NumericError("identification: the open-loop plant is not stable at its design point (largest eigenvalue " +
                           (id.eigenvalues.empty() ? std::string("none") : formatNumber(id.eigenvalues.front().real())) +
                           " 1/s)");
    id.slowestTimeConstant_s = -1.0 / id.eigenvalues.front().real();
    progress.report(from + 0.1 * (to - from), "identification: linearised model");

    std::vector<Experiment> inputs;
    for (int c = 0; c < columns; ++c)
        for (const char* u : {"L", "V"}) {
            Experiment e;
            e.input = u;
            e.column = c;
            inputs.push_back(e);
        }
    for (int c = 0; c < columns; ++c)
        for (const char* yname : {"Xd", "Xw"})
            id.outputs.push_back(yname + std::to_string(c + 1));
    const int m = static_cast<int>(inputs.size());
    const int p = static_cast<int>(id.outputs.size());
    Eigen::MatrixXd C(p, n);
    for (int c = 0; c < columns; ++c)
        for (int which = 0; which < 2; ++which) {
            Eigen::RowVectorXd g;
            olp.output(y0, c, which, &g);
            C.row(2 * c + which) = g;
        }
    Eigen::MatrixXd B(n, m);
    for (int j = 0; j < m; ++j) {
        const Experiment& e = inputs[static_cast<std::size_t>(j)];
        const ColumnDesign& d = plant.design(e.column);
        const double h = 1e-6 * (e.input == "L" ? d.L : d.V);
        olp.setInput(e, h);
        const Eigen::VectorXd up = olp.holdupRhs(y0);
        olp.setInput(e, -h);
        const Eigen::VectorXd down = olp.holdupRhs(y0);
        olp.setInput(e, 0.0);
        B.col(j) = (up - down) / (2.0 * h);
        id.inputs.push_back(inputName(e));
        id.steps.push_back(study.identification.relativeStep * (e.input == "L" ? d.L : d.V));
    }
    Eigen::MatrixXd Am = A;
    olp.constrain(&Am, nullptr, y0);
    Eigen::MatrixXd Bm = B;
    for (int o : olp.fixedTotals())
        Bm.row(o + plant.components() - 1).setZero();
    id.gainLinear = -C * Am.partialPivLu().solve(Bm);

    // Step identification: each input ± its step, the stepped plant settled (integrated for
    // three slowest time constants, then Newton), central difference of the outputs.
    const double tau = id.slowestTimeConstant_s;
    id.gainStep = Eigen::MatrixXd::Zero(p, m);
    for (int j = 0; j < m; ++j) {
        const Experiment& e = inputs[static_cast<std::size_t>(j)];
        const double h = id.steps[static_cast<std::size_t>(j)];
        Eigen::VectorXd outputs[2];
        for (int s = 0; s < 2; ++s) {
            const double sign = s == 0 ? 1.0 : -1.0;
            olp.clearOffsets();
            olp.setInput(e, sign * h);
            auto stepper = olp.stepper(y0, 0.0);
            // Column 1's +L step is recorded for the tail fit (until 6 τ).
            const bool tail = j == 0 && s == 0;
            std::vector<double> times, xw;
            const int samples = tail ? 120 : 1;
            const double horizon = (tail ? 6.0 : 3.0) * tau;
            for (int k = 1; k <= samples; ++k) {
                const double t = horizon * k / samples;
                const Eigen::VectorXd& y = stepper->advanceTo(t);
                if (tail) {
                    times.push_back(t);
                    xw.push_back(olp.output(y, 0, 1));
                }
            }
            Eigen::VectorXd y = stepper->state();
            if (!olp.settle(y)) {
                stepper->advanceTo(20.0 * tau);
                y = stepper->state();
                if (!olp.settle(y))
                    throw NumericError("identification: the plant does not settle after the " + id.inputs[j] +
                                       " step of " + formatNumber(sign * h) + " kmol/h");
            }
            outputs[s].resize(p);
            for (int c = 0; c < columns; ++c)
                for (int which = 0; which < 2; ++which)
                    outputs[s][2 * c + which] = olp.output(y, c, which);
            if (tail) {
                // ln|y∞ − y(t)| over 2τ…5τ: its slope is −1/τ of the slowest excited mode.
                const double final = outputs[s][1];
                double st = 0, sl = 0, stt = 0, stl = 0, count = 0;
                for (std::size_t k = 0; k < times.size(); ++k) {
                    const double gap = std::abs(final - xw[k]);
                    if (times[k] < 2.0 * tau || times[k] > 5.0 * tau || !(gap > 0.0))
                        continue;
                    const double l = std::log(gap);
                    st += times[k];
                    sl += l;
                    stt += times[k] * times[k];
                    stl += times[k] * l;
                    count += 1.0;
                }
                const double slope = (count * stl - st * sl) / (count * stt - st * st);
                id.tailTimeConstant_s = count > 2 && slope < 0.0 ? -1.0 / slope : 0.0;
            }
            progress.report(from + (to - from) * (0.1 + 0.9 * (2 * j + s + 1) / (2.0 * m)),
                            "identification: " + id.inputs[j] + (s == 0 ? " +" : " −") + " step");
        }
        id.gainStep.col(j) = (outputs[0] - outputs[1]) / (2.0 * h);
    }
    olp.clearOffsets();
    auto condition = [](const Eigen::MatrixXd& G) {
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(G);
        const auto& s = svd.singularValues();
        return s[s.size() - 1] > 0.0 ? s[0] / s[s.size() - 1] : std::numeric_limits<double>::infinity();
    };
    id.conditionStep = condition(id.gainStep);
    id.conditionLinear = condition(id.gainLinear);
    const Eigen::Matrix2d g = id.gainStep.topLeftCorner(2, 2);
    id.rgaStep11 = 1.0 / (1.0 - g(0, 1) * g(1, 0) / (g(0, 0) * g(1, 1)));
    return id;
}

} // namespace

OpenLoopResult runOpenLoop(const Study& study, Progress& progress)
{
    OpenLoopResult result;
    result.design = designPlant(study);
    OpenLoopPlant olp(study, result.design);
    const double experiments = static_cast<double>(study.experiments.size());
    const double share = study.identification.enabled ? (experiments > 0 ? 0.5 : 0.0) : 1.0;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < study.experiments.size(); ++k)
        result.responses.push_back(runExperiment(olp, study, result.design, study.experiments[k], progress,
                                                 share * k / experiments, share * (k + 1) / experiments));
    result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.simulated_s = experiments * study.scenario.duration_s;
    if (study.identification.enabled) {
        result.identification = identify(olp, study, progress, share, 1.0);
        result.identified = true;
    }
    return result;
}

} // namespace verstak::column
