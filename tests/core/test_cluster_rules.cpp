// Cluster: exact event time and the dispatching rules as written in
// core/cluster/simulation.h — hand-checked traces on small.json, the swap that holds its
// station on a two-way link, the tie between equally near placements, and the simulate
// command's order parsing.
#include "cluster/run.h"
#include "cluster/simulate_order.h"
#include "cluster/simulation.h"
#include "cluster/study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace verstak;
using namespace verstak::cluster;

namespace {

Json studyJson(const std::string& name)
{
    return loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/cluster/" + name);
}

LaunchOrder order(const std::string& types)
{
    LaunchOrder o;
    for (const char c : types)
        o.push_back(c - '1');
    return o;
}

struct Move
{
    double start, end;
    int wafer;
    std::string action;
    int port;
};

std::vector<Move> robotMoves(const SimulationResult& sim, const std::string& robot)
{
    std::vector<Move> moves;
    for (const auto& e : sim.events)
        if (e.kind == "move" && e.resource.rfind("robot " + robot + " ", 0) == 0)
            moves.push_back({e.start, e.end, e.wafer, e.action, e.port});
    return moves;
}

/// A two-ring tool whose link buffer L is used in both directions: every wafer goes
/// input (C1) → A (C1) → L → B (C2) → L → output (C1).
Json twoWayLinkStudy()
{
    return Json::parse(R"({
      "verstak": 1, "domain": "cluster", "name": "two-way link",
      "tool": {"clusters": [
          {"id": "C1", "ports": 4, "robot": {"arms": 2, "omega_rad_s": 1.5707963267948966, "pick_s": 1, "place_s": 1, "home_port": 0}},
          {"id": "C2", "ports": 4, "robot": {"arms": 2, "omega_rad_s": 1.5707963267948966, "pick_s": 1, "place_s": 1, "home_port": 0}}],
        "links": [{"id": "L", "a": {"cluster": "C1", "port": 3}, "b": {"cluster": "C2", "port": 0}, "dwell_s": 30}],
        "input": {"cluster": "C1", "port": 0}, "output": {"cluster": "C1", "port": 2}},
      "modules": ["A", "B"],
      "layouts": [{"name": "A on C1, B on C2", "assignment": {"A": {"cluster": "C1", "port": 1}, "B": {"cluster": "C2", "port": 2}}}],
      "recipes": [{"type": "1", "count": 4, "route": [{"module": "A", "duration_s": 5}, {"module": "B", "duration_s": 20}]}],
      "simulation": {"dispatch": "earliest_ready", "max_events": 100000},
      "schedule_search": {"exhaustive_limit": 1000, "threads": 1, "seed": 1, "restarts": 2, "local_search_evaluations": 5, "histogram_bins": 5},
      "layout_search": {"movable_modules": [], "base_layout": 0}})");
}

} // namespace

TEST(ClusterTime, TheArticleTickIsOneFortyNinthOfASecond)
{
    // (2π/7)/(0.35π) = 40/49 s per port pitch, pick/place 2 s, integer operations.
    const Study study = parseStudy(studyJson("article.json"), "article.json");
    const Tool tool(study, study.layouts[0]);
    EXPECT_TRUE(tool.timeBase().exact());
    EXPECT_EQ(tool.timeBase().ticksPerSecond(), 49);
    EXPECT_EQ(tool.rotationTime(0, 0, 1), 40);
    EXPECT_EQ(tool.rotationTime(0, 0, 4), 3 * 40); // the shorter way round
    EXPECT_EQ(tool.pickTime(1), 98);
    // 40/49 s has no double: 4 s plus six pitches one after another is not 4 s plus six
    // pitches at once (8.897959183673468 vs 8.89795918367347) — two routes to one instant.
    const double pitch = (2.0 * std::numbers::pi / 7.0) / (0.35 * std::numbers::pi);
    double stepwise = 4.0;
    for (int k = 0; k < 6; ++k)
        stepwise += pitch;
    EXPECT_NE(stepwise, 4.0 + 6.0 * pitch);
    Ticks ticks = 4 * 49; // in ticks both are 436
    for (int k = 0; k < 6; ++k)
        ticks += tool.rotationTime(0, 0, 1);
    EXPECT_EQ(ticks, 4 * 49 + 6 * tool.rotationTime(0, 0, 1));
}

TEST(ClusterTime, NoExactTickIsRoundedAndSaysSo)
{
    Json json = studyJson("small.json");
    json["tool"]["clusters"][0]["robot"]["omega_rad_s"] = 1.5; // ω/π irrational
    const Study study = parseStudy(json, "small.json");
    const Tool tool(study, study.layouts[0]);
    EXPECT_FALSE(tool.timeBase().exact());
    EXPECT_GE(tool.timeBase().ticksPerSecond(), 1000000);
    ASSERT_EQ(tool.timeBase().notes().size(), 1u);
    EXPECT_NE(tool.timeBase().notes()[0].find("omega_rad_s"), std::string::npos) << tool.timeBase().notes()[0];
    // The pitch (π/2)/1.5 s rounded to the tick; pick and place stay exact.
    EXPECT_NEAR(tool.seconds(tool.rotationTime(0, 0, 1)), std::numbers::pi / 2.0 / 1.5, 0.5e-6);
    EXPECT_EQ(tool.seconds(tool.pickTime(0)), 1.0);
    const RunOutput out = makeOrderOutput(study, study.layouts[0], order("1122"));
    EXPECT_FALSE(out.result["time_base"]["exact"].get<bool>());
    EXPECT_EQ(out.result["time_base"]["rounded"].size(), 1u);
}

TEST(ClusterTime, ATieDecidesThisOrderAndOneUlpDoesNotMove)
{
    // Layout 4, order 111122111212222: two events coincide exactly; moving one
    // operation 1/49000 s earlier or one of module 1 later changes the lot by 11.4 s.
    const Json json = studyJson("article.json");
    const LaunchOrder o = order("111122111212222");
    auto lotTicks = [&](const Json& variant, std::int64_t* perSecond = nullptr) {
        const Study study = parseStudy(variant, "variant.json");
        const Tool tool(study, study.layouts[3]);
        if (perSecond)
            *perSecond = tool.timeBase().ticksPerSecond();
        return tool.seconds(simulate(tool, o).lotTicks);
    };
    const double exact = lotTicks(json);
    EXPECT_NEAR(exact, 75822.0 / 49.0, 1e-9); // 1547.388 s, a whole number of ticks
    Json earlier = json;
    earlier["recipes"][0]["route"][6]["duration_s"] = 32.0 - 1.0 / 49000.0; // module 7 of type 1
    std::int64_t fine = 0;
    EXPECT_NEAR(lotTicks(earlier, &fine), exact + 11.408, 0.001);
    EXPECT_EQ(fine, 49000); // still exact, on the finer tick
    Json later = json;
    later["recipes"][1]["route"][0]["duration_s"] = 30.0 + 1.0 / 49000.0; // module 1 of type 2
    EXPECT_NEAR(lotTicks(later), exact + 11.408, 0.001);
    // A double one ulp off (as another writer might round ω or a duration) is still the
    // same rational: the same tick, the same lot.
    Json ulp = json;
    for (auto& cluster : ulp["tool"]["clusters"])
        cluster["robot"]["omega_rad_s"] = std::nextafter(cluster["robot"]["omega_rad_s"].get<double>(), 2.0);
    ulp["recipes"][0]["route"][6]["duration_s"] = std::nextafter(32.0, 0.0);
    std::int64_t perSecond = 0;
    EXPECT_EQ(lotTicks(ulp, &perSecond), exact);
    EXPECT_EQ(perSecond, 49);
}

TEST(ClusterRules, SmallStudyOrder1122ByHand)
{
    // small.json: a 4-port ring, a quarter turn 1 s, pick 1 s, place 1 s; input at 0, A at
    // 1, B at 2, output at 3; type 1: A 10 s, B 20 s; type 2: A 5 s; earliest_ready.
    //  0  pick w1 at 0 · 1–3 place w1 into A (turn 1) · 3–5 w2 picked as a swap set-up
    //     (A holds w1, which this robot moves next) · 13 w1 done: swap pick (w2 waits
    //     for A; B is free and reserved for w1) 13–15, place w2 into A without turning
    //     15–16, w1 into B 16–18 · 18–21 w3 set-up (A holds w2) · 26 swap w2 out 26–28,
    //     w3 into A 28–29 · 34 w3 done, a free pick (its next is the output) 34–35, into
    //     the output 35–38 · 38 the robot holds w2 for B, where w1 has just finished: the
    //     swap pick of w1 ranks before the free pick of w4 out of the input (waiting since
    //     35 s, so earliest_ready would take it first within one rank) 38–40, w2 into B
    //     40–41, w1 out 41–43 · w4: 43–45, 45–47, A until 52, 52–53, 53–56 · w2 done at
    //     61: 61–63, 63–65.
    const Study study = parseStudy(studyJson("small.json"), "small.json");
    const Tool tool(study, study.layouts[0]);
    const SimulationResult sim = simulate(tool, order("1122"), true);
    ASSERT_FALSE(sim.deadlocked);
    EXPECT_EQ(sim.lotTime, 65.0);
    const std::vector<Move> expected = {
        {0, 1, 1, "pick", 0},    {1, 3, 1, "place", 1},   {3, 5, 2, "pick", 0},    {13, 15, 1, "pick", 1},
        {15, 16, 2, "place", 1}, {16, 18, 1, "place", 2}, {18, 21, 3, "pick", 0},  {26, 28, 2, "pick", 1},
        {28, 29, 3, "place", 1}, {34, 35, 3, "pick", 1},  {35, 38, 3, "place", 3}, {38, 40, 1, "pick", 2},
        {40, 41, 2, "place", 2}, {41, 43, 1, "place", 3}, {43, 45, 4, "pick", 0},  {45, 47, 4, "place", 1},
        {52, 53, 4, "pick", 1},  {53, 56, 4, "place", 3}, {61, 63, 2, "pick", 2},  {63, 65, 2, "place", 3}};
    const std::vector<Move> moves = robotMoves(sim, "C1");
    ASSERT_EQ(moves.size(), expected.size());
    for (std::size_t i = 0; i < moves.size(); ++i)
    {
        EXPECT_EQ(moves[i].start, expected[i].start) << i;
        EXPECT_EQ(moves[i].end, expected[i].end) << i;
        EXPECT_EQ(moves[i].wafer, expected[i].wafer) << i;
        EXPECT_EQ(moves[i].action, expected[i].action) << i;
        EXPECT_EQ(moves[i].port, expected[i].port) << i;
    }
    EXPECT_EQ(sim.waferDone, (std::vector<Ticks>{43, 65, 38, 56}));
}

TEST(ClusterRules, SmallStudyOneWaferOfEachTypeByHand)
{
    // Order 12: 0–1 pick w1, 1–3 into A, 3–5 w2 set-up (held for A) · 13 swap: w1 out
    // 13–15 (B free), w2 into A 15–16 (A 5 s until 21), w1 into B 16–18 (until 38) ·
    // 21 w2 out 21–23 (turn 2→1), output 23–26 · 38 w1 out 38–40, output 40–42.
    // Order 21: 0–1 pick w1 (type 2), 1–3 into A (until 8) · 3–5 w2 picked as a set-up ·
    // 8 swap: w1 out 8–10 (its next is the output), w2 into A 10–11 (until 21), w1 to the
    // output 11–14 (two pitches) · 21 w2 out 21–24 (turn from port 3 to 1), into B 24–26
    // (until 46), out 46–47, to the output 47–49.
    Json json = studyJson("small.json");
    json["recipes"][0]["count"] = 1;
    json["recipes"][1]["count"] = 1;
    const Study one = parseStudy(json, "small.json");
    const Tool tool(one, one.layouts[0]);
    EXPECT_EQ(simulate(tool, order("12")).lotTime, 42.0);
    const SimulationResult sim = simulate(tool, order("21"), true);
    EXPECT_EQ(sim.lotTime, 49.0);
    EXPECT_EQ(sim.waferDone, (std::vector<Ticks>{14, 49}));
}

TEST(ClusterRules, SwapHoldsItsStationOnATwoWayLink)
{
    // At 78 s robot C2, holding wafer 1 (out of B, for L), picks wafer 2 out of L; wafer
    // 2's next station B is free. Robot C1 has held wafer 3 for L since 52 s and, at the
    // instant C2's pick ends (81 s), dispatches first. L is reserved for wafer 1 from the
    // start of the pick, so C2 places wafer 1 into L at once (81–82) and C1 waits; an
    // unreserved L would take wafer 3 from C1 at 81 s.
    const Study study = parseStudy(twoWayLinkStudy(), "twoway.json");
    const Tool tool(study, study.layouts[0]);
    const SimulationResult sim = simulate(tool, order("1111"), true);
    ASSERT_FALSE(sim.deadlocked) << sim.deadlockState;
    const std::vector<Move> c2 = robotMoves(sim, "C2");
    bool seen = false;
    for (std::size_t i = 0; i + 1 < c2.size(); ++i)
        if (c2[i].action == "pick" && c2[i].port == 0 && c2[i].wafer == 2)
        {
            seen = true;
            EXPECT_EQ(c2[i].start, 78.0);
            EXPECT_EQ(c2[i].end, 81.0);
            EXPECT_EQ(c2[i + 1].action, "place");
            EXPECT_EQ(c2[i + 1].wafer, 1);
            EXPECT_EQ(c2[i + 1].port, 0);
            EXPECT_EQ(c2[i + 1].start, 81.0);
            break;
        }
    EXPECT_TRUE(seen);
    // Nothing enters L from the C1 side while the swap is under way.
    for (const Move& m : robotMoves(sim, "C1"))
    {
        const bool intoL = m.action == "place" && m.port == 3;
        EXPECT_FALSE(intoL && m.start >= 78.0 && m.start < 82.0) << "C1 placed wafer " << m.wafer << " at " << m.start;
    }
    EXPECT_EQ(sim.lotTime, 288.0);
}

TEST(ClusterRules, EquallyNearPlacementsGoToTheWaferLaunchedFirst)
{
    // Layout 1, order 111212212122112: at 843.347 s robot C1 faces port 1 holding wafer
    // 15 on arm A (for module 3, port 3) and wafer 10 on arm B (for the link, port 6),
    // both two pitches away: wafer 10, launched first, is placed first.
    const Study study = parseStudy(studyJson("article.json"), "article.json");
    const Tool tool(study, study.layouts[0]);
    const SimulationResult sim = simulate(tool, order("111212212122112"), true);
    const std::vector<Move> c1 = robotMoves(sim, "C1");
    const double tie = 41324.0 / 49.0; // 843.347 s
    bool seen = false;
    for (std::size_t i = 0; i + 1 < c1.size(); ++i)
        if (std::abs(c1[i].end - tie) < 1e-9 && c1[i].action == "pick")
        {
            seen = true;
            EXPECT_EQ(c1[i].wafer, 15);
            EXPECT_EQ(c1[i].port, 1);
            EXPECT_EQ(c1[i + 1].wafer, 10);
            EXPECT_EQ(c1[i + 1].port, 6);
            EXPECT_EQ(c1[i + 2].wafer, 15);
            EXPECT_EQ(c1[i + 2].port, 3);
        }
    EXPECT_TRUE(seen);
    bool onArmB = false;
    for (const auto& e : sim.events)
        onArmB |= e.wafer == 10 && e.action == "place" && e.port == 6 && e.resource == "robot C1 arm B";
    EXPECT_TRUE(onArmB); // so "arm A first" would have chosen wafer 15
}

TEST(ClusterSimulate, OrdersAreParsedAndCheckedAgainstTheLot)
{
    const Study study = parseStudy(studyJson("small.json"), "small.json");
    EXPECT_EQ(parseOrder(study, "1122", "--order"), order("1122"));
    EXPECT_EQ(parseOrder(study, "1 2, 1-2", "--order"), order("1212"));
    auto error = [&](const std::string& text) {
        try
        {
            parseOrder(study, text, "orders.txt:3");
        }
        catch (const InputError& e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error("112").find("orders.txt:3: the order '112' has 1 wafers of type 2, the lot 2"), std::string::npos)
        << error("112");
    EXPECT_NE(error("1132").find("wafer 3: unknown wafer type '3' (types: 1, 2)"), std::string::npos) << error("1132");
    EXPECT_NE(error("").find("empty launch order"), std::string::npos);
    const auto list = parseOrderList(study, "# what-if\n1122\n\n  2211  \r\n2121", "orders.txt");
    ASSERT_EQ(list.size(), 3u);
    EXPECT_EQ(list[1].line, 4);
    EXPECT_EQ(list[1].order, order("2211"));
    EXPECT_THROW(parseOrderList(study, "# nothing\n", "orders.txt"), InputError);
    EXPECT_EQ(simulatedLayout(study, "2", "").name, study.layouts[1].name);
    EXPECT_THROW(simulatedLayout(study, "3", ""), InputError);
    EXPECT_THROW(simulatedLayout(study, "1", "0"), InputError);
}

TEST(ClusterSimulate, OneOrderOutputMatchesTheSimulation)
{
    const Study study = parseStudy(studyJson("small.json"), "small.json");
    const RunOutput out = makeOrderOutput(study, study.layouts[0], order("1122"));
    EXPECT_EQ(out.result["lot_time"].get<double>(), 65.0);
    EXPECT_EQ(out.result["lot_time_ticks"].get<std::int64_t>(), 65);
    ASSERT_EQ(out.result["wafers"].size(), 4u);
    EXPECT_EQ(out.result["wafers"][0]["done"].get<double>(), 43.0);
    EXPECT_EQ(out.result["wafers"][0]["start"].get<double>(), 1.0);
    EXPECT_EQ(out.result["wafers"][3]["flow_time"].get<double>(), 56.0 - 45.0);
    ASSERT_EQ(out.figures.size(), 1u);
    EXPECT_EQ(out.figures[0].series.size(), 4u); // modules A, B, arms A and B
    // Arm and module busy times from the hand trace: module A operates 10 + 10 + 5 + 5 s.
    for (const auto& u : out.result["utilisation"])
    {
        if (u["resource"] == "module A")
        {
            EXPECT_EQ(u["busy"].get<double>(), 30.0);
        }
    }
    Progress progress;
    const RunOutput list = makeOrderListOutput(study, study.layouts[0],
                                               parseOrderList(study, "1122\n2211\n1212\n", "o.txt"), "o.txt", progress);
    ASSERT_EQ(list.tables[0].rows.size(), 3u);
    EXPECT_EQ(list.tables[0].rows[0][2], "65");
    for (std::size_t i = 0; i < 3; ++i)
    {
        const LaunchOrder o = parseOrder(study, list.tables[0].rows[i][1], "row");
        EXPECT_EQ(list.result["results"][i]["lot_time"].get<double>(),
                  simulate(Tool(study, study.layouts[0]), o).lotTime);
    }
}
