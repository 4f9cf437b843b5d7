#include "sdre/result.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace verstak::sdre {

const ControllerResult* Result::find(const std::string& name) const
{
    for (const auto& controller : controllers)
        if (controller.name == name)
            return &controller;
    return nullptr;
}

std::vector<double> stateNorms(const ControllerResult& result)
{
    std::vector<double> norms;
    norms.reserve(result.x.size());
    for (const auto& x : result.x)
        norms.push_back(x.norm());
    return norms;
}

double settlingTime(const ControllerResult& result, double fraction)
{
    if (result.x.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const auto norms = stateNorms(result);
    const double band = fraction * norms.front();
    // Walk back from the end to the last sample outside the band.
    std::size_t first = norms.size();
    while (first > 0 && norms[first - 1] <= band)
        --first;
    if (first == norms.size())
        return std::numeric_limits<double>::quiet_NaN();
    return result.t[first];
}

double maxAbsControl(const ControllerResult& result)
{
    double largest = 0.0;
    for (const auto& u : result.u)
        largest = std::max(largest, u.cwiseAbs().maxCoeff());
    return largest;
}

double maxAbsHamiltonian(const ControllerResult& result)
{
    double largest = 0.0;
    for (double h : result.H)
        largest = std::max(largest, std::abs(h));
    return largest;
}

namespace {

template <typename Vector>
Json vectorsJson(const std::vector<Vector>& vectors)
{
    Json rows = Json::array();
    for (const auto& v : vectors)
        rows.push_back(verstak::toJson(Eigen::VectorXd(v)));
    return rows;
}

} // namespace

Json toJson(const ControllerResult& result)
{
    Json out = {
        {"t", result.t},
        {"x", vectorsJson(result.x)},
        {"u", vectorsJson(result.u)},
        {"J", result.J},
        {"H", result.H},
        {"J_final", result.J_final},
    };
    if (result.kind == ControllerKind::Suboptimal)
    {
        Json s = Json::array();
        for (const auto& matrix : result.s)
            s.push_back(verstak::toJson(matrix));
        out["s"] = std::move(s);
    }
    // Eigenvalues as [re, im] pairs per sample: JSON has no complex numbers.
    Json eigenvalues = Json::array();
    for (const auto& values : result.eigenvalues)
    {
        Json pairs = Json::array();
        for (Eigen::Index i = 0; i < values.size(); ++i)
            pairs.push_back(Json::array({values(i).real(), values(i).imag()}));
        eigenvalues.push_back(std::move(pairs));
    }
    out["eigenvalues"] = std::move(eigenvalues);
    out["warnings"] = result.warnings;
    return out;
}

Json resultJson(const Study& study, const Result& result)
{
    Json controllers = Json::object();
    for (const auto& controller : result.controllers)
        controllers[controller.name] = toJson(controller);
    return {{"domain", "sdre"}, {"study", study.name}, {"controllers", std::move(controllers)}};
}

} // namespace verstak::sdre
