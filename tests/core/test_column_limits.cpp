// Physical limits of the column plant: a full sump or drum overflows at 100 % (alarm, the
// overflow flow shown, the material balance closing with the overflow stream), an empty
// reboiler trips its heating, and the flooding check raises its alarm when the vapour
// load passes the packing's capacity.
#include "column/simulation.h"
#include "column/study.h"
#include "column/thermo.h"
#include "io/json.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace verstak;
using namespace verstak::column;

namespace {

/// The article plant without noise or disturbances.
Json quietJson()
{
    Json s = loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/column/article.json");
    for (const char* key : {"flow_noise", "pressure_noise", "level_noise", "analyzer_noise"})
        s["instruments"][key] = 0.0;
    s["scenario"]["disturbances"] = Json::array();
    s["integrator"] = {{"rtol", 1e-8}, {"atol", 1e-11}};
    return s;
}

bool journalHas(const Simulation& sim, const std::string& tag)
{
    const auto& v = sim.violations();
    return std::any_of(v.begin(), v.end(), [&](const Violation& x) { return x.tag == tag && x.side == "high"; });
}

/// Runs `hours` in 60 s steps; returns the highest value of `tag` seen.
double runAndPeak(Simulation& sim, double hours, const std::string& tag)
{
    double peak = -1e300;
    for (int k = 0; k < static_cast<int>(hours * 60.0); ++k) {
        sim.advance(60.0);
        peak = std::max(peak, sim.value(tag));
    }
    return peak;
}

} // namespace

TEST(ColumnLimits, AFullSumpOverflowsAtOneHundredPercentAndTheBalanceCloses)
{
    // The bottoms pump stops (LC-101 in manual at 0 %) while the feed goes on: the sump of
    // stage 1 takes ≈ L + F − V = 8 kmol/h more than it loses and fills from 50 % in ~½ h.
    Simulation sim(parseStudy(quietJson(), "quiet"), Scheme::Combined);
    sim.setMode("LC-101", LoopMode::Manual);
    sim.setOutput("LC-101", 0.0);
    const double peak = runAndPeak(sim, 2.0, "LI-101");
    EXPECT_GT(sim.value("LI-101"), 99.5);
    EXPECT_LE(peak, 100.0 + 1e-3);                      // full, and no further
    EXPECT_LE(sim.value("LT-101"), 100.0);              // the transmitter reads its top of range
    // What the sump takes in and does not boil up leaves by the overflow.
    const double overflow = sim.value("FI-111");
    EXPECT_GT(overflow, 1.0);
    EXPECT_NEAR(overflow, sim.value("FT-103") + sim.value("FT-101") - sim.value("FI-109"),
                0.05 * overflow);
    EXPECT_TRUE(journalHas(sim, "FI-111"));
    const Accounting a = sim.accounting();
    EXPECT_GT(a.overflow_kmol, 5.0);
    EXPECT_LT(a.balanceClosure, 1e-6);
    for (double c : a.componentClosure)
        EXPECT_LT(c, 1e-6);
}

TEST(ColumnLimits, AFullDrumOverflowsAtOneHundredPercent)
{
    // The distillate line is blocked (FC-104 manual at 0 %): the condensate the reflux does
    // not take back fills the drum, then leaves by its overflow.
    Simulation sim(parseStudy(quietJson(), "quiet"), Scheme::Combined);
    sim.setMode("FC-104", LoopMode::Manual);
    sim.setOutput("FC-104", 0.0);
    const double peak = runAndPeak(sim, 3.0, "LI-103");
    EXPECT_GT(sim.value("LI-103"), 99.5);
    EXPECT_LE(peak, 100.0 + 1e-3);
    EXPECT_GT(sim.value("FI-113"), 0.5);
    EXPECT_TRUE(journalHas(sim, "FI-113"));
    const Accounting a = sim.accounting();
    EXPECT_GT(a.overflow_kmol, 0.5);
    EXPECT_LT(a.balanceClosure, 1e-6);
}

TEST(ColumnLimits, AnEmptyReboilerTripsItsSteam)
{
    // The bottoms valve is left wide open: the sump drains, the heating trips below 5 %.
    Simulation sim(parseStudy(quietJson(), "quiet"), Scheme::Combined);
    sim.setMode("LC-101", LoopMode::Manual);
    sim.setOutput("LC-101", 100.0);
    bool tripped = false;
    double steamWhileTripped = 1e300, levelAtTrip = 0.0;
    for (int k = 0; k < 4 * 3600 && !(tripped && steamWhileTripped < 1e-3); ++k) {
        sim.advance(1.0);
        if (sim.value("LSLL-101") > 0.5) {
            if (!tripped)
                levelAtTrip = sim.value("LI-101");
            tripped = true;
            steamWhileTripped = std::min(steamWhileTripped, sim.value("JI-101"));
        }
    }
    ASSERT_TRUE(tripped);
    EXPECT_LT(levelAtTrip, 5.0);
    EXPECT_LT(steamWhileTripped, 1e-3);                 // the jacket is cut off: no duty
    EXPECT_TRUE(journalHas(sim, "LSLL-101"));
    EXPECT_LT(sim.accounting().balanceClosure, 1e-6);
}

TEST(ColumnLimits, FloodingCheckRaisesItsAlarmAboveTheCapacity)
{
    Json s = quietJson();
    s["columns"][0]["flooding"] = {{"diameter_m", 1.2}, {"capacity_factor_Pa05", 2.5}};
    {
        Simulation sim(parseStudy(s, "flooding"), Scheme::Combined);
        // F-factor at the top by hand: the vapour leaving stage 1 is the distillate (total
        // condenser), ideal gas at the top temperature and pressure; the check takes the
        // worse of top and bottom, so it is at least this.
        const double P = sim.value("PT-102") * 1000.0;
        const double xd = sim.value("XI-105");
        const double M = xd * databankComponent("MEA")->molarMass + (1.0 - xd) * databankComponent("DEA")->molarMass;
        const double rho = P * M / (8314.462618 * sim.value("TT-102"));
        const double area = 0.25 * 3.14159265358979 * 1.2 * 1.2;
        const double top = sim.value("FI-109") / 3600.0 * M / (area * std::sqrt(rho)) / 2.5 * 100.0;
        EXPECT_GE(sim.value("FF-110"), top * (1.0 - 1e-9));
        EXPECT_LT(sim.value("FF-110"), 1.6 * top);
        EXPECT_LT(sim.value("FF-110"), 100.0);
        std::printf("design vapour load %.1f %% of flooding (top alone %.1f %%)\n", sim.value("FF-110"), top);
    }
    // A packing with 60 % of that capacity floods at the same boil-up: the alarm is raised.
    s["columns"][0]["flooding"]["capacity_factor_Pa05"] = 1.5;
    Simulation sim(parseStudy(s, "flooding"), Scheme::Combined);
    sim.advance(60.0);
    EXPECT_GT(sim.value("FF-110"), 100.0);
    EXPECT_TRUE(journalHas(sim, "FF-110"));
}
