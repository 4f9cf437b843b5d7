// The INS run's figures and tables, built from result.json.
#pragma once

#include "common/output.h"
#include "ins/study.h"

namespace verstak::ins {

/// Display unit of a state (angles in arc-minutes, drifts in °/h, biases in mg) and the
/// factor from SI.
struct DisplayUnit
{
    std::string unit;
    double factor = 1.0;
};
DisplayUnit displayUnit(const std::string& stateId);
std::string stateTitle(const std::string& stateId);

/// A JSON array of numbers, each times `factor`.
std::vector<double> numbers(const Json& array, double factor = 1.0);
/// The i-th colour of the INS figures' palette.
std::string colour(std::size_t i);

/// The figures and tables of a study on recorded logs (log/figures.cpp).
RunOutput makeLogRunOutput(const Study& study, const Json& result);

} // namespace verstak::ins
