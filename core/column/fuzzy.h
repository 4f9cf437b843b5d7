// P4: the fuzzy deviation regulator on fuzzylite 6. Two inputs (normalised deviations of
// Xd and Xw from their set-points), one output dD (the direction to move the distillate
// flow); the variables and terms are fixed (see FuzzySpec), the rule base is the study's.
#pragma once

#include "column/study.h"

#include <memory>
#include <string>
#include <vector>

namespace fl {
class Engine;
class InputVariable;
class OutputVariable;
} // namespace fl

namespace verstak::column {

class FuzzyRegulator
{
public:
    /// Builds the engine; a rule fuzzylite cannot parse is an InputError naming
    /// "<where>[i]" and quoting the rule.
    FuzzyRegulator(const std::vector<std::string>& rules, const std::string& where);
    ~FuzzyRegulator();
    FuzzyRegulator(const FuzzyRegulator&) = delete;
    FuzzyRegulator& operator=(const FuzzyRegulator&) = delete;

    /// dD in [−1, 1] for the deviations (clipped to [−1, 1]); 0 when no rule fires.
    double evaluate(double xdDeviation, double xwDeviation);

private:
    std::unique_ptr<fl::Engine> engine_;
    fl::InputVariable* xd_ = nullptr;
    fl::InputVariable* xw_ = nullptr;
    fl::OutputVariable* dD_ = nullptr;
};

} // namespace verstak::column
