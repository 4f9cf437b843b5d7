#include "prs/elastic.h"

#include "common/error.h"
#include "common/output.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace verstak::prs {

namespace {

constexpr double kPi = std::numbers::pi;

/// Degrees of freedom of the bar chains: screw nodes, nut nodes, roller nodes, roller radial.
struct Dofs
{
    int n, m;
    int screw(int j) const { return j; }
    int nut(int j) const { return m + j; }
    int roller(int i, int j) const { return 2 * m + i * m + j; }
    int radial(int i) const { return 2 * m + n * m + i; }
    int count() const { return 2 * m + n * m + n; }
};

struct System
{
    Eigen::VectorXd residual;
    std::vector<Eigen::Triplet<double>> jacobian;
    std::array<std::vector<double>, 2> screwLoad, nutLoad;
};

} // namespace

double toothCompliance(const ToothProfile& profile, double contactRadius, double width, const Material& material)
{
    const bool internal = profile.body() == Body::Nut;
    const double root = internal ? profile.outerRadius() : profile.innerRadius();
    const double length = std::abs(contactRadius - root);
    const double plate = material.E / (1.0 - material.nu * material.nu);
    const double shear = material.E / (2.0 * (1.0 + material.nu));
    auto widthAt = [&](double rho) { return width * rho / contactRadius; };
    // Composite Simpson over the cantilever from its root to the contact.
    constexpr int intervals = 200;
    double bending = 0, shearing = 0;
    for (int k = 0; k <= intervals; ++k)
    {
        const double s = length * k / intervals; // distance from the root
        const double rho = internal ? root - s : root + s;
        const double thickness = 2.0 * profile.halfThickness(rho);
        const double w = widthAt(rho);
        const double weight = (k == 0 || k == intervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        const double arm = length - s;
        bending += weight * arm * arm * 12.0 / (plate * w * thickness * thickness * thickness);
        shearing += weight * 1.2 / (shear * w * thickness);
    }
    const double h = length / intervals / 3.0;
    const double rootThickness = 2.0 * profile.halfThickness(root);
    const double rootRotation = 16.67 * length * length / (kPi * plate * widthAt(root) * rootThickness * rootThickness);
    return h * (bending + shearing) + rootRotation;
}

void addElasticCompliance(const Study& study, const ContactSet& contacts, LoadModel& model)
{
    model.elastic = true;
    model.nutSupport = study.model.nutSupport;
    const double E = study.material.E, p = study.pitch;
    const double screwCore = 0.25 * kPi * (std::pow(study.screw.rootDiameter, 2) - std::pow(study.model.screwBoreDiameter, 2));
    const double rollerCore = 0.25 * kPi * std::pow(study.rollers.rootDiameter, 2);
    const double nutCore = 0.25 * kPi * (std::pow(study.model.nutOuterDiameter, 2) - std::pow(study.nut.rootDiameter, 2));
    model.screwSegment = p / (E * screwCore);
    model.rollerSegment = p / (E * rollerCore);
    model.nutSegment = p / (E * nutCore);
    const double n = study.rollers.count;
    for (const Body body : {Body::Screw, Body::Nut})
        for (const int facing : {-1, 1})
        {
            const ContactPoint& c = contacts.get(body, facing);
            ContactLaw& law = (body == Body::Screw ? model.screw : model.nut)[facing > 0 ? 1 : 0];
            law.toothCompliance =
                toothCompliance(ToothProfile(study, body), c.part.rho, 2.0 * kPi * c.part.rho / n, study.material) +
                toothCompliance(ToothProfile(study, Body::Roller), c.roller.rho, kPi * c.roller.rho, study.material);
        }
}

Equilibrium solveElastic(const LoadModel& model, const GapOffsets& offsets, double force, const Equilibrium* start)
{
    const int n = model.rollers, m = model.turns;
    const Dofs dof{n, m};
    const int N = dof.count();
    const double ks = 1.0 / model.screwSegment, kg = 1.0 / model.nutSegment, kr = 1.0 / model.rollerSegment;
    // Parts touching nothing (a roller in its clearance, the screw at zero load) would
    // leave the system singular; springs 1e-12 of the cores' hold them near the start,
    // which is a state without spurious contacts (anchoring at zero would push a roller
    // floating in its clearance into a flank).
    const double soft = 1e-12 * std::min({ks, kg, kr});
    const int support = model.nutSupport == NutSupport::SameEnd ? 0 : m - 1;
    const double t = model.tanAlpha;

    Eigen::VectorXd u = Eigen::VectorXd::Zero(N);
    Equilibrium rigidStart;
    if (!start)
    {
        LoadModel rigid = model;
        rigid.elastic = false;
        for (auto* laws : {&rigid.screw, &rigid.nut})
            for (auto& law : *laws)
                law.toothCompliance = 0.0;
        rigidStart = solveRigid(rigid, offsets, force);
        start = &rigidStart;
    }
    if (static_cast<int>(start->state.size()) == N)
        u = Eigen::Map<const Eigen::VectorXd>(start->state.data(), N);
    else
    {
        for (int j = 0; j < m; ++j)
            u(dof.screw(j)) = start->screwDisplacement;
        for (int i = 0; i < n; ++i)
        {
            for (int j = 0; j < m; ++j)
                u(dof.roller(i, j)) = start->rollerAxial[static_cast<std::size_t>(i)];
            u(dof.radial(i)) = start->rollerRadial[static_cast<std::size_t>(i)];
        }
    }

    const Eigen::VectorXd anchor = u;
    auto assemble = [&](const Eigen::VectorXd& x, bool withJacobian) {
        System s;
        s.residual = Eigen::VectorXd::Zero(N);
        auto& R = s.residual;
        auto add = [&](int row, int col, double value) {
            if (withJacobian)
                s.jacobian.emplace_back(row, col, value);
        };
        auto bar = [&](int a, int b, double k) {
            R(a) += k * (x(b) - x(a));
            R(b) += k * (x(a) - x(b));
            add(a, a, -k), add(a, b, k), add(b, b, -k), add(b, a, k);
        };
        for (int j = 0; j + 1 < m; ++j)
        {
            bar(dof.screw(j), dof.screw(j + 1), ks);
            bar(dof.nut(j), dof.nut(j + 1), kg);
            for (int i = 0; i < n; ++i)
                bar(dof.roller(i, j), dof.roller(i, j + 1), kr);
        }
        R(dof.screw(0)) += force;
        // Weights 1 on x_r and tan²α on y make the springs' energy ½[(ΔQ)² + (ΔP)²] in the
        // two flank groups' shifts Q, P = x_r ± tanα·y, so a roller pushed along Q by its
        // loaded flanks keeps P where it started, clear of the unloaded flanks.
        R(dof.screw(0)) -= soft * (x(dof.screw(0)) - anchor(dof.screw(0)));
        add(dof.screw(0), dof.screw(0), -soft);
        for (int i = 0; i < n; ++i)
        {
            R(dof.roller(i, 0)) -= soft * (x(dof.roller(i, 0)) - anchor(dof.roller(i, 0)));
            add(dof.roller(i, 0), dof.roller(i, 0), -soft);
            R(dof.radial(i)) -= soft * t * t * (x(dof.radial(i)) - anchor(dof.radial(i)));
            add(dof.radial(i), dof.radial(i), -soft * t * t);
        }
        const std::size_t count = static_cast<std::size_t>(n) * static_cast<std::size_t>(m);
        for (std::size_t f = 0; f < 2; ++f)
        {
            s.screwLoad[f].assign(count, 0.0);
            s.nutLoad[f].assign(count, 0.0);
        }
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < m; ++j)
                for (std::size_t f = 0; f < 2; ++f)
                {
                    const double facing = f == 1 ? 1.0 : -1.0;
                    const std::size_t k = static_cast<std::size_t>(i * m + j);
                    const int S = dof.screw(j), G = dof.nut(j), Rr = dof.roller(i, j), Y = dof.radial(i);
                    double d = 0;
                    // Screw–roller: g = o + f (x_s − x_r) + tanα y; force +f on the screw,
                    // −f on the roller, +tanα outwards on the roller.
                    const double fs = model.screw[f].force(
                        -(offsets.screw[f][k] + facing * (x(S) - x(Rr)) + t * x(Y)), &d);
                    s.screwLoad[f][k] = fs;
                    R(S) += facing * fs;
                    R(Rr) -= facing * fs;
                    R(Y) += t * fs;
                    const double ds[3] = {-facing * d, facing * d, -t * d}; // d/d(x_s, x_r, y)
                    const int cols[3] = {S, Rr, Y};
                    for (int c = 0; c < 3; ++c)
                    {
                        add(S, cols[c], facing * ds[c]);
                        add(Rr, cols[c], -facing * ds[c]);
                        add(Y, cols[c], t * ds[c]);
                    }
                    // Nut–roller: g = o − f (x_r − x_n) − tanα y; force +f on the nut,
                    // −f on the roller, −tanα (inwards) on the roller.
                    const double fn = model.nut[f].force(-(offsets.nut[f][k] - facing * (x(Rr) - x(G)) - t * x(Y)), &d);
                    s.nutLoad[f][k] = fn;
                    R(G) += facing * fn;
                    R(Rr) -= facing * fn;
                    R(Y) -= t * fn;
                    const double dn[3] = {facing * d, -facing * d, t * d}; // d/d(x_r, x_n, y)
                    const int colsNut[3] = {Rr, G, Y};
                    for (int c = 0; c < 3; ++c)
                    {
                        add(G, colsNut[c], facing * dn[c]);
                        add(Rr, colsNut[c], -facing * dn[c]);
                        add(Y, colsNut[c], -t * dn[c]);
                    }
                }
        // The held end of the nut: its row becomes x_n = 0.
        const int held = dof.nut(support);
        R(held) = kg * x(held);
        if (withJacobian)
        {
            std::erase_if(s.jacobian, [held](const Eigen::Triplet<double>& e) { return e.row() == held; });
            s.jacobian.emplace_back(held, held, kg);
        }
        return s;
    };

    Equilibrium eq;
    eq.force = force;
    // 1e-9 of the load, or the round-off floor of the stiffest bar's forces if that is higher.
    const double stiffest = std::max({ks, kg, kr});
    const auto tolerance = [&](const Eigen::VectorXd& x) {
        return std::max(1e-9 * std::max(std::abs(force), 1.0), 64.0 * 2.2e-16 * stiffest * x.cwiseAbs().maxCoeff());
    };
    Eigen::SparseMatrix<double> J(N, N);
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
    bool analysed = false;
    System s = assemble(u, true);
    double norm = s.residual.norm();
    eq.history.push_back(s.residual.cwiseAbs().maxCoeff());
    constexpr int maxIterations = 100;
    while (eq.history.back() > tolerance(u))
    {
        if (eq.iterations >= maxIterations)
            throw NumericError("elastic equilibrium at " + formatNumber(force) + " N did not converge in " +
                               std::to_string(maxIterations) + " Newton iterations (residual " +
                               formatNumber(eq.history.back()) + " N)");
        J.setFromTriplets(s.jacobian.begin(), s.jacobian.end());
        if (!analysed)
        {
            lu.analyzePattern(J);
            analysed = true;
        }
        lu.factorize(J);
        if (lu.info() != Eigen::Success)
            throw NumericError("elastic equilibrium: singular stiffness matrix at " + formatNumber(force) + " N");
        const Eigen::VectorXd step = lu.solve(-s.residual);
        double alpha = 1.0;
        Eigen::VectorXd trial;
        System next;
        for (int halving = 0; halving < 30; ++halving, alpha *= 0.5)
        {
            trial = u + alpha * step;
            next = assemble(trial, false);
            if (next.residual.norm() < (1.0 - 1e-4 * alpha) * norm)
                break;
        }
        u = trial;
        s = assemble(u, true);
        norm = s.residual.norm();
        ++eq.iterations;
        eq.history.push_back(s.residual.cwiseAbs().maxCoeff());
    }
    eq.residual = eq.history.back();
    eq.screwDisplacement = u(dof.screw(0));
    for (int i = 0; i < n; ++i)
    {
        eq.rollerAxial.push_back(u(dof.roller(i, 0)));
        eq.rollerRadial.push_back(u(dof.radial(i)));
    }
    eq.screwLoad = std::move(s.screwLoad);
    eq.nutLoad = std::move(s.nutLoad);
    eq.state.assign(u.data(), u.data() + N);
    return eq;
}

} // namespace verstak::prs
