// P4: the fuzzy deviation regulator on fuzzylite 6. Two inputs (normalised deviations of
// Xd and Xw from their set-points), one output dD (the direction to move the distillate
// flow); the variables' ranges, their membership functions and the rule base are the
// study's (FuzzySpec).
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
    /// Builds the engine from checked variables (checkFuzzyVariables) and the rules; a rule
    /// fuzzylite cannot parse is an InputError naming "<where>.rules[i]" and quoting it.
    FuzzyRegulator(const FuzzySpec& spec, const std::string& where);
    ~FuzzyRegulator();
    FuzzyRegulator(const FuzzyRegulator&) = delete;
    FuzzyRegulator& operator=(const FuzzyRegulator&) = delete;

    /// dD for the deviations (each clipped to its variable's range); 0 when no rule fires.
    double evaluate(double xdDeviation, double xwDeviation);

private:
    std::unique_ptr<fl::Engine> engine_;
    fl::InputVariable* xd_ = nullptr;
    fl::InputVariable* xw_ = nullptr;
    fl::OutputVariable* dD_ = nullptr;
};

/// The membership-function shapes a term may have: "triangle", "trapezoid", "ramp".
std::vector<std::string> fuzzyShapes();
/// Check the variables (Xd, Xw, dD; unique term names; a shape's points ordered and inside
/// the variable's range); InputError naming "<where>.variables.<var>.terms[i] '<term>'".
void checkFuzzyVariables(const std::vector<FuzzyVariable>& variables, const std::string& where);
/// "fuzzy" of the study root (defaults for what is left out), checked: variables, then the
/// rules against them.
FuzzySpec parseFuzzy(const JsonField& root, const std::string& source);
Json fuzzyJson(const FuzzySpec& spec);

} // namespace verstak::column
