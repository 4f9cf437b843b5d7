// Column domain building blocks against independent values: IAPWS-IF97 verification
// tables, the ChemSep-derived saturation table (computed separately in Python), Raoult
// bubble points, the PID's anti-windup and bumpless transfer in closed form, the fuzzy
// rule base's parse errors, and the study parser's field-named errors.
#include "column/fuzzy.h"
#include "column/mixture.h"
#include "column/pid.h"
#include "column/study.h"
#include "column/thermo.h"
#include "common/error.h"
#include "io/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace verstak;
using namespace verstak::column;

namespace {

Json articleJson()
{
    return loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/column/article.json");
}

/// The message of the InputError that parsing `study` throws ("" if none).
std::string parseError(const Json& study)
{
    try {
        parseStudy(study, "bad.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return {};
}

const ComponentSpec& amine(int i)
{
    static const std::vector<ComponentSpec> amines = {*databankComponent("MEA"), *databankComponent("DEA"),
                                                      *databankComponent("TEA")};
    return amines[static_cast<std::size_t>(i)];
}

double saturationTemperature(int i, double P) { return column::saturationTemperature(amine(i), P); }

} // namespace

TEST(ColumnThermo, SteamSaturationMatchesIf97VerificationTables)
{
    // IAPWS R7-97(2012) Tables 35 and 36.
    EXPECT_NEAR(steamSaturationPressure(300.0), 0.353658941e-2, 1e-11);
    EXPECT_NEAR(steamSaturationPressure(500.0), 0.263889776e1, 1e-8);
    EXPECT_NEAR(steamSaturationPressure(600.0), 0.123443146e2, 1e-7);
    EXPECT_NEAR(steamSaturationTemperature(0.1), 0.372755919e3, 1e-6);
    EXPECT_NEAR(steamSaturationTemperature(1.0), 0.453035632e3, 1e-6);
    EXPECT_NEAR(steamSaturationTemperature(10.0), 0.584149488e3, 1e-6);
    // Latent heat (Watson): 2015 kJ/kg at 1 MPa in the steam tables; within 2 %.
    EXPECT_NEAR(steamLatentHeat(steamSaturationTemperature(1.0)) / 2015.3e3, 1.0, 0.02);
}

TEST(ColumnThermo, AmineSaturationMatchesTheDerivedTable)
{
    // resources/ethanolamines/derived_tsat_vs_pressure.csv (0.1 K rounding).
    const double p10 = 1333.2, p760 = 101324.7;
    EXPECT_NEAR(saturationTemperature(0, p10), 341.7, 0.1);
    EXPECT_NEAR(saturationTemperature(1, p10), 424.5, 0.1);
    EXPECT_NEAR(saturationTemperature(2, p10), 478.8, 0.1);
    EXPECT_NEAR(saturationTemperature(0, p760), 443.4, 0.1);
    EXPECT_NEAR(saturationTemperature(1, p760), 541.2, 0.1);
    EXPECT_NEAR(saturationTemperature(2, p760), 609.2, 0.1);
    // Consistent with the databank's normal boiling points (TEA decomposes near its Tb,
    // the listed values span 608.6–623 K).
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(saturationTemperature(i, 101325.0), amine(i).normalBoilingPoint, 4.0) << amine(i).name;
}

TEST(ColumnThermo, BubblePointsAtColumnPressureAreOrderedAndSatisfyRaoult)
{
    const Study study = parseStudy(articleJson(), "article.json");
    const Mixture mixture(study.vle, study.components);
    auto bubble = [&](std::vector<double> x, double P) { return mixture.bubbleTemperature(x.data(), P); };
    for (const ColumnSpec& column : study.columns) {
        const double P = column.pressure_kPa * 1000.0;
        const double mea = bubble({1.0, 0.0, 0.0}, P);
        const double dea = bubble({0.0, 1.0, 0.0}, P);
        const double tea = bubble({0.0, 0.0, 1.0}, P);
        EXPECT_LT(mea, dea);
        EXPECT_LT(dea, tea);
        // Pure bubble point = saturation temperature; both ≥ 60 K below the normal boiling point (vacuum).
        EXPECT_NEAR(mea, saturationTemperature(0, P), 1e-6);
        EXPECT_LT(tea, amine(2).normalBoilingPoint - 60.0);
        // A mixture boils between its pure components and satisfies Σ xᵢ Psatᵢ(T) = P.
        const std::vector<double> x{0.2, 0.5, 0.3};
        const double T = bubble(x, P);
        EXPECT_GT(T, mea);
        EXPECT_LT(T, tea);
        double sum = 0.0;
        for (int i = 0; i < 3; ++i)
            sum += x[static_cast<std::size_t>(i)] * vapourPressure(amine(i), T);
        EXPECT_NEAR(sum / P, 1.0, 1e-9);
        // Raoult's vapour sums to 1 at the bubble point.
        std::vector<double> y(3);
        mixture.vapour(x.data(), T, P, y.data());
        EXPECT_NEAR(y[0] + y[1] + y[2], 1.0, 1e-9);
    }
}

TEST(ColumnPid, AntiWindupLeavesTheLimitAtOnceWhenTheErrorReverses)
{
    Pid pid({1.0, 10.0, 0.0}, false, 0.0, 10.0);
    pid.track(0.0, 1.0, 0.0);
    for (int k = 0; k < 1000; ++k)
        pid.update(1.0, 0.0, 1.0);            // e = +1 for 1000 s: unlimited PI would reach 101
    EXPECT_DOUBLE_EQ(pid.output(), 10.0);
    // Back-calculated integral = 10 − P = 9. Error −1: P = −1, I = 9 − 0.1 → 7.9.
    EXPECT_NEAR(pid.update(1.0, 2.0, 1.0), 7.9, 1e-12);
}

TEST(ColumnPid, BumplessTransferAndRetuning)
{
    Pid pid({2.0, 20.0, 0.0}, false, 0.0, 100.0);
    pid.track(42.0, 5.0, 3.0);                // manual at 42 %, e = 2
    // First automatic sample: 42 + one integral increment kp·e·dt/Ti = 0.2.
    EXPECT_NEAR(pid.update(5.0, 3.0, 1.0), 42.2, 1e-12);
    // Retuning keeps the output; the next sample moves by the new increment 5·2·1/40.
    pid.setTuning({5.0, 40.0, 0.0}, 5.0, 3.0);
    EXPECT_NEAR(pid.update(5.0, 3.0, 1.0), 42.2 + 0.25, 1e-12);
    // Direct action: PV above SP raises the output.
    Pid direct({1.0, 0.0, 0.0}, true, 0.0, 100.0);
    direct.track(50.0, 1.0, 1.0);
    EXPECT_NEAR(direct.update(1.0, 3.0, 1.0), 52.0, 1e-12);
    // Derivative acts on the measurement: a set-point step moves P only.
    Pid pd({1.0, 0.0, 10.0}, false, -100.0, 100.0);
    pd.track(0.0, 0.0, 0.0);
    EXPECT_NEAR(pd.update(1.0, 0.0, 1.0), 1.0, 1e-12);
}

TEST(ColumnFuzzy, RuleBaseErrorsNameTheRule)
{
    FuzzySpec spec;
    spec.variables = defaultFuzzyVariables();
    spec.rules = defaultFuzzyRules();
    spec.rules[1] = "if Xd is lowish and Xw is ok then dD is decrease";
    try {
        FuzzyRegulator p4(spec, "fuzzy");
        FAIL() << "an unknown term was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where(), "fuzzy.rules[1]");
        EXPECT_NE(std::string(e.what()).find("lowish"), std::string::npos) << e.what();
    }
    spec.rules = defaultFuzzyRules();
    spec.rules[4] = "if Xd is ok and Xq is ok then dD is hold";
    EXPECT_THROW(FuzzyRegulator(spec, "fuzzy"), InputError);
    spec.rules[4] = "Xd ok then hold";
    EXPECT_THROW(FuzzyRegulator(spec, "fuzzy"), InputError);
    spec.rules.clear();
    EXPECT_THROW(FuzzyRegulator(spec, "fuzzy"), InputError);

    Json study = articleJson();
    study["fuzzy"]["rules"][2] = "if Xd is low and Xw is high then dD is faster";
    EXPECT_NE(parseError(study).find("fuzzy.rules[2]"), std::string::npos) << parseError(study);
}

TEST(ColumnFuzzy, DefaultRulesMoveTheDistillateTheRightWay)
{
    FuzzySpec spec;
    spec.variables = defaultFuzzyVariables();
    spec.rules = defaultFuzzyRules();
    FuzzyRegulator p4(spec, "fuzzy");
    EXPECT_NEAR(p4.evaluate(0.0, 0.0), 0.0, 1e-9);       // on target: hold (symmetric term)
    EXPECT_GT(p4.evaluate(0.0, 1.0), 0.3);               // light key lost in the bottoms: more D
    EXPECT_LT(p4.evaluate(-1.0, 0.0), -0.3);             // heavies in the distillate: less D
    EXPECT_GT(p4.evaluate(1.0, 1.0), p4.evaluate(0.0, 1.0)); // both say "more": move faster
}

TEST(ColumnStudy, RoundTripsThroughJson)
{
    const Study a = parseStudy(articleJson(), "article.json");
    const Study b = parseStudy(toJson(a), "round trip");
    EXPECT_EQ(toJson(a), toJson(b));
    EXPECT_EQ(b.columns.size(), 2u);
    EXPECT_EQ(b.scenario.disturbances.size(), a.scenario.disturbances.size());
}

TEST(ColumnStudy, BadInputGetsFieldNamedErrors)
{
    Json s = articleJson();
    s["scenario"]["feed_kmol_h"] = -5.0;
    EXPECT_NE(parseError(s).find("scenario.feed_kmol_h: must be positive"), std::string::npos) << parseError(s);

    s = articleJson();
    s["columns"][1]["xd_target"] = 0.004;                       // Xd ≤ Xw
    EXPECT_NE(parseError(s).find("impossible targets"), std::string::npos) << parseError(s);
    EXPECT_NE(parseError(s).find("columns[1]"), std::string::npos) << parseError(s);

    s = articleJson();                                           // a ramp that drives the feed negative
    s["scenario"]["disturbances"] = Json::array({{{"signal", "F"}, {"kind", "ramp"}, {"start_s", 100},
                                                  {"end_s", 1000}, {"amplitude", -30}}});
    EXPECT_NE(parseError(s).find("flows must be positive"), std::string::npos) << parseError(s);

    s = articleJson();
    s["columns"][0]["hetp"] = 0.5;                               // typo
    EXPECT_NE(parseError(s).find("columns[0].hetp"), std::string::npos) << parseError(s);

    s = articleJson();
    s["columns"][0]["hetp_m"] = 10.0;                            // < 2 stages
    EXPECT_NE(parseError(s).find("columns[0].hetp_m"), std::string::npos) << parseError(s);

    s = articleJson();
    s["limits"]["AT-999"] = {0.1, 0.2};
    EXPECT_NE(parseError(s).find("limits.AT-999: unknown tag"), std::string::npos) << parseError(s);

    s = articleJson();
    s["loops"]["FC-103"] = {{"kp", -1.0}};
    EXPECT_NE(parseError(s).find("loops.FC-103.kp"), std::string::npos) << parseError(s);

    s = articleJson();
    s["scenario"]["x_MEA"] = 0.001;                              // below stage 1's xw target: no D by (1)
    EXPECT_NE(parseError(s).find("outside (xw, xd)"), std::string::npos) << parseError(s);

    s = articleJson();
    s["scenario"]["disturbances"][0]["kind"] = "wobble";
    EXPECT_NE(parseError(s).find("scenario.disturbances[0].kind"), std::string::npos) << parseError(s);

    s = articleJson();
    s["domain"] = "sdre";
    EXPECT_FALSE(parseError(s).empty());
}

TEST(ColumnFuzzy, BadMembershipFunctionsAreRefusedNamingTheTerm)
{
    auto terms = [](Json list) { return Json{{"terms", list}}; };
    // A trapezoid whose points go back (a ≤ b ≤ c ≤ d broken).
    Json s = articleJson();
    s["fuzzy"]["variables"]["Xw"] = terms(Json::array({{{"name", "low"}, {"shape", "ramp"}, {"points", {0.0, -1.0}}},
                                                       {{"name", "ok"}, {"shape", "trapezoid"}, {"points", {-0.5, 0.1, 0.0, 0.5}}},
                                                       {{"name", "high"}, {"shape", "ramp"}, {"points", {0.0, 1.0}}}}));
    std::string error = parseError(s);
    EXPECT_NE(error.find("fuzzy.variables.Xw.terms[1] 'ok'"), std::string::npos) << error;
    EXPECT_NE(error.find("must not decrease"), std::string::npos) << error;
    // A term outside its variable's range.
    s = articleJson();
    s["fuzzy"]["variables"]["Xd"] = terms(Json::array({{{"name", "low"}, {"shape", "ramp"}, {"points", {0.0, -1.0}}},
                                                       {{"name", "ok"}, {"shape", "triangle"}, {"points", {-0.5, 0.0, 0.5}}},
                                                       {{"name", "high"}, {"shape", "ramp"}, {"points", {0.0, 1.5}}}}));
    error = parseError(s);
    EXPECT_NE(error.find("fuzzy.variables.Xd.terms[2] 'high'"), std::string::npos) << error;
    EXPECT_NE(error.find("outside the range"), std::string::npos) << error;
    // A rule naming a term the edit removed is refused at the rule.
    s = articleJson();
    s["fuzzy"]["variables"]["dD"] = terms(Json::array({{{"name", "less"}, {"shape", "triangle"}, {"points", {-1.0, -0.5, 0.0}}},
                                                       {{"name", "hold"}, {"shape", "triangle"}, {"points", {-0.5, 0.0, 0.5}}},
                                                       {{"name", "more"}, {"shape", "triangle"}, {"points", {0.0, 0.5, 1.0}}}}));
    error = parseError(s);
    EXPECT_NE(error.find("fuzzy.rules[0]"), std::string::npos) << error;
}

TEST(ColumnFuzzy, AnEditedOutputTermMovesTheCentroidAsComputedByHand)
{
    // Xd on target, Xw at +1: only "Xd is ok and Xw is high → increase" fires, fully, so dD is
    // the centroid of the "increase" triangle: (a + b + c)/3 — 0.5 by default, 0.6 for (0, 0.8, 1).
    Json s = articleJson();
    Study study = parseStudy(s, "article.json");
    FuzzyRegulator p4(study.fuzzy, "fuzzy");
    EXPECT_NEAR(p4.evaluate(0.0, 1.0), 0.5, 2e-3);
    study.fuzzy.variables[2].terms[3].points = {0.0, 0.8, 1.0};
    const Study edited = parseStudy(toJson(study), "edited");
    EXPECT_EQ(edited.fuzzy.variables[2].terms[3].points[1], 0.8);
    FuzzyRegulator p4edited(edited.fuzzy, "fuzzy");
    EXPECT_NEAR(p4edited.evaluate(0.0, 1.0), 0.6, 2e-3);
    // A wider input range clips later: with Xd in [−2, 2] and "low" reaching 1 at −2, a
    // deviation of −1 is only half "low".
    study.fuzzy.variables[0].low = -2.0;
    study.fuzzy.variables[0].high = 2.0;
    study.fuzzy.variables[0].terms[0].points = {0.0, -2.0};
    FuzzyRegulator wide(study.fuzzy, "fuzzy");
    EXPECT_LT(std::abs(wide.evaluate(-1.0, 0.0)), std::abs(p4.evaluate(-1.0, 0.0)));
}

TEST(ColumnStudy, GeneralPlantConfigurationsParseAndRoundTrip)
{
    const Json a = loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/column/benchmark_column_a.json");
    const Study study = parseStudy(a, "benchmark_column_a.json");
    EXPECT_EQ(study.vle, VleModel::ConstantAlpha);
    EXPECT_EQ(study.columns.size(), 1u);
    EXPECT_EQ(study.columns[0].stageCount(), 39);
    EXPECT_EQ(study.columns[0].liquid, LiquidModel::Linear);
    EXPECT_EQ(toJson(parseStudy(toJson(study), "round trip")), toJson(study));
    // Field-named refusals of the new options.
    Json s = a;
    s["columns"][0]["heating"] = "steam";
    EXPECT_NE(parseError(s).find("columns[0].heating"), std::string::npos) << parseError(s);
    s = a;
    s["components"][1]["alpha"] = 2.0;                          // heavier must be less volatile
    EXPECT_NE(parseError(s).find("components[1].alpha"), std::string::npos) << parseError(s);
    s = a;
    s["columns"].push_back(s["columns"][0]);                     // 2 columns need 3 components
    EXPECT_NE(parseError(s).find("columns: expected 1 to 1 columns"), std::string::npos) << parseError(s);
    s = a;
    s["experiments"][0]["input"] = "Q";
    EXPECT_NE(parseError(s).find("experiments[0].input"), std::string::npos) << parseError(s);
    s = a;
    s["experiments"][5]["order"] = 8;                            // no trinomial shift register
    EXPECT_NE(parseError(s).find("experiments[5].order"), std::string::npos) << parseError(s);
    s = a;
    s["columns"][0]["level_control"] = "ideal";                  // D cannot be moved under ideal control
    s["experiments"] = Json::array({{{"input", "D"}, {"signal", "step"}, {"amplitude", 1.0}}});
    EXPECT_NE(parseError(s).find("experiments[0].input"), std::string::npos) << parseError(s);
}

TEST(ColumnStudy, PrbsIsAMaximalLengthSequence)
{
    // A 5-bit register x^5 + x^3 + 1 runs through all 31 non-zero states: over one period
    // 16 bits are high and 15 low, and it repeats with period 31.
    Experiment e;
    e.signal = Experiment::Signal::Prbs;
    e.amplitude = 1.0;
    e.bit_s = 10.0;
    e.order = 5;
    e.seed = 7;
    int high = 0;
    for (int k = 0; k < 31; ++k) {
        const double v = experimentValue(e, 10.0 * k + 5.0);
        EXPECT_EQ(v, experimentValue(e, 10.0 * (k + 31) + 5.0)) << k;
        high += v > 0.0 ? 1 : 0;
    }
    EXPECT_EQ(high, 16);
    EXPECT_EQ(experimentValue(e, -1.0), 0.0);
}
