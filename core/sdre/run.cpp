#include "sdre/run.h"

#include "common/error.h"
#include "numerics/care.h"
#include "numerics/ode.h"
#include "sdre/model.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

namespace verstak::sdre {

namespace {

/// Collapses the sample times at which a condition holds into intervals for a warning.
class IntervalLog
{
public:
    void add(double t, bool holds)
    {
        if (holds && !open_)
        {
            intervals_.push_back({t, t});
            open_ = true;
        }
        else if (holds)
            intervals_.back().second = t;
        else
            open_ = false;
    }
    bool empty() const { return intervals_.empty(); }
    std::string describe() const
    {
        std::string text;
        const std::size_t shown = std::min<std::size_t>(intervals_.size(), 3);
        for (std::size_t i = 0; i < shown; ++i)
        {
            const auto& [from, to] = intervals_[i];
            text += (i ? ", " : "") + (from == to ? "t = " + formatNumber(from, 4)
                                                  : "t ∈ [" + formatNumber(from, 4) + ", " + formatNumber(to, 4) + "]");
        }
        if (intervals_.size() > shown)
            text += " and " + std::to_string(intervals_.size() - shown) + " more intervals";
        return text;
    }

private:
    std::vector<std::pair<double, double>> intervals_;
    bool open_ = false;
};

Eigen::VectorXcd sortedEigenvalues(const Eigen::MatrixXd& M)
{
    Eigen::VectorXcd values = Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues();
    std::sort(values.data(), values.data() + values.size(), [](const auto& a, const auto& b) {
        return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
    });
    return values;
}

/// Figures must never contain NaN: a non-finite path is an error naming where it happened.
void requireFinite(const ControllerResult& result)
{
    for (std::size_t k = 0; k < result.t.size(); ++k)
    {
        const bool finite = result.x[k].allFinite() && result.u[k].allFinite() && std::isfinite(result.J[k]) &&
                            std::isfinite(result.H[k]) && (result.s.empty() || result.s[k].allFinite());
        if (!finite)
            throw NumericError(result.name + ": the closed loop produced non-finite values at t = " +
                               formatNumber(result.t[k], 8) + " (the path diverged)");
    }
}

ControllerResult simulate(const Study& study, ControllerKind kind, const std::vector<double>& times,
                          Progress& progress, std::size_t stage, std::size_t stages, Result& result)
{
    const ClosedLoop loop(study, kind);
    const int n = loop.states();
    if (result.linearisedA.size() == 0)
    {
        result.linearisedA = loop.linearisedA();
        result.linearisedB = loop.linearisedB();
    }

    ControllerResult out;
    out.kind = kind;
    out.name = controllerId(kind);
    out.riccatiAtStart = loop.riccatiAtStart();

    OdeOptions options;
    options.method = study.integrator.method;
    options.relativeTolerance = study.integrator.relativeTolerance;
    options.absoluteTolerance = study.integrator.absoluteTolerance;

    const std::string label = controllerLabel(kind);
    // The integrator reports the fraction of its time span; map it into this stage's share.
    Progress stageProgress([&](double fraction, const std::string&) {
        progress.report((static_cast<double>(stage) + fraction) / static_cast<double>(stages), "simulating " + label);
    });
    const OdeRhs rhs = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
        progress.checkCancelled(); // the SDRE solves a CARE per call: keep cancel responsive
        loop.rhs(t, y, dydt);
    };

    // t = 0 is the initial state itself; the integrator is asked only for later times.
    const std::vector<double> later(times.begin() + 1, times.end());
    const auto started = std::chrono::steady_clock::now();
    OdeSolution solution;
    try
    {
        solution = integrate(rhs, 0.0, loop.initialState(), later, options, &stageProgress);
    }
    catch (const NumericError& error)
    {
        const std::string what = error.what();
        const std::string hint = loop.divergenceHint();
        throw NumericError(what.find(hint) == std::string::npos ? what + hint : what);
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    out.integratorSteps = solution.steps;
    out.rhsEvaluations = solution.rhsEvaluations;
    if (solution.y.size() != later.size())
        throw NumericError("the integrator returned " + std::to_string(solution.y.size()) + " of " +
                           std::to_string(later.size()) + " samples");

    IntervalLog uncontrollable;
    IntervalLog indefinite;
    int worstRank = n;
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        const double t = times[k];
        const Eigen::VectorXd y = k == 0 ? loop.initialState() : solution.y[k - 1];
        if (!y.allFinite())
            throw NumericError("the closed loop produced non-finite values at t = " + formatNumber(t, 8) +
                               " (the path diverged)");
        const ControlEvaluation e = loop.evaluate(t, y);
        out.t.push_back(t);
        out.x.push_back(e.x);
        out.u.push_back(e.u);
        out.J.push_back(loop.costOf(y));
        out.H.push_back(e.hamiltonian);
        out.eigenvalues.push_back(sortedEigenvalues(e.A - e.B * e.K));
        if (k == 0)
            out.gainAtStart = e.K;
        if (kind == ControllerKind::Suboptimal)
        {
            out.s.push_back(loop.adaptationOf(y));
            // (21) stabilises only while S0 + s stays positive definite (cf. (11)).
            indefinite.add(t, Eigen::LLT<Eigen::MatrixXd>(e.S).info() != Eigen::Success);
        }
        // Only SDC forms with (A(x), B(x)) controllable are admissible (article, after (7)).
        const int rank = controllabilityRank(e.A, e.B);
        worstRank = std::min(worstRank, rank);
        uncontrollable.add(t, rank < n);
    }
    out.J_final = out.J.back();
    requireFinite(out);

    if (!uncontrollable.empty())
        out.warnings.push_back("(A(x), B(x)) is not controllable along the path (rank " + std::to_string(worstRank) +
                               " of " + std::to_string(n) + ") at " + uncontrollable.describe() +
                               "; this SDC factorisation is not admissible there");
    if (!indefinite.empty())
        out.warnings.push_back("S0 + s(t) is not positive definite at " + indefinite.describe() +
                               "; the suboptimal control (21) is not guaranteed to stabilise there");
    if (std::isnan(settlingTime(out)))
        out.warnings.push_back("did not settle to 2% of |x0| within the horizon (final |x| = " +
                               formatNumber(out.x.back().norm(), 4) + ")");
    return out;
}

// ---- presentation ----------------------------------------------------------------------

std::string controllerColor(ControllerKind kind)
{
    switch (kind)
    {
    case ControllerKind::Sdre:
        return "#1f77b4";
    case ControllerKind::Suboptimal:
        return "#d62728";
    case ControllerKind::Lqr:
        return "#2ca02c";
    }
    return "#000000";
}

/// The controller's colour blended towards white by `amount` ∈ [0, 1).
std::string shade(const std::string& color, double amount)
{
    unsigned red = 0, green = 0, blue = 0;
    std::sscanf(color.c_str(), "#%2x%2x%2x", &red, &green, &blue);
    auto blend = [amount](unsigned channel) {
        return static_cast<unsigned>(std::lround(channel + (255.0 - channel) * amount));
    };
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", blend(red), blend(green), blend(blue));
    return buffer;
}

/// Component k of a controller: solid, dashed, then lighter shades of the same colour.
Series componentSeries(const ControllerResult& result, const std::string& name, std::vector<double> y, int component)
{
    Series series;
    series.name = name;
    series.x = result.t;
    series.y = std::move(y);
    series.color = shade(controllerColor(result.kind), std::min(0.6, 0.3 * (component / 2)));
    series.dashed = component % 2 == 1;
    return series;
}

std::vector<double> componentOf(const std::vector<Eigen::VectorXd>& vectors, Eigen::Index index)
{
    std::vector<double> values;
    values.reserve(vectors.size());
    for (const auto& v : vectors)
        values.push_back(v(index));
    return values;
}

std::string matrixText(const Eigen::MatrixXd& m, int digits = 6)
{
    std::string text = "[";
    for (Eigen::Index i = 0; i < m.rows(); ++i)
    {
        text += i ? "; " : "";
        for (Eigen::Index k = 0; k < m.cols(); ++k)
            text += (k ? ", " : "") + formatNumber(m(i, k), digits);
    }
    return text + "]";
}

std::string coefficientMatrixText(const std::vector<std::vector<Coefficient>>& m)
{
    std::string text = "[";
    for (std::size_t i = 0; i < m.size(); ++i)
    {
        text += i ? "; " : "";
        for (std::size_t k = 0; k < m[i].size(); ++k)
            text += (k ? ", " : "") + coefficientText(m[i][k]);
    }
    return text + "]";
}

std::string eigenvaluesText(const Eigen::VectorXcd& values)
{
    std::string text;
    for (Eigen::Index i = 0; i < values.size(); ++i)
    {
        text += i ? ", " : "";
        text += formatNumber(values(i).real(), 5);
        if (values(i).imag() != 0.0)
            text += (values(i).imag() > 0 ? " + " : " − ") + formatNumber(std::abs(values(i).imag()), 5) + "i";
    }
    return text;
}

std::string stateName(int index)
{
    return "x" + std::to_string(index + 1);
}

std::vector<Figure> makeFigures(const Study& study, const Result& result)
{
    const int n = study.plant.states;
    const int r = study.plant.inputs;
    Figure states{"x_t", "State x(t)", "t, s", "x", {}, false, false};
    Figure controls{"u_t", "Control u(t)", "t, s", "u", {}, false, false};
    Figure cost{"J_t", "Accumulated cost J(t) = ½∫(xᵀQx + uᵀRu)dt", "t, s", "J", {}, false, false};
    Figure hamiltonian{"H_t", "Hamiltonian H(t) along the path", "t, s", "H", {}, false, false};
    Figure spectrum{"eig_t", "Closed-loop spectral abscissa max Re λ(A(x) − B(x)K(x))", "t, s", "max Re λ", {}, false,
                    false};
    for (const auto& c : result.controllers)
    {
        const std::string label = controllerLabel(c.kind);
        for (int i = 0; i < n; ++i)
            states.series.push_back(
                componentSeries(c, n == 1 ? label : label + " " + stateName(i), componentOf(c.x, i), i));
        for (int i = 0; i < r; ++i)
            controls.series.push_back(componentSeries(
                c, r == 1 ? label : label + " u" + std::to_string(i + 1), componentOf(c.u, i), i));
        cost.series.push_back(componentSeries(c, label, c.J, 0));
        hamiltonian.series.push_back(componentSeries(c, label, c.H, 0));
        std::vector<double> abscissa;
        for (const auto& values : c.eigenvalues)
            abscissa.push_back(values.size() ? values(0).real() : 0.0);
        spectrum.series.push_back(componentSeries(c, label, std::move(abscissa), 0));
    }
    std::vector<Figure> figures = {states, controls, cost, hamiltonian, spectrum};

    if (const ControllerResult* suboptimal = result.find("suboptimal"))
    {
        Figure adaptation{"s_t", "Adaptation s(t) of the suboptimal controller, S = S0 + s (20)", "t, s", "s", {},
                          false, false};
        int component = 0;
        for (int i = 0; i < n; ++i)
            for (int k = i; k < n; ++k)
            {
                std::vector<double> values;
                for (const auto& s : suboptimal->s)
                    values.push_back(s(i, k));
                const std::string name = n == 1 ? "s" : "s" + std::to_string(i + 1) + std::to_string(k + 1);
                adaptation.series.push_back(componentSeries(*suboptimal, name, std::move(values), component++));
            }
        figures.push_back(std::move(adaptation));
    }

    if (n >= 2)
    {
        Figure phase{"phase", "Phase portrait x2 vs x1", "x1", "x2", {}, true, false};
        for (const auto& c : result.controllers)
        {
            Series path;
            path.name = controllerLabel(c.kind);
            path.x = componentOf(c.x, 0);
            path.y = componentOf(c.x, 1);
            path.color = controllerColor(c.kind);
            phase.series.push_back(std::move(path));
        }
        Series start;
        start.name = "x0";
        start.x = {study.x0(0)};
        start.y = {study.x0(1)};
        start.color = "#000000";
        start.markers = true;
        phase.series.push_back(std::move(start));
        figures.push_back(std::move(phase));
    }
    return figures;
}

std::vector<Table> makeTables(const Study& study, const Result& result)
{
    const int n = study.plant.states;
    const int r = study.plant.inputs;
    std::vector<Table> tables;

    Table comparison{"comparison",
                     "Controllers compared",
                     {"controller", "J_final", "max |u|", "settling time to 2% of |x0|, s", "final |x|", "max |H|"},
                     {},
                     true};
    for (const auto& c : result.controllers)
    {
        const double settling = settlingTime(c);
        comparison.rows.push_back({controllerLabel(c.kind), formatNumber(c.J_final, 8), formatNumber(maxAbsControl(c)),
                                   std::isnan(settling) ? "not settled" : formatNumber(settling, 4),
                                   formatNumber(c.x.back().norm(), 4), formatNumber(maxAbsHamiltonian(c), 4)});
    }
    tables.push_back(std::move(comparison));

    Table design{"design",
                 "Riccati matrix and gain at t = 0",
                 {"controller", "S at t = 0", "K at t = 0", "eig(A − BK) at t = 0"},
                 {},
                 true};
    for (const auto& c : result.controllers)
        design.rows.push_back({controllerLabel(c.kind), matrixText(c.riccatiAtStart), matrixText(c.gainAtStart),
                               c.eigenvalues.empty() ? "" : eigenvaluesText(c.eigenvalues.front())});
    tables.push_back(std::move(design));

    Table warnings{"warnings", "Warnings", {"controller", "warning"}, {}, true};
    for (const auto& c : result.controllers)
        for (const auto& warning : c.warnings)
            warnings.rows.push_back({controllerLabel(c.kind), warning});
    if (!warnings.rows.empty())
        tables.push_back(std::move(warnings));

    for (const auto& c : result.controllers)
    {
        Table data{"series_" + c.name, "Sampled path: " + controllerLabel(c.kind), {"t"}, {}, false};
        for (int i = 0; i < n; ++i)
            data.columns.push_back(stateName(i));
        for (int i = 0; i < r; ++i)
            data.columns.push_back("u" + std::to_string(i + 1));
        data.columns.push_back("J");
        data.columns.push_back("H");
        for (std::size_t k = 0; k < c.t.size(); ++k)
        {
            std::vector<std::string> row = {formatNumber(c.t[k], 12)};
            for (int i = 0; i < n; ++i)
                row.push_back(formatNumber(c.x[k](i), 12));
            for (int i = 0; i < r; ++i)
                row.push_back(formatNumber(c.u[k](i), 12));
            row.push_back(formatNumber(c.J[k], 12));
            row.push_back(formatNumber(c.H[k], 12));
            data.rows.push_back(std::move(row));
        }
        tables.push_back(std::move(data));
    }
    return tables;
}

std::vector<std::pair<std::string, std::string>> makeParameters(const Study& study)
{
    const auto& plant = study.plant;
    std::string f = "(";
    for (std::size_t i = 0; i < plant.f.size(); ++i)
        f += (i ? ", " : "") + coefficientText(plant.f[i]);
    f += ")";
    std::string controllers;
    for (ControllerKind kind : study.controllers)
        controllers += (controllers.empty() ? "" : ", ") + controllerId(kind);
    const char* method = study.integrator.method == OdeOptions::Method::Adams ? "Adams" : "BDF";

    std::vector<std::pair<std::string, std::string>> parameters = {{"Study", study.name}};
    if (!study.description.empty())
        parameters.emplace_back("Description", study.description);
    parameters.insert(parameters.end(),
                      {
                          {"Plant", "dx/dt = f(x) + B(x) u, n = " + std::to_string(plant.states) +
                                        ", r = " + std::to_string(plant.inputs)},
                          {"f(x)", f},
                          {"A(x) (SDC, f = A(x) x)", coefficientMatrixText(plant.A)},
                          {"B(x)", coefficientMatrixText(plant.B)},
                          {"Q", matrixText(study.Q, 10)},
                          {"R", matrixText(study.R, 10)},
                          {"x0", matrixText(study.x0.transpose(), 10)},
                          {"Horizon", formatNumber(study.horizon) + " s, " + std::to_string(study.samples) + " samples"},
                          {"Controllers", controllers},
                          {"γ (suboptimal gradient law (20))", formatNumber(study.gamma)},
                          {"Integrator", std::string("CVODE ") + method + ", rtol " +
                                             formatNumber(study.integrator.relativeTolerance, 3) + ", atol " +
                                             formatNumber(study.integrator.absoluteTolerance, 3)},
                      });
    return parameters;
}

} // namespace

Result runStudy(const Study& study, Progress& progress)
{
    const auto times = linspace(0.0, study.horizon, static_cast<std::size_t>(study.samples - 1));
    Result result;
    const std::size_t stages = study.controllers.size();
    progress.report(0.0, "SDRE: starting");
    for (std::size_t stage = 0; stage < stages; ++stage)
    {
        const ControllerKind kind = study.controllers[stage];
        progress.report(static_cast<double>(stage) / static_cast<double>(stages), "simulating " + controllerLabel(kind));
        try
        {
            result.controllers.push_back(simulate(study, kind, times, progress, stage, stages, result));
        }
        catch (const NumericError& error)
        {
            const std::string prefix = controllerId(kind) + ": ";
            const std::string what = error.what();
            throw NumericError(what.rfind(prefix, 0) == 0 ? what : prefix + what);
        }
    }
    progress.report(1.0, "SDRE: done");
    return result;
}

RunOutput makeRunOutput(const Study& study, const Result& result)
{
    for (const auto& c : result.controllers)
        requireFinite(c);
    RunOutput output;
    output.title = "SDRE — " + study.name;
    output.parameters = makeParameters(study);
    output.result = resultJson(study, result);
    output.figures = makeFigures(study, result);
    if (study.plant.states == 3)
    {
        Scene3D scene;
        scene.id = "phase3d";
        scene.title = "Phase space (x1, x2, x3)";
        scene.axisLabels = {"x1", "x2", "x3"};
        for (const auto& c : result.controllers)
        {
            Polyline3D path;
            path.name = controllerLabel(c.kind);
            path.color = controllerColor(c.kind);
            for (const auto& x : c.x)
                path.points.push_back({x(0), x(1), x(2)});
            scene.polylines.push_back(std::move(path));
        }
        scene.markers.push_back({"x0", {study.x0(0), study.x0(1), study.x0(2)}});
        scene.markers.push_back({"origin", {0.0, 0.0, 0.0}});
        output.scenes.push_back(std::move(scene));
    }
    output.tables = makeTables(study, result);
    return output;
}

Domain domain()
{
    Command run;
    run.name = "run";
    run.usage = "STUDY.json";
    run.summary = "simulate the plant under full SDRE, the article's suboptimal S0 + s(t) controller and LQR; "
                  "compare trajectories, cost J, Hamiltonian H and closed-loop eigenvalues";
    run.inputIsStudy = true;
    run.run = [](const CommandInput& in, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        return makeRunOutput(study, runStudy(study, progress));
    };
    Domain sdre;
    sdre.id = "sdre";
    sdre.title = "SDRE — optimal and suboptimal control";
    sdre.commands = {run};
    sdre.validate = [](const Json& study, const std::string& source) { parseStudy(study, source); };
    return sdre;
}

} // namespace verstak::sdre
