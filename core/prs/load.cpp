#include "prs/load.h"

#include "common/error.h"
#include "common/output.h"
#include "prs/elastic.h"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>

namespace verstak::prs {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::size_t flankIndex(int facing)
{
    return facing > 0 ? 1 : 0;
}

/// Root of a monotone function on [a, b] with f(a), f(b) of opposite signs (or zero).
template <typename F>
double monotoneRoot(F f, double a, double b, double fa, double fb)
{
    if (fa == 0.0)
        return a;
    if (fb == 0.0)
        return b;
    std::uintmax_t iterations = 200;
    const auto [lo, hi] = boost::math::tools::toms748_solve(f, a, b, fa, fb,
                                                            boost::math::tools::eps_tolerance<double>(52), iterations);
    return 0.5 * (lo + hi);
}

/// The two contact groups of one roller, each balanced on its own: the screw pushed
/// towards +x loads (screw, left) against (nut, right); towards −x (screw, right) against
/// (nut, left). `shift` is the roller's combined displacement x ± tanα·y of that group.
struct RollerGroup
{
    const ContactLaw* screwLaw;
    const ContactLaw* nutLaw;
    const double* screwOffsets;
    const double* nutOffsets;
    int turns;
    int direction; // +1: the +x group, −1: the −x group

    // Screw flank interference of turn j: +x group X − Q − o, −x group P − X − o.
    double screwApproach(int j, double x, double shift) const
    {
        return direction > 0 ? x - shift - screwOffsets[j] : shift - x - screwOffsets[j];
    }
    double nutApproach(int j, double shift) const
    {
        return direction > 0 ? shift - nutOffsets[j] : -shift - nutOffsets[j];
    }
    double screwSum(double x, double shift) const
    {
        double sum = 0;
        for (int j = 0; j < turns; ++j)
            sum += screwLaw->force(screwApproach(j, x, shift));
        return sum;
    }
    double nutSum(double shift) const
    {
        double sum = 0;
        for (int j = 0; j < turns; ++j)
            sum += nutLaw->force(nutApproach(j, shift));
        return sum;
    }

    /// The shift that balances the group for screw position x: (shift, load carried).
    std::pair<double, double> balance(double x) const
    {
        // Screw contacts open for shift ≥ sFree (+x group) / ≤ sFree (−x); nut contacts
        // open for shift ≤ nFree (+x) / ≥ nFree (−x).
        double screwOpen = direction > 0 ? -kInfinity : kInfinity;
        double nutOpen = direction > 0 ? kInfinity : -kInfinity;
        for (int j = 0; j < turns; ++j)
        {
            if (direction > 0)
            {
                screwOpen = std::max(screwOpen, x - screwOffsets[j]);
                nutOpen = std::min(nutOpen, nutOffsets[j]);
            }
            else
            {
                screwOpen = std::min(screwOpen, screwOffsets[j] + x);
                nutOpen = std::max(nutOpen, -nutOffsets[j]);
            }
        }
        const double lo = std::min(screwOpen, nutOpen), hi = std::max(screwOpen, nutOpen);
        const bool floats = direction > 0 ? screwOpen <= nutOpen : nutOpen <= screwOpen;
        if (floats)
            return {std::clamp(0.0, lo, hi), 0.0};
        // imbalance = screw load − nut load: decreasing in the shift for +x, increasing for −x.
        auto imbalance = [&](double s) { return screwSum(x, s) - nutSum(s); };
        const double root = monotoneRoot(imbalance, lo, hi, imbalance(lo), imbalance(hi));
        return {root, screwSum(x, root)};
    }
};

RollerGroup group(const LoadModel& model, const GapOffsets& offsets, int roller, int direction)
{
    const std::size_t screwFlank = flankIndex(-direction), nutFlank = flankIndex(direction);
    const std::size_t first = static_cast<std::size_t>(roller) * static_cast<std::size_t>(model.turns);
    return {&model.screw[screwFlank], &model.nut[nutFlank], offsets.screw[screwFlank].data() + first,
            offsets.nut[nutFlank].data() + first, model.turns, direction};
}

} // namespace

double ContactLaw::force(double approach, double* derivative) const
{
    if (!(approach > 0.0))
    {
        if (derivative)
            *derivative = 0.0;
        return 0.0;
    }
    if (toothCompliance <= 0.0)
    {
        const double root = std::sqrt(approach);
        if (derivative)
            *derivative = 1.5 * stiffness * root;
        return stiffness * approach * root;
    }
    // δ = (F/κ)^{2/3} + c F, in u = F^{1/3}: δ = κ^{-2/3} u² + c u³ (convex, increasing).
    const double hertzTerm = std::pow(stiffness, -2.0 / 3.0);
    const double upper = std::min(std::sqrt(approach / hertzTerm), std::cbrt(approach / toothCompliance));
    const double u = boost::math::tools::newton_raphson_iterate(
        [&](double v) {
            return std::make_pair(hertzTerm * v * v + toothCompliance * v * v * v - approach,
                                  2.0 * hertzTerm * v + 3.0 * toothCompliance * v * v);
        },
        upper, 0.0, upper, 50);
    if (derivative)
        *derivative = u > 0.0 ? 1.0 / (2.0 / 3.0 * hertzTerm / u + toothCompliance) : 0.0;
    return u * u * u;
}

ThreadErrors ThreadErrors::none(int rollers, int turns)
{
    const std::vector<double> zero(static_cast<std::size_t>(rollers) * static_cast<std::size_t>(turns), 0.0);
    return {zero, zero, zero, zero, zero, zero};
}

LoadModel makeLoadModel(const Study& study, const ContactSet& contacts)
{
    LoadModel model;
    model.rollers = study.rollers.count;
    model.turns = engagedTurns(study);
    model.tanAlpha = std::tan(study.halfAngle);
    const double reduced = study.material.reducedModulus();
    for (const Body body : {Body::Screw, Body::Nut})
        for (const int facing : {-1, 1})
        {
            const ContactPoint& contact = contacts.get(body, facing);
            ContactLaw& law = (body == Body::Screw ? model.screw : model.nut)[flankIndex(facing)];
            law.clearance = contact.axialGap;
            double A = contact.A, B = contact.B;
            law.axialNormal = contact.axialNormal;
            if (study.model.curvatures == CurvatureSource::Article)
            {
                // The article: flank radii R = 0.5 d / (cos γ cos α), the nut's concave.
                const Part& part = body == Body::Screw ? study.screw : study.nut;
                const double cosAlpha = std::cos(study.halfAngle);
                const double partRadius = 0.5 * part.pitchDiameter / (std::cos(leadAngle(part, study.pitch)) * cosAlpha);
                const double rollerRadius = 0.5 * study.rollers.pitchDiameter /
                                            (std::cos(leadAngle(study.rollers, study.pitch)) * cosAlpha);
                // Principal planes aligned: around the axis and along the profile.
                const double along = study.rollers.flank == FlankShape::Arc ? 1.0 / study.rollers.profileRadius : 0.0;
                std::tie(A, B) = relativeCurvature((body == Body::Screw ? 1.0 : -1.0) / partRadius, 0.0,
                                                   1.0 / rollerRadius, along, 0.0);
                law.axialNormal = cosAlpha * std::cos(leadAngle(part, study.pitch));
            }
            try
            {
                law.hertz = hertzCoefficients(A, B, reduced);
            }
            catch (const NumericError& e)
            {
                throw InputError("rollers.profile", bodyName(body) + "–roller " + flankName(facing) + " flank: " +
                                                        e.what() + "; use the convex arc flank");
            }
            law.stiffness = law.hertz.stiffness() * std::pow(law.axialNormal, 2.5);
        }
    if (study.model.bodies == BodyModel::Elastic)
        addElasticCompliance(study, contacts, model);
    return model;
}

GapOffsets gapOffsets(const LoadModel& model, const ThreadErrors& e)
{
    const std::size_t count = static_cast<std::size_t>(model.rollers) * static_cast<std::size_t>(model.turns);
    GapOffsets o;
    for (std::size_t f = 0; f < 2; ++f)
    {
        const double facing = f == 1 ? 1.0 : -1.0;
        o.screw[f].resize(count);
        o.nut[f].resize(count);
        for (std::size_t k = 0; k < count; ++k)
        {
            o.screw[f][k] = model.screw[f].clearance + facing * (e.pitchScrew[k] - e.pitchRoller[k]) -
                            0.5 * model.tanAlpha * (e.diameterScrew[k] + e.diameterRoller[k]);
            o.nut[f][k] = model.nut[f].clearance + facing * (e.pitchNut[k] - e.pitchRoller[k]) -
                          0.5 * model.tanAlpha * (e.diameterRoller[k] - e.diameterNut[k]);
        }
    }
    return o;
}

FreePlay freePlay(const LoadModel& model, const GapOffsets& offsets)
{
    FreePlay play{-kInfinity, kInfinity};
    const int m = model.turns;
    for (int i = 0; i < model.rollers; ++i)
    {
        const std::size_t first = static_cast<std::size_t>(i) * static_cast<std::size_t>(m);
        auto minimum = [&](const std::vector<double>& v) {
            return *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(first),
                                     v.begin() + static_cast<std::ptrdiff_t>(first) + m);
        };
        play.positive = std::min(play.positive, minimum(offsets.screw[0]) + minimum(offsets.nut[1]));
        play.negative = std::max(play.negative, -minimum(offsets.nut[0]) - minimum(offsets.screw[1]));
    }
    return play;
}

Equilibrium solveRigid(const LoadModel& model, const GapOffsets& offsets, double force)
{
    const int n = model.rollers, m = model.turns;
    Equilibrium eq;
    eq.force = force;
    std::vector<RollerGroup> plus, minus;
    for (int i = 0; i < n; ++i)
    {
        plus.push_back(group(model, offsets, i, 1));
        minus.push_back(group(model, offsets, i, -1));
    }
    // Net axial force the rollers put on the screw against the load, as a function of X.
    auto screwForce = [&](double x) {
        double total = 0;
        for (int i = 0; i < n; ++i)
            total += plus[static_cast<std::size_t>(i)].balance(x).second -
                     minus[static_cast<std::size_t>(i)].balance(x).second;
        return total;
    };
    const FreePlay play = freePlay(model, offsets);
    double x = std::clamp(0.0, std::min(play.negative, play.positive), std::max(play.negative, play.positive));
    if (force != 0.0)
    {
        double softest = kInfinity;
        for (const auto& law : {model.screw[0], model.screw[1], model.nut[0], model.nut[1]})
            softest = std::min(softest, law.stiffness);
        double step = 2.0 * std::pow(std::abs(force) / (n * m * softest), 2.0 / 3.0);
        auto residual = [&](double position) {
            const double r = screwForce(position) - force;
            eq.history.push_back(std::abs(r));
            return r;
        };
        // Bracket from the onset of contact in the load's direction outwards.
        const double sign = force > 0 ? 1.0 : -1.0;
        double near = force > 0 ? play.positive : play.negative;
        double nearValue = residual(near);
        double far = near + sign * step, farValue = residual(far);
        for (int expand = 0; farValue * sign < 0; ++expand)
        {
            if (expand > 80)
                throw NumericError("rigid equilibrium: no screw position carries " + formatNumber(force) + " N");
            near = far;
            nearValue = farValue;
            step *= 2.0;
            far = near + sign * step;
            farValue = residual(far);
        }
        x = force > 0 ? monotoneRoot(residual, near, far, nearValue, farValue)
                      : monotoneRoot(residual, far, near, farValue, nearValue);
    }
    eq.screwDisplacement = x;
    eq.iterations = static_cast<int>(eq.history.size());
    const std::size_t count = static_cast<std::size_t>(n) * static_cast<std::size_t>(m);
    for (std::size_t f = 0; f < 2; ++f)
    {
        eq.screwLoad[f].assign(count, 0.0);
        eq.nutLoad[f].assign(count, 0.0);
    }
    double screwBalance = force;
    for (int i = 0; i < n; ++i)
    {
        const auto& up = plus[static_cast<std::size_t>(i)];
        const auto& down = minus[static_cast<std::size_t>(i)];
        const double q = up.balance(x).first, p = down.balance(x).first;
        // q = x_r + tanα y_r, p = x_r − tanα y_r.
        eq.rollerAxial.push_back(0.5 * (q + p));
        eq.rollerRadial.push_back(0.5 * (q - p) / model.tanAlpha);
        double axial = 0, radial = 0;
        for (int j = 0; j < m; ++j)
        {
            const std::size_t k = static_cast<std::size_t>(i) * static_cast<std::size_t>(m) + static_cast<std::size_t>(j);
            eq.screwLoad[0][k] = up.screwLaw->force(up.screwApproach(j, x, q));
            eq.nutLoad[1][k] = up.nutLaw->force(up.nutApproach(j, q));
            eq.screwLoad[1][k] = down.screwLaw->force(down.screwApproach(j, x, p));
            eq.nutLoad[0][k] = down.nutLaw->force(down.nutApproach(j, p));
            axial += eq.screwLoad[0][k] - eq.screwLoad[1][k] - eq.nutLoad[1][k] + eq.nutLoad[0][k];
            radial += eq.screwLoad[0][k] + eq.screwLoad[1][k] - eq.nutLoad[1][k] - eq.nutLoad[0][k];
            screwBalance -= eq.screwLoad[0][k] - eq.screwLoad[1][k];
        }
        eq.residual = std::max({eq.residual, std::abs(axial), std::abs(radial * model.tanAlpha)});
    }
    eq.residual = std::max(eq.residual, std::abs(screwBalance));
    if (!eq.history.empty())
        eq.history.push_back(std::abs(screwBalance));
    return eq;
}

Equilibrium solveEquilibrium(const LoadModel& model, const GapOffsets& offsets, double force, const Equilibrium* start)
{
    return model.elastic ? solveElastic(model, offsets, force, start) : solveRigid(model, offsets, force);
}

HertzContact contactStress(const ContactLaw& law, double axial)
{
    return hertzForForce(law.hertz, axial / law.axialNormal);
}

Stiffness stiffnessAt(const LoadModel& model, const GapOffsets& offsets, double load, double fraction,
                      Equilibrium* atLoad, Equilibrium* atSmallLoad)
{
    const Equilibrium small = solveEquilibrium(model, offsets, fraction * load);
    const Equilibrium full = solveEquilibrium(model, offsets, load, &small);
    Stiffness s;
    s.load = load;
    s.displacement = full.screwDisplacement;
    s.smallLoadDisplacement = small.screwDisplacement;
    s.lostMotion = full.screwDisplacement - small.screwDisplacement;
    s.stiffness = load / s.lostMotion; // the article's K_X = F_X / X_vK
    if (atLoad)
        *atLoad = full;
    if (atSmallLoad)
        *atSmallLoad = small;
    return s;
}

} // namespace verstak::prs
