// Column plant under control: steady-state material balances and relation (1), the
// combined scheme against feedback alone on a feed-composition step (measured), the live
// API (modes, set-points, bumpless transfer, errors), violations, and the run output.
#include "column/run.h"
#include "column/simulation.h"
#include "common/error.h"
#include "io/json.h"
#include "numerics/ode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace verstak;
using namespace verstak::column;

namespace {

Json studyJson(const std::string& name)
{
    return loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/column/" + name);
}

/// The article plant without noise or disturbances, integrated tightly.
Study quietStudy()
{
    Json s = studyJson("article.json");
    for (const char* key : {"flow_noise", "pressure_noise", "level_noise", "analyzer_noise"})
        s["instruments"][key] = 0.0;
    s["scenario"]["disturbances"] = Json::array();
    s["integrator"] = {{"rtol", 1e-8}, {"atol", 1e-11}};
    return parseStudy(s, "quiet");
}

double total(const Accounting& a, bool column1)
{
    return column1 ? a.timeOutOfSpec_s[0] : a.timeOutOfSpec_s[1];
}

std::size_t tagPosition(const RunOutput& out, const std::string& tag)
{
    const Json& tags = out.result["tags"];
    for (std::size_t k = 0; k < tags.size(); ++k)
        if (tags[k]["tag"] == tag)
            return k;
    return tags.size();
}

} // namespace

TEST(ColumnSimulation, SteadyStateClosesTheBalancesAndSatisfiesRelationOne)
{
    Simulation sim(quietStudy(), Scheme::Combined);
    // P5 drives α to its floor, then the profiles settle (time constant ≈ 2 h; measured:
    // relation (1) holds to 1e-6 after 21 h).
    sim.advance(24.0 * 3600.0);
    const double F = sim.value("FT-101"), D1 = sim.value("FT-104"), W1 = sim.value("FT-107");
    const double F2 = sim.value("FT-201"), D2 = sim.value("FT-204"), W2 = sim.value("FT-207");
    // Overall: F = D1 + W1, W1 = F2, F2 = D2 + W2 (transmitters are exact without noise at steady state).
    EXPECT_NEAR((F - D1 - W1) / F, 0.0, 1e-6);
    EXPECT_NEAR((W1 - F2) / F, 0.0, 1e-6);
    EXPECT_NEAR((F2 - D2 - W2) / F2, 0.0, 1e-6);
    // Light-key balances = relation (1) for the achieved Xd, Xw: D = (Xf − Xw) F / (Xd − Xw).
    const double d1 = (sim.value("AT-101") - sim.value("XI-106")) * F / (sim.value("XI-105") - sim.value("XI-106"));
    const double d2 = (sim.value("AT-201") - sim.value("XI-206")) * F2 / (sim.value("XI-205") - sim.value("XI-206"));
    EXPECT_NEAR(d1 / D1, 1.0, 1e-6);
    EXPECT_NEAR(d2 / D2, 1.0, 1e-6);
    // Integrated over the whole run, including the holdup change: all three components.
    const Accounting a = sim.accounting();
    EXPECT_LT(a.balanceClosure, 1e-6);
    for (double c : a.componentClosure)
        EXPECT_LT(c, 1e-6);
    // And the products meet their targets.
    EXPECT_GE(sim.value("XI-105"), 0.994);
    EXPECT_GE(sim.value("XI-205"), 0.985);
    EXPECT_LE(sim.value("XI-206"), 0.01);
}

TEST(ColumnSimulation, CombinedSchemeKeepsProductsInSpecLongerOnAFeedCompositionStep)
{
    // The synthesis shifts: the feed MEA fraction rises or falls by 0.10 (DEA takes 70 % of
    // the change, TEA the rest). Measured with the shipped tunings (README): steps of 0.05
    // keep both schemes in spec; 0.10 in either direction puts feedback alone out of spec.
    for (double step : {0.10, -0.10}) {
        Json s = studyJson("article.json");
        s["scenario"]["duration_s"] = 4.0 * 3600.0;
        s["scenario"]["disturbances"] = Json::array({
            {{"signal", "x_MEA"}, {"kind", "step"}, {"start_s", 1800}, {"amplitude", step}},
            {{"signal", "x_DEA"}, {"kind", "step"}, {"start_s", 1800}, {"amplitude", -0.7 * step}},
        });
        const Study study = parseStudy(s, "composition step");
        Progress progress;
        const SchemeRun combined = runScheme(study, Scheme::Combined, progress, 0.0, 0.5);
        const SchemeRun feedback = runScheme(study, Scheme::Feedback, progress, 0.5, 1.0);
        const double combinedOut = total(combined.accounting, true) + total(combined.accounting, false);
        const double feedbackOut = total(feedback.accounting, true) + total(feedback.accounting, false);
        std::cout << "MEA step " << step << ": time out of spec combined " << combinedOut << " s, feedback "
                  << feedbackOut << " s; steam per t MEA " << combined.accounting.products[0].steamPerTonne << " / "
                  << feedback.accounting.products[0].steamPerTonne << "\n";
        EXPECT_GT(feedbackOut, 0.0) << step;   // the step is a real upset for feedback alone
        EXPECT_LT(combinedOut, 0.5 * feedbackOut) << step;
        // Feed-forward also spends less steam per tonne of MEA on the way.
        EXPECT_LT(combined.accounting.products[0].steamPerTonne, feedback.accounting.products[0].steamPerTonne);
        EXPECT_LT(combined.accounting.balanceClosure, 1e-5);
        EXPECT_LT(feedback.accounting.balanceClosure, 1e-5);
    }
}

TEST(ColumnSimulation, LiveApiModesSetpointsAndErrors)
{
    Simulation sim(parseStudy(studyJson("article.json"), "article.json"), Scheme::Combined);
    EXPECT_EQ(sim.tags().size(), sim.values().size());
    // Every loop's PV tag exists; the scheme's loop set.
    std::size_t loops = 0;
    for (const LoopState& l : sim.loops()) {
        EXPECT_NO_THROW(sim.tagIndex(l.pv_tag)) << l.tag;
        EXPECT_NE(l.tag.rfind("AC-", 0), 0u) << "feedback-only loop in the combined scheme";
        ++loops;
    }
    EXPECT_EQ(loops, 16u);
    sim.advance(60.0);
    EXPECT_DOUBLE_EQ(sim.time(), 60.0);
    // Fractions of a sample integrate the plant; the controllers run when a sample is crossed.
    for (int k = 0; k < 4; ++k)
        sim.advance(0.25);
    EXPECT_NEAR(sim.time(), 61.0, 1e-9);

    // Manual: the output holds; back to auto without a bump.
    sim.setMode("PC-102", LoopMode::Manual);
    sim.setOutput("PC-102", 55.0);
    sim.advance(10.0);
    auto find = [&](const std::string& tag) {
        for (const LoopState& l : sim.loops())
            if (l.tag == tag)
                return l;
        throw std::runtime_error("no loop " + tag);
    };
    EXPECT_DOUBLE_EQ(find("PC-102").op, 55.0);
    sim.setMode("PC-102", LoopMode::Auto);
    sim.advance(1.0);
    const LoopState after = find("PC-102");
    // One sample later the output differs from 55 % only by kp·Δe + kp·e·Ts/Ti.
    const double e = std::abs(after.pv - after.sp);
    EXPECT_LT(std::abs(after.op - 55.0), after.kp * e * (2.0 + 1.0 / after.ti_s) + 1e-9);

    EXPECT_THROW(sim.setOutput("PC-102", 10.0), InputError);            // not manual
    EXPECT_THROW(sim.setMode("PC-102", LoopMode::Cascade), InputError);  // no cascade source
    EXPECT_THROW(sim.setMode("AC-106", LoopMode::Auto), InputError);     // not in this scheme
    EXPECT_THROW(sim.setSetpoint("FC-104", 10.0), InputError);           // in cascade
    EXPECT_THROW(sim.setSetpoint("XC-105", 0.001), InputError);          // Xd ≤ Xw
    EXPECT_THROW(sim.setTuning("FC-103", -1.0, 1.0, 0.0), InputError);
    EXPECT_THROW(sim.tagIndex("XX-999"), InputError);
    EXPECT_THROW(sim.advance(-1.0), InputError);

    // A set-point move is followed: the column pressure to 3.0 kPa.
    sim.setSetpoint("PC-102", 3.0);
    sim.advance(900.0);
    EXPECT_NEAR(sim.value("PT-102"), 3.0, 0.05);
}

TEST(ColumnSimulation, ViolationsHaveStartEndAndPeak)
{
    Json s = studyJson("article.json");
    s["limits"]["LT-101"] = {45.0, 55.0};
    s["violation_hold_s"] = 30.0;  // level noise (σ 0.2 %) must not split one excursion into many
    Simulation sim(parseStudy(s, "levels"), Scheme::Combined);
    sim.advance(60.0);
    // Open the bottoms valve by hand: the reboiler level falls out of its band, then
    // comes back when the loop is returned to auto.
    sim.setMode("LC-101", LoopMode::Manual);
    sim.setOutput("LC-101", 90.0);
    sim.advance(600.0);
    sim.setMode("LC-101", LoopMode::Auto);
    sim.advance(3600.0);
    const Violation* level = nullptr;
    for (const Violation& v : sim.violations())
        if (v.tag == "LT-101" && !level)
            level = &v;
    ASSERT_NE(level, nullptr);
    EXPECT_EQ(level->side, "low");
    EXPECT_GT(level->start_s, 0.0);
    EXPECT_TRUE(std::isfinite(level->end_s));
    EXPECT_GT(level->end_s, level->start_s);
    EXPECT_LT(level->peak, 45.0);
    EXPECT_DOUBLE_EQ(level->limit, 45.0);
    // Opened at t = 60 s: 4 kmol at 50 % drains at ≈ 10 kmol/h net, so 45 % after ≈ 150 s;
    // the loop returns at 660 s and refills it.
    EXPECT_GT(level->start_s, 100.0);
    EXPECT_LT(level->start_s, 400.0);
    EXPECT_GT(level->end_s, 660.0);
    // Every violation of the recovered level has ended; they are in start order.
    for (std::size_t i = 0; i < sim.violations().size(); ++i) {
        const Violation& v = sim.violations()[i];
        if (v.tag == "LT-101") {
            EXPECT_TRUE(std::isfinite(v.end_s));
        }
        if (i > 0) {
            EXPECT_LE(sim.violations()[i - 1].start_s, v.start_s);
        }
    }
}

TEST(ColumnRun, OutputCarriesEverySchemeTagAndComparison)
{
    Json s = studyJson("feed_step.json");
    s["scenario"]["duration_s"] = 7200.0;
    const Study study = parseStudy(s, "short");
    Progress progress;
    const RunResult result = runStudy(study, progress);
    const RunOutput out = makeRunOutput(study, result);
    ASSERT_TRUE(out.result["schemes"].contains("combined"));
    ASSERT_TRUE(out.result["schemes"].contains("feedback"));
    const Json& combined = out.result["schemes"]["combined"];
    EXPECT_EQ(combined["t_s"].size(), 7200u / 60u + 1u);
    EXPECT_EQ(combined["series"].size(), out.result["tags"].size());
    for (const auto& [tag, series] : combined["series"].items())
        for (const Json& v : series)
            ASSERT_TRUE(v.is_number() && std::isfinite(v.get<double>())) << tag;
    EXPECT_EQ(combined["accounting"]["products"].size(), 3u);
    EXPECT_GE(out.figures.size(), 8u);
    EXPECT_EQ(out.tables.front().id, "comparison");
    // The feed step is in the disturbance figure: +4 kmol/h after one hour.
    const Series& feed = out.figures[4].series[0];
    EXPECT_NEAR(feed.y.back() - feed.y.front(), 4.0, 0.5);
    // The per-scheme panels carry the same curves as the two-scheme figures, and the band.
    auto figure = [&](const std::string& id) -> const Figure* {
        for (const Figure& f : out.figures)
            if (f.id == id)
                return &f;
        return nullptr;
    };
    const Figure* both = figure("xd_stage1");
    ASSERT_TRUE(both);
    for (const char* scheme : {"combined", "feedback"}) {
        const Figure* panel = figure(std::string(scheme) + "_xd_stage1");
        ASSERT_TRUE(panel) << scheme;
        const Series& curve = both->series[std::string(scheme) == "combined" ? 0 : 1];
        EXPECT_EQ(panel->series[0].y, curve.y) << scheme;
        ASSERT_EQ(panel->series.size(), 2u);
        EXPECT_TRUE(panel->series[1].dashed);
        EXPECT_EQ(panel->series[1].y.front(), out.result["tags"][tagPosition(out, "AT-105")]["low_limit"].get<double>());
        for (const char* quantity : {"xw_stage1", "xd_stage2", "xw_stage2", "distillate", "steam"})
            EXPECT_TRUE(figure(std::string(scheme) + "_" + quantity)) << scheme << quantity;
    }
}

TEST(ColumnRun, CancelStopsTheRun)
{
    const Study study = parseStudy(studyJson("article.json"), "article.json");
    Progress progress;
    progress.cancel();
    EXPECT_THROW(runStudy(study, progress), Cancelled);
}

TEST(OdeStepper, ContinuesAcrossCallsAndMatchesTheClosedForm)
{
    // y1' = −y1, y2' = −1000 (y2 − cos t): stiff, y1 = e^−t.
    OdeOptions options;
    options.relativeTolerance = 1e-10;
    options.absoluteTolerance = 1e-12;
    for (int band : {-1, 1}) {
        options.upperBandwidth = options.lowerBandwidth = band;
        OdeStepper stepper(
            [](double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) {
                d[0] = -y[0];
                d[1] = -1000.0 * (y[1] - std::cos(t));
            },
            0.0, Eigen::Vector2d(1.0, 1.0), options);
        for (int k = 1; k <= 20; ++k)
            stepper.advanceTo(0.25 * k);
        EXPECT_NEAR(stepper.state()[0], std::exp(-5.0), 1e-8);
        // Quasi-steady y2 ≈ cos t + sin t / 1000.
        EXPECT_NEAR(stepper.state()[1], std::cos(5.0) + std::sin(5.0) / 1000.0, 1e-5);
        EXPECT_LT(stepper.steps(), 2000);
        EXPECT_THROW(stepper.advanceTo(1.0), NumericError);   // backwards
        stepper.reset(0.0, Eigen::Vector2d(2.0, 1.0));
        EXPECT_NEAR(stepper.advanceTo(1.0)[0], 2.0 * std::exp(-1.0), 1e-8);
    }
}
