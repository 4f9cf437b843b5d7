#include "sdre/model.h"

#include "common/error.h"
#include "common/output.h"
#include "numerics/care.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace verstak::sdre {

namespace {

std::string entryField(const std::string& prefix, const std::string& matrix, std::size_t row, std::size_t column,
                       bool isMatrix)
{
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) about "[" + std::to_string(...).
    std::string field = prefix + "plant." + matrix;
    field += '[';
    field += std::to_string(row);
    field += ']';
    if (isMatrix)
    {
        field += '[';
        field += std::to_string(column);
        field += ']';
    }
    return field;
}

/// Upper-triangle packing of the symmetric s(t) into the integrated state: keeping only
/// the independent entries makes s symmetric by construction.
Eigen::Index packedSize(int n)
{
    return static_cast<Eigen::Index>(n) * (n + 1) / 2;
}

} // namespace

std::string describeState(const Eigen::VectorXd& x)
{
    std::string text = "x = (";
    for (Eigen::Index i = 0; i < x.size(); ++i)
        text += (i ? ", " : "") + formatNumber(x(i), 6);
    return text + ")";
}

// ---- Plant -------------------------------------------------------------------------

Plant::Plant(const PlantSpec& spec, const std::string& source)
    : states_(spec.states), inputs_(spec.inputs), variables_(static_cast<std::size_t>(spec.states) + 1, 0.0)
{
    const std::string prefix = source.empty() ? std::string() : source + ": ";
    const auto variables = expressionVariables(states_);
    const auto n = static_cast<std::size_t>(states_);
    const auto r = static_cast<std::size_t>(inputs_);
    if (spec.f.size() != n || spec.A.size() != n || spec.B.size() != n)
        throw InputError(prefix + "plant", "f, A and B must have " + std::to_string(n) + " rows");

    auto add = [&](std::vector<Entry>& entries, const Coefficient& coefficient, std::string field) {
        Entry entry;
        entry.field = std::move(field);
        if (const double* number = std::get_if<double>(&coefficient))
            entry.constant = *number;
        else
            entry.expression.emplace(std::get<std::string>(coefficient), variables, entry.field);
        entries.push_back(std::move(entry));
    };
    for (std::size_t i = 0; i < n; ++i)
        add(f_, spec.f[i], entryField(prefix, "f", i, 0, false));
    for (std::size_t i = 0; i < n; ++i)
    {
        if (spec.A[i].size() != n)
            throw InputError(entryField(prefix, "A", i, 0, false), "expected " + std::to_string(n) + " entries");
        for (std::size_t k = 0; k < n; ++k)
            add(A_, spec.A[i][k], entryField(prefix, "A", i, k, true));
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (spec.B[i].size() != r)
            throw InputError(entryField(prefix, "B", i, 0, false), "expected " + std::to_string(r) + " entries");
        for (std::size_t k = 0; k < r; ++k)
            add(B_, spec.B[i][k], entryField(prefix, "B", i, k, true));
    }
}

void Plant::load(double t, const Eigen::VectorXd& x) const
{
    for (int i = 0; i < states_; ++i)
        variables_[static_cast<std::size_t>(i)] = x(i);
    variables_.back() = t;
}

double Plant::value(const Entry& entry) const
{
    return entry.expression ? entry.expression->evaluate(variables_.data()) : entry.constant;
}

Eigen::VectorXd Plant::f(double t, const Eigen::VectorXd& x) const
{
    load(t, x);
    Eigen::VectorXd out(states_);
    for (int i = 0; i < states_; ++i)
        out(i) = value(f_[static_cast<std::size_t>(i)]);
    return out;
}

Eigen::MatrixXd Plant::A(double t, const Eigen::VectorXd& x) const
{
    load(t, x);
    Eigen::MatrixXd out(states_, states_);
    std::size_t index = 0;
    for (int i = 0; i < states_; ++i)
        for (int k = 0; k < states_; ++k)
            out(i, k) = value(A_[index++]);
    return out;
}

Eigen::MatrixXd Plant::B(double t, const Eigen::VectorXd& x) const
{
    load(t, x);
    Eigen::MatrixXd out(states_, inputs_);
    std::size_t index = 0;
    for (int i = 0; i < states_; ++i)
        for (int k = 0; k < inputs_; ++k)
            out(i, k) = value(B_[index++]);
    return out;
}

Eigen::MatrixXd Plant::jacobianAtOrigin() const
{
    // Central differences: truncation error O(h²), rounding O(ε/h); h = ε^(1/3) balances them.
    const double h = std::cbrt(std::numeric_limits<double>::epsilon());
    Eigen::MatrixXd jacobian(states_, states_);
    Eigen::VectorXd point = Eigen::VectorXd::Zero(states_);
    for (int k = 0; k < states_; ++k)
    {
        point(k) = h;
        const Eigen::VectorXd forward = f(0.0, point);
        point(k) = -h;
        const Eigen::VectorXd backward = f(0.0, point);
        point(k) = 0.0;
        jacobian.col(k) = (forward - backward) / (2.0 * h);
    }
    return jacobian;
}

std::string Plant::firstNonFiniteEntry(double t, const Eigen::VectorXd& x) const
{
    load(t, x);
    for (const auto* entries : {&f_, &A_, &B_})
        for (const auto& entry : *entries)
        {
            try
            {
                if (!std::isfinite(value(entry)))
                    return entry.field;
            }
            catch (const NumericError&)
            {
                return entry.field;
            }
        }
    return {};
}

// ---- ClosedLoop ----------------------------------------------------------------------

ClosedLoop::ClosedLoop(const Study& study, ControllerKind kind)
    : kind_(kind), plant_(study.plant), Q_(study.Q), R_(study.R), Rfactor_(study.R), x0_(study.x0),
      gamma_(study.gamma), divergenceBound_(1e3 * std::max(1.0, study.x0.cwiseAbs().maxCoeff()))
{
    linearisedA_ = plant_.jacobianAtOrigin();
    linearisedB_ = plant_.B(0.0, Eigen::VectorXd::Zero(states()));
    try
    {
        switch (kind_)
        {
        case ControllerKind::Sdre:
        case ControllerKind::Suboptimal:
            // S0 of the suboptimal controller: the ARE (16) with the coefficients frozen at x0.
            riccatiAtStart_ = solveCare(plant_.A(0.0, x0_), plant_.B(0.0, x0_), Q_, R_).X;
            break;
        case ControllerKind::Lqr:
            riccatiAtStart_ = solveCare(linearisedA_, linearisedB_, Q_, R_).X;
            break;
        }
    }
    catch (const NumericError& error)
    {
        const std::string where = kind_ == ControllerKind::Lqr ? "the linearisation at x = 0 (∂f/∂x(0), B(0))"
                                                               : "A(x0), B(x0)";
        throw NumericError("no stabilising solution of the Riccati equation at " + where + ": " + error.what());
    }
    adaptationBound_ = 1e4 * std::max(1.0, riccatiAtStart_.cwiseAbs().maxCoeff());
}

std::string ClosedLoop::divergenceHint() const
{
    return kind_ == ControllerKind::Suboptimal
               ? " (the gradient law (20) only drives H to zero, which does not guarantee stability: try a smaller "
                 "suboptimal.gamma or an x0 closer to 0)"
               : "";
}

Eigen::Index ClosedLoop::size() const
{
    const Eigen::Index base = states() + 1;
    return kind_ == ControllerKind::Suboptimal ? base + packedSize(states()) : base;
}

Eigen::VectorXd ClosedLoop::initialState() const
{
    Eigen::VectorXd y = Eigen::VectorXd::Zero(size());
    y.head(states()) = x0_;
    return y; // J(0) = 0 and s(t0) = 0 as in (20)
}

Eigen::MatrixXd ClosedLoop::adaptationOf(const Eigen::VectorXd& y) const
{
    const int n = states();
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, n);
    if (kind_ != ControllerKind::Suboptimal)
        return s;
    Eigen::Index index = n + 1;
    for (int i = 0; i < n; ++i)
        for (int k = i; k < n; ++k)
        {
            s(i, k) = y(index++);
            s(k, i) = s(i, k);
        }
    return s;
}

Eigen::MatrixXd ClosedLoop::riccatiAt(double t, const Eigen::VectorXd& x, const Eigen::MatrixXd& A,
                                      const Eigen::MatrixXd& B) const
{
    try
    {
        return solveCare(A, B, Q_, R_).X;
    }
    catch (const NumericError& error)
    {
        throw NumericError("at t = " + formatNumber(t, 8) + ", " + describeState(x) +
                           ": no stabilising solution of the SDRE (9) — (A(x), B(x)) may not be stabilisable "
                           "there; try another SDC factorisation: " +
                           error.what());
    }
}

ControlEvaluation ClosedLoop::evaluate(double t, const Eigen::VectorXd& y) const
{
    ControlEvaluation e;
    e.x = stateOf(y);
    e.f = plant_.f(t, e.x);
    e.A = plant_.A(t, e.x);
    e.B = plant_.B(t, e.x);
    switch (kind_)
    {
    case ControllerKind::Sdre:
        e.S = riccatiAt(t, e.x, e.A, e.B);
        e.K = Rfactor_.solve(e.B.transpose() * e.S); // (10)
        break;
    case ControllerKind::Suboptimal:
        e.S = riccatiAtStart_ + adaptationOf(y);
        e.K = Rfactor_.solve(e.B.transpose() * e.S); // (21)
        break;
    case ControllerKind::Lqr:
        e.S = riccatiAtStart_;
        e.K = Rfactor_.solve(linearisedB_.transpose() * e.S); // constant gain of the linear design
        break;
    }
    e.u = -e.K * e.x;
    e.runningCost = 0.5 * (e.x.dot(Q_ * e.x) + e.u.dot(R_ * e.u));
    if (kind_ == ControllerKind::Suboptimal)
    {
        // The article's (18): H = ½ xᵀ{Q − S G S + S A(x) + A(x)ᵀ S}x, S = S0 + s, G = B R⁻¹ Bᵀ.
        const Eigen::MatrixXd G = e.B * Rfactor_.solve(e.B.transpose());
        e.hamiltonian = 0.5 * e.x.dot((Q_ - e.S * G * e.S + e.S * e.A + e.A.transpose() * e.S) * e.x);
    }
    else
    {
        // H = ½(xᵀQx + uᵀRu) + (∂V/∂x)ᵀ(f + Bu) with ∂V/∂x = Sx (article (3), (8)); zero
        // for the SDRE solution S(x) by (9), not for the constant LQR matrix P.
        e.hamiltonian = e.runningCost + (e.S * e.x).dot(e.f + e.B * e.u);
    }
    return e;
}

void ClosedLoop::rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) const
{
    const int n = states();
    // A regulator whose state grew a thousand-fold has diverged: stop at once instead of
    // letting the integrator grind through its step budget on a finite-escape path.
    if (y.head(n).cwiseAbs().maxCoeff() > divergenceBound_)
        throw NumericError("the closed loop diverges: |x| exceeds " + formatNumber(divergenceBound_, 3) + " at t = " +
                           formatNumber(t, 8) + divergenceHint());
    const ControlEvaluation e = evaluate(t, y);
    // The gradient law (20) is cubic in S, so s can escape in finite time while x stays
    // bounded; the integrator then stalls on ever smaller steps. Stop at a clear bound.
    if (kind_ == ControllerKind::Suboptimal && e.S.cwiseAbs().maxCoeff() > adaptationBound_)
        throw NumericError("the adaptation s(t) diverges: |S0 + s| exceeds " + formatNumber(adaptationBound_, 3) +
                           " at t = " + formatNumber(t, 8) + divergenceHint());
    dydt.resize(size());
    dydt.head(n) = e.f + e.B * e.u; // (11), (22)
    dydt(n) = e.runningCost;
    if (kind_ != ControllerKind::Suboptimal)
        return;

    // Gradient law (20): ds/dt = −γ (∂H/∂s) H, with the matrix gradient of (18)
    //   ∂H/∂s = ½[−G S xxᵀ − xxᵀ S G + A xxᵀ + xxᵀ Aᵀ],  G = B R⁻¹ Bᵀ  (cf. (19)),
    // which is symmetric, so only its upper triangle is integrated. V_L = ½H² then
    // decreases along s: dV_L/dt|_s = −γ H² ‖∂H/∂s‖².
    const Eigen::MatrixXd G = e.B * Rfactor_.solve(e.B.transpose());
    const Eigen::MatrixXd xxT = e.x * e.x.transpose();
    const Eigen::MatrixXd GSxxT = G * e.S * xxT;
    const Eigen::MatrixXd AxxT = e.A * xxT;
    const Eigen::MatrixXd gradient = 0.5 * (-GSxxT - GSxxT.transpose() + AxxT + AxxT.transpose());
    Eigen::Index index = n + 1;
    for (int i = 0; i < n; ++i)
        for (int k = i; k < n; ++k)
            dydt(index++) = -gamma_ * gradient(i, k) * e.hamiltonian;
}

} // namespace verstak::sdre
