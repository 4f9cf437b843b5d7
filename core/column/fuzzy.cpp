#include "column/fuzzy.h"

#include "common/error.h"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>

namespace verstak::column {
namespace {

fl::InputVariable* deviationInput(const char* name)
{
    auto* v = new fl::InputVariable(name, -1.0, 1.0);
    v->setLockValueInRange(true);
    v->addTerm(new fl::Ramp("low", 0.0, -1.0));
    v->addTerm(new fl::Triangle("ok", -0.5, 0.0, 0.5));
    v->addTerm(new fl::Ramp("high", 0.0, 1.0));
    return v;
}

} // namespace

std::vector<std::string> defaultFuzzyRules()
{
    // Act only on a product that is off (Xd low, Xw high): a product purer than its target
    // is no reason to move D, and chasing both set-points at once limit-cycles around the
    // sharp split of these easily separated amines (measured).
    return {
        "if Xd is low and Xw is low then dD is decrease_much",
        "if Xd is low and Xw is ok then dD is decrease",
        "if Xd is low and Xw is high then dD is hold",
        "if Xd is ok and Xw is low then dD is hold",
        "if Xd is ok and Xw is ok then dD is hold",
        "if Xd is ok and Xw is high then dD is increase",
        "if Xd is high and Xw is low then dD is hold",
        "if Xd is high and Xw is ok then dD is hold",
        "if Xd is high and Xw is high then dD is increase_much",
    };
}

FuzzyRegulator::FuzzyRegulator(const std::vector<std::string>& rules, const std::string& where)
    : engine_(std::make_unique<fl::Engine>("P4"))
{
    fl::fuzzylite::setLogging(false);
    xd_ = deviationInput("Xd");
    xw_ = deviationInput("Xw");
    engine_->addInputVariable(xd_);
    engine_->addInputVariable(xw_);
    dD_ = new fl::OutputVariable("dD", -1.0, 1.0);
    dD_->addTerm(new fl::Triangle("decrease_much", -1.0, -1.0, -0.5));
    dD_->addTerm(new fl::Triangle("decrease", -1.0, -0.5, 0.0));
    dD_->addTerm(new fl::Triangle("hold", -0.5, 0.0, 0.5));
    dD_->addTerm(new fl::Triangle("increase", 0.0, 0.5, 1.0));
    dD_->addTerm(new fl::Triangle("increase_much", 0.5, 1.0, 1.0));
    dD_->setAggregation(new fl::Maximum);
    dD_->setDefuzzifier(new fl::Centroid(200));
    dD_->setDefaultValue(0.0);
    engine_->addOutputVariable(dD_);

    auto* block = new fl::RuleBlock("rules");
    block->setConjunction(new fl::Minimum);
    block->setDisjunction(new fl::Maximum);
    block->setImplication(new fl::Minimum);
    block->setActivation(new fl::General);
    engine_->addRuleBlock(block);
    if (rules.empty())
        throw InputError(where, "the rule base is empty; give at least one rule such as "
                                "\"if Xd is ok and Xw is ok then dD is hold\"");
    for (std::size_t i = 0; i < rules.size(); ++i) {
        const std::string field = where + "[" + std::to_string(i) + "]";
        try {
            block->addRule(fl::Rule::parse(rules[i], engine_.get()));
        } catch (const fl::Exception& e) {
            // fuzzylite's message carries a source location after a newline; keep the first line.
            std::string message = e.getWhat();
            message = message.substr(0, message.find('\n'));
            throw InputError(field, "cannot parse rule \"" + rules[i] + "\": " + message +
                                        " (inputs Xd, Xw: low/ok/high; output dD: decrease_much, decrease, hold, "
                                        "increase, increase_much)");
        }
    }
    std::string status;
    if (!engine_->isReady(&status))
        throw InputError(where, "the fuzzy engine is not complete: " + status);
}

FuzzyRegulator::~FuzzyRegulator() = default;

double FuzzyRegulator::evaluate(double xdDeviation, double xwDeviation)
{
    xd_->setValue(std::clamp(xdDeviation, -1.0, 1.0));
    xw_->setValue(std::clamp(xwDeviation, -1.0, 1.0));
    engine_->process();
    const double out = dD_->getValue();
    return std::isfinite(out) ? out : 0.0;
}

} // namespace verstak::column
