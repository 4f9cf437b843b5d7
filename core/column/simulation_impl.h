// Private state of Simulation, shared by simulation.cpp (construction, sampling, journal,
// accounting) and control.cpp (the loops and the feed-forward models).
#pragma once

#include "column/design.h"
#include "column/fuzzy.h"
#include "column/pid.h"
#include "column/plant.h"
#include "column/simulation.h"
#include "column/tags.h"
#include "numerics/ode.h"

#include <array>
#include <limits>
#include <memory>
#include <random>
#include <unordered_map>

namespace verstak::column {

inline constexpr double kLevelAtDesign = 50.0;  ///< % level at the design holdup
inline constexpr double kTripLevel = 5.0;       ///< % true reboiler level: heating tripped below
inline constexpr double kTripReset = 15.0;      ///< % true reboiler level: trip resets above

/// First-order lag + Gaussian noise, sampled.
struct Transmitter
{
    double lag_s = 0.0;
    double noise = 0.0;       ///< σ
    bool relative = false;    ///< σ relative to |value|
    double state = 0.0;
    double low = -std::numeric_limits<double>::infinity();  ///< the instrument's range
    double high = std::numeric_limits<double>::infinity();

    double sample(double truth, double dt, std::mt19937_64& rng, std::normal_distribution<double>& normal);
};

enum Measurement { FeedFlow, FeedX, JacketP, ColumnP, RefluxF, DistF, XdM, XwM, BottomsF, SteamF, BoilupF, ReboilerL,
                   DrumL, BottomT, TopT, kMeasurements };

struct Loop
{
    LoopDefinition def{};
    bool present = false;
    LoopMode mode = LoopMode::Auto;
    Pid pid{{}, false, 0.0, 100.0};
    double sp = 0.0;
    double op = 0.0;
    double pv = 0.0;
    std::string opUnit;
    bool cascadeAvailable = false;
};

/// Indices into the tag list of one column's tags (−1 = the configuration has no such tag).
struct ColumnTags
{
    std::array<int, kMeasurements> measured{};
    int boilup = -1, reboilerLevel = -1, drumLevel = -1, xd = -1, xw = -1, heavy = -1, duty = -1, sumpOverflow = -1, drumOverflow = -1, trip = -1,
        flooding = -1, m4 = -1, m1 = -1, m2 = -1, m3 = -1;
    std::array<int, kLoopRoles> sp{}, op{};
};

struct ColumnControl
{
    std::array<Loop, kLoopRoles> loops;        ///< by LoopRole
    std::array<Transmitter, kMeasurements> transmitters;
    std::array<double, kMeasurements> measured{};
    double m4 = 0.0, m1 = 0.0, m2 = 0.0, m3 = 0.0; ///< model outputs (FY-k04, FY-k03, FY-k09, PY-k01)
    std::vector<double> vapourForM3;           ///< boil-up composition M3 assumes (design bottoms)
    std::unique_ptr<FuzzyRegulator> fuzzy;
    bool tripped = false;                      ///< reboiler empty: heating forced off
    ColumnTags tags;

    Loop& loop(LoopRole role) { return loops[static_cast<std::size_t>(role)]; }
    const Loop& loop(LoopRole role) const { return loops[static_cast<std::size_t>(role)]; }
};

struct Tracker
{
    int side = 0;              ///< 0 none, −1 low, +1 high active
    std::size_t index = 0;     ///< into violations
    double insideSince = std::numeric_limits<double>::quiet_NaN(); ///< back inside the band since (debounce)
};

Measurement pvMeasurement(LoopRole role, bool steam);

struct Simulation::Impl
{
    Study study;
    Scheme scheme;
    FeedSchedule schedule;
    DesignPoint point;
    std::vector<ColumnFeatures> features;
    std::unique_ptr<Plant> plant;
    std::unique_ptr<OdeStepper> stepper;
    double time = 0.0;
    long sampleCount = 0;
    std::vector<ColumnControl> control;
    std::vector<TagInfo> tags;
    std::vector<double> values;
    std::unordered_map<std::string, std::size_t> index;
    std::vector<Tracker> trackers;
    std::vector<Violation> violations;
    std::mt19937_64 rng;
    std::normal_distribution<double> normal{0.0, 1.0};
    std::vector<double> initialHoldup;
    std::vector<double> outOfSpecColumn;
    std::vector<double> outOfSpecProduct;
    std::vector<ColumnReading> reading;

    Impl(const Study& s, Scheme sc) : study(s), scheme(sc), schedule(study), rng(s.instruments.seed) {}

    int columns() const { return static_cast<int>(study.columns.size()); }
    const ColumnDesign& design(int c) const { return point.columns[static_cast<std::size_t>(c)]; }
    void feed(double t, double& F, std::vector<double>& z) const;

    // ---- construction (simulation.cpp) ---------------------------------------------------------
    void buildPlant();
    void buildTags();
    // ---- control (control.cpp) ------------------------------------------------------------------
    void initialiseControl();
    void controlColumn(int c, double dt);
    void runLoop(Loop& loop, double pv, double cascadeSp, double dt);
    void trackMaster(Loop& master, double op);
    double boilupFromPressure(int c, double p_MPa) const;
    double pressureForBoilup(int c, double G) const;
    // ---- per sample (simulation.cpp) ------------------------------------------------------------
    void sample(double dt);
    void measure(int c, double dt);
    void refreshValues();
    void checkViolations();
    void account(double dt);

    double limit(const std::string& name, bool high) const
    {
        const TagInfo& t = tags[index.at(name)];
        return high ? t.high_limit : t.low_limit;
    }
    Loop& findLoop(const std::string& name, bool requirePresent = true);
};

} // namespace verstak::column
