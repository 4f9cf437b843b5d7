#include "column/fuzzy.h"

#include "column/study_fields.h"
#include "common/error.h"
#include "common/output.h"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace verstak::column {
namespace {

const char* const kVariableNames[] = {"Xd", "Xw", "dD"};

std::size_t pointCount(const std::string& shape)
{
    return shape == "triangle" ? 3 : shape == "trapezoid" ? 4 : shape == "ramp" ? 2 : 0;
}

fl::Term* makeTerm(const FuzzyTerm& t)
{
    const auto& p = t.points;
    if (t.shape == "triangle")
        return new fl::Triangle(t.name, p[0], p[1], p[2]);
    if (t.shape == "trapezoid")
        return new fl::Trapezoid(t.name, p[0], p[1], p[2], p[3]);
    return new fl::Ramp(t.name, p[0], p[1]);
}

FuzzyTerm term(const char* name, const char* shape, std::vector<double> points)
{
    return {name, shape, std::move(points)};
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

std::vector<FuzzyVariable> defaultFuzzyVariables()
{
    auto deviation = [](const char* name) {
        return FuzzyVariable{name, -1.0, 1.0,
                             {term("low", "ramp", {0.0, -1.0}), term("ok", "triangle", {-0.5, 0.0, 0.5}),
                              term("high", "ramp", {0.0, 1.0})}};
    };
    return {deviation("Xd"), deviation("Xw"),
            FuzzyVariable{"dD", -1.0, 1.0,
                          {term("decrease_much", "triangle", {-1.0, -1.0, -0.5}),
                           term("decrease", "triangle", {-1.0, -0.5, 0.0}), term("hold", "triangle", {-0.5, 0.0, 0.5}),
                           term("increase", "triangle", {0.0, 0.5, 1.0}),
                           term("increase_much", "triangle", {0.5, 1.0, 1.0})}}};
}

std::vector<std::string> fuzzyShapes() { return {"triangle", "trapezoid", "ramp"}; }

void checkFuzzyVariables(const std::vector<FuzzyVariable>& variables, const std::string& where)
{
    if (variables.size() != 3)
        throw InputError(where + ".variables", "expected the variables Xd, Xw (inputs) and dD (output)");
    for (std::size_t v = 0; v < 3; ++v) {
        const FuzzyVariable& var = variables[v];
        const std::string path = where + ".variables." + kVariableNames[v];
        if (var.name != kVariableNames[v])
            throw InputError(path, "expected variable " + std::string(kVariableNames[v]) + ", found '" + var.name + "'");
        if (!(std::isfinite(var.low) && std::isfinite(var.high) && var.low < var.high))
            throw InputError(path + ".range", "needs low < high, found [" + formatNumber(var.low) + ", " +
                                                  formatNumber(var.high) + "]");
        if (var.terms.empty())
            throw InputError(path + ".terms", "needs at least one term");
        std::set<std::string> names;
        for (std::size_t i = 0; i < var.terms.size(); ++i) {
            const FuzzyTerm& t = var.terms[i];
            const std::string at = path + ".terms[" + std::to_string(i) + "] '" + t.name + "'";
            if (t.name.empty() || !std::all_of(t.name.begin(), t.name.end(), [](char c) {
                    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                }))
                throw InputError(at, "a term name needs letters, digits or '_' (it is a word of the rules)");
            if (t.name == "is" || t.name == "and" || t.name == "or" || t.name == "then" || t.name == "if" ||
                t.name == "not" || t.name == "very" || t.name == "somewhat")
                throw InputError(at, "'" + t.name + "' is a word of the rule language; choose another name");
            if (!names.insert(t.name).second)
                throw InputError(at, "the variable already has a term '" + t.name + "'");
            const std::size_t need = pointCount(t.shape);
            if (need == 0)
                throw InputError(at, "unknown shape '" + t.shape + "' (use triangle, trapezoid or ramp)");
            if (t.points.size() != need)
                throw InputError(at, "a " + t.shape + " has " + std::to_string(need) + " points, found " +
                                         std::to_string(t.points.size()));
            for (double p : t.points) {
                if (!std::isfinite(p))
                    throw InputError(at, "points must be finite numbers");
                if (p < var.low || p > var.high)
                    throw InputError(at, "point " + formatNumber(p) + " is outside the range [" +
                                             formatNumber(var.low) + ", " + formatNumber(var.high) + "] of " +
                                             var.name);
            }
            if (t.shape == "ramp") {
                if (t.points[0] == t.points[1])
                    throw InputError(at, "a ramp needs start ≠ end");
                continue;
            }
            for (std::size_t k = 1; k < need; ++k)
                if (t.points[k] < t.points[k - 1])
                    throw InputError(at, "the " + t.shape + "'s points must not decrease (" +
                                             std::string(need == 3 ? "a ≤ b ≤ c" : "a ≤ b ≤ c ≤ d") + "), found " +
                                             formatNumber(t.points[k - 1]) + " before " + formatNumber(t.points[k]));
            if (!(t.points.front() < t.points.back()))
                throw InputError(at, "the " + t.shape + " has no width (first point = last point)");
        }
    }
}

FuzzyRegulator::FuzzyRegulator(const FuzzySpec& spec, const std::string& where)
    : engine_(std::make_unique<fl::Engine>("P4"))
{
    fl::fuzzylite::setLogging(false);
    checkFuzzyVariables(spec.variables, where);
    auto input = [&](const FuzzyVariable& v) {
        auto* variable = new fl::InputVariable(v.name, v.low, v.high);
        variable->setLockValueInRange(true);
        for (const FuzzyTerm& t : v.terms)
            variable->addTerm(makeTerm(t));
        engine_->addInputVariable(variable);
        return variable;
    };
    xd_ = input(spec.variables[0]);
    xw_ = input(spec.variables[1]);
    const FuzzyVariable& out = spec.variables[2];
    dD_ = new fl::OutputVariable(out.name, out.low, out.high);
    for (const FuzzyTerm& t : out.terms)
        dD_->addTerm(makeTerm(t));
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
    if (spec.rules.empty())
        throw InputError(where + ".rules", "the rule base is empty; give at least one rule such as "
                                           "\"if Xd is ok and Xw is ok then dD is hold\"");
    auto termList = [](const FuzzyVariable& v) {
        std::string s;
        for (const FuzzyTerm& t : v.terms)
            s += (s.empty() ? "" : "/") + t.name;
        return s;
    };
    for (std::size_t i = 0; i < spec.rules.size(); ++i) {
        const std::string field = where + ".rules[" + std::to_string(i) + "]";
        try {
            block->addRule(fl::Rule::parse(spec.rules[i], engine_.get()));
        } catch (const fl::Exception& e) {
            // fuzzylite's message carries a source location after a newline; keep the first line.
            std::string message = e.getWhat();
            message = message.substr(0, message.find('\n'));
            throw InputError(field, "cannot parse rule \"" + spec.rules[i] + "\": " + message + " (inputs Xd: " +
                                        termList(spec.variables[0]) + ", Xw: " + termList(spec.variables[1]) +
                                        "; output dD: " + termList(spec.variables[2]) + ")");
        }
    }
    std::string status;
    if (!engine_->isReady(&status))
        throw InputError(where, "the fuzzy engine is not complete: " + status);
}

FuzzyRegulator::~FuzzyRegulator() = default;

double FuzzyRegulator::evaluate(double xdDeviation, double xwDeviation)
{
    xd_->setValue(std::clamp(xdDeviation, xd_->getMinimum(), xd_->getMaximum()));
    xw_->setValue(std::clamp(xwDeviation, xw_->getMinimum(), xw_->getMaximum()));
    engine_->process();
    const double out = dD_->getValue();
    return std::isfinite(out) ? out : 0.0;
}

FuzzySpec parseFuzzy(const JsonField& root, const std::string& source)
{
    using namespace fields;
    FuzzySpec spec;
    spec.rules = defaultFuzzyRules();
    spec.variables = defaultFuzzyVariables();
    if (auto f = root.optional("fuzzy")) {
        rejectUnknownFields(*f, {"rules", "variables", "xd_scale", "xw_scale", "gain", "delta_max_kmol_h", "bleed_s"});
        if (f->has("rules"))
            spec.rules = (*f)["rules"].strings();
        if (auto vars = f->optional("variables")) {
            rejectUnknownFields(*vars, {"Xd", "Xw", "dD"});
            for (FuzzyVariable& v : spec.variables) {
                auto entry = vars->optional(v.name);
                if (!entry)
                    continue;
                rejectUnknownFields(*entry, {"range", "terms"});
                if (entry->has("range")) {
                    const std::vector<double> range = (*entry)["range"].numbers();
                    if (range.size() != 2)
                        (*entry)["range"].fail("expected [low, high]");
                    v.low = range[0];
                    v.high = range[1];
                }
                if (entry->has("terms")) {
                    const JsonField terms = (*entry)["terms"];
                    v.terms.clear();
                    for (std::size_t i = 0; i < terms.size(); ++i) {
                        rejectUnknownFields(terms[i], {"name", "shape", "points"});
                        v.terms.push_back({terms[i]["name"].string(), terms[i]["shape"].string(),
                                           terms[i]["points"].numbers()});
                    }
                }
            }
        }
        spec.xdScale = optionalPositive(*f, "xd_scale", spec.xdScale);
        spec.xwScale = optionalPositive(*f, "xw_scale", spec.xwScale);
        spec.gain = optionalNonNegative(*f, "gain", spec.gain);
        spec.deltaMax_kmol_h = optionalPositive(*f, "delta_max_kmol_h", spec.deltaMax_kmol_h);
        spec.bleed_s = optionalNonNegative(*f, "bleed_s", spec.bleed_s);
    }
    FuzzyRegulator check(spec, (source.empty() ? "" : source + ": ") + "fuzzy");
    return spec;
}

Json fuzzyJson(const FuzzySpec& spec)
{
    Json variables = Json::object();
    for (const FuzzyVariable& v : spec.variables) {
        Json terms = Json::array();
        for (const FuzzyTerm& t : v.terms)
            terms.push_back({{"name", t.name}, {"shape", t.shape}, {"points", t.points}});
        variables[v.name] = {{"range", {v.low, v.high}}, {"terms", terms}};
    }
    return {{"rules", spec.rules},
            {"variables", variables},
            {"xd_scale", spec.xdScale},
            {"xw_scale", spec.xwScale},
            {"gain", spec.gain},
            {"delta_max_kmol_h", spec.deltaMax_kmol_h},
            {"bleed_s", spec.bleed_s}};
}

} // namespace verstak::column
