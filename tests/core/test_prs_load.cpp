// PRS load distribution, backlash, stiffness, Monte Carlo and study validation, against
// closed forms (equal contacts in series, the 3/2 law), conservation (the loads add up to
// the external load, every roller balances), a second method (the elastic model with
// rigid cores and teeth is the rigid one) and the determinism of the Monte Carlo split.
#include "common/domain.h"
#include "common/error.h"
#include "io/json.h"
#include "prs/analysis.h"
#include "prs/montecarlo.h"
#include "prs/run.h"
#include "prs/study.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace verstak;
using namespace verstak::prs;

namespace {

Json exampleJson(const std::string& name)
{
    return loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/prs/" + name + ".json");
}

Study example(const std::string& name)
{
    return parseStudy(exampleJson(name), name);
}

struct Mechanism
{
    Study study;
    ContactSet contacts;
    LoadModel model;
    GapOffsets offsets;
};

Mechanism setup(const Study& study)
{
    Mechanism s{study, solveContacts(study), {}, {}};
    s.model = makeLoadModel(study, s.contacts);
    s.offsets = gapOffsets(s.model, ThreadErrors::none(s.model.rollers, s.model.turns));
    return s;
}

double sum(const std::vector<double>& v)
{
    double total = 0;
    for (const double x : v)
        total += x;
    return total;
}

std::string inputError(const Json& json)
{
    try
    {
        parseStudy(json, "bad.json");
    }
    catch (const InputError& e)
    {
        return e.what();
    }
    return "(accepted)";
}

} // namespace

TEST(PrsLoad, RigidZeroErrorsLoadsEveryThreadAlike)
{
    const Mechanism s = setup(example("standard_published"));
    const double F = s.study.load.axial;
    const Equilibrium eq = solveRigid(s.model, s.offsets, F);
    const auto& screw = eq.screwLoad[0];
    const auto [lo, hi] = std::minmax_element(screw.begin(), screw.end());
    EXPECT_LT(*hi - *lo, 1e-12 * *hi);
    EXPECT_NEAR(sum(screw) / F, 1.0, 1e-9);
    EXPECT_NEAR(sum(eq.nutLoad[1]) / F, 1.0, 1e-9);
    EXPECT_EQ(sum(eq.screwLoad[1]), 0.0);
    // Closed form: every contact carries F/(n m); screw and nut contacts in series.
    const double each = F / (s.model.rollers * s.model.turns);
    const double approach = std::pow(each / s.model.screw[0].stiffness, 2.0 / 3.0) +
                            std::pow(each / s.model.nut[1].stiffness, 2.0 / 3.0);
    const FreePlay play = freePlay(s.model, s.offsets);
    EXPECT_NEAR(eq.screwDisplacement, play.positive + approach, 1e-12);
    EXPECT_LT(eq.residual, 1e-9 * F);
}

TEST(PrsLoad, StiffnessFollowsTheThreeHalvesLawAndBacklashDoesNot)
{
    const Mechanism s = setup(example("standard_published"));
    const double F = 2000.0;
    const Stiffness k1 = stiffnessAt(s.model, s.offsets, F, 0.01);
    const Stiffness k2 = stiffnessAt(s.model, s.offsets, 2 * F, 0.01);
    const Stiffness k8 = stiffnessAt(s.model, s.offsets, 8 * F, 0.01);
    EXPECT_NEAR(k2.stiffness / k1.stiffness, std::cbrt(2.0), 1e-9);
    EXPECT_NEAR(k8.stiffness / k1.stiffness, 2.0, 1e-9);
    // The free play is the sum of the four axial clearances, whatever the load; the run at
    // ±F0 adds the Hertz approach on both sides, which scales as F0^(2/3).
    const FreePlay play = freePlay(s.model, s.offsets);
    const double clearances = s.model.screw[0].clearance + s.model.screw[1].clearance + s.model.nut[0].clearance +
                              s.model.nut[1].clearance;
    EXPECT_NEAR(play.backlash(), clearances, 1e-12);
    auto play0 = [&](double f0) {
        return solveRigid(s.model, s.offsets, f0).screwDisplacement - solveRigid(s.model, s.offsets, -f0).screwDisplacement;
    };
    const double small = play0(10.0) - clearances, larger = play0(80.0) - clearances;
    EXPECT_NEAR(larger / small, 4.0, 1e-9);
    Json heavier = exampleJson("standard_published");
    heavier["load"]["axial_N"] = 20000;
    EXPECT_NEAR(analyse(parseStudy(heavier, "heavier")).play.backlash(), play.backlash(), 1e-15);
}

TEST(PrsLoad, GapSignConvention)
{
    // Roller 1, turn 1: the screw tooth shifted +x closes the roller's left flank and
    // opens its right one; a larger screw closes both by ½ tanα dd.
    const Mechanism s = setup(example("standard_published"));
    ThreadErrors e = ThreadErrors::none(s.model.rollers, s.model.turns);
    e.pitchScrew[0] = 0.002;
    e.diameterNut[1] = 0.004;
    const GapOffsets o = gapOffsets(s.model, e);
    EXPECT_NEAR(o.screw[0][0], s.model.screw[0].clearance - 0.002, 1e-15);
    EXPECT_NEAR(o.screw[1][0], s.model.screw[1].clearance + 0.002, 1e-15);
    EXPECT_NEAR(o.nut[0][1], s.model.nut[0].clearance + 0.002 * s.model.tanAlpha, 1e-15);
    EXPECT_NEAR(o.nut[1][1], s.model.nut[1].clearance + 0.002 * s.model.tanAlpha, 1e-15);
    // That thread now carries more than the others, and the total is still F.
    const Equilibrium eq = solveRigid(s.model, o, 3000.0);
    EXPECT_GT(eq.screwLoad[0][0], eq.screwLoad[0][5]);
    EXPECT_NEAR(sum(eq.screwLoad[0]) - sum(eq.screwLoad[1]), 3000.0, 1e-9 * 3000.0);
}

TEST(PrsLoad, EveryRollerBalancesWithRandomErrors)
{
    Mechanism s = setup(example("standard_published"));
    for (const std::uint64_t sample : {0u, 1u, 2u})
    {
        const GapOffsets o = gapOffsets(s.model, sampleErrors(s.study, s.model, sample));
        const Equilibrium eq = solveRigid(s.model, o, s.study.load.axial);
        EXPECT_LT(eq.residual, 1e-9 * s.study.load.axial);
        for (int i = 0; i < s.model.rollers; ++i)
        {
            double screwSide = 0, nutSide = 0;
            for (int j = 0; j < s.model.turns; ++j)
            {
                const std::size_t k = static_cast<std::size_t>(i * s.model.turns + j);
                screwSide += eq.screwLoad[0][k] - eq.screwLoad[1][k];
                nutSide += eq.nutLoad[1][k] - eq.nutLoad[0][k];
            }
            EXPECT_NEAR(screwSide, nutSide, 1e-9 * s.study.load.axial);
        }
    }
}

TEST(PrsLoad, ElasticLoadFallsFromTheLoadedEndAndRigidCoresGiveTheRigidModel)
{
    const Mechanism s = setup(example("standard_elastic"));
    const double F = s.study.load.axial;
    const Equilibrium eq = solveElastic(s.model, s.offsets, F);
    EXPECT_NEAR(sum(eq.screwLoad[0]) / F, 1.0, 1e-9);
    for (int i = 0; i < s.model.rollers; ++i)
        for (int j = 1; j < s.model.turns; ++j)
        {
            const std::size_t k = static_cast<std::size_t>(i * s.model.turns + j);
            EXPECT_LT(eq.screwLoad[0][k], eq.screwLoad[0][k - 1]) << "roller " << i << " turn " << j;
        }
    EXPECT_GT(eq.screwLoad[0].front(), 1.5 * eq.screwLoad[0][static_cast<std::size_t>(s.model.turns - 1)]);
    // Cores a million times stiffer and no tooth compliance: the rigid solution.
    LoadModel stiff = s.model;
    stiff.screwSegment *= 1e-6;
    stiff.nutSegment *= 1e-6;
    stiff.rollerSegment *= 1e-6;
    for (auto* laws : {&stiff.screw, &stiff.nut})
        for (auto& law : *laws)
            law.toothCompliance = 0;
    const Equilibrium elastic = solveElastic(stiff, s.offsets, F);
    LoadModel rigidModel = stiff;
    rigidModel.elastic = false;
    const Equilibrium rigid = solveRigid(rigidModel, s.offsets, F);
    for (std::size_t k = 0; k < rigid.screwLoad[0].size(); ++k)
        EXPECT_NEAR(elastic.screwLoad[0][k] / rigid.screwLoad[0][k], 1.0, 1e-5);
    EXPECT_NEAR(elastic.screwDisplacement, rigid.screwDisplacement, 1e-7);
}

TEST(PrsMonteCarlo, SameResultForAnyThreadCountAndAnySplit)
{
    Json json = exampleJson("standard_published");
    json["monte_carlo"]["samples"] = 24;
    const Study study = parseStudy(json, "mc");
    const ContactSet contacts = solveContacts(study);
    const LoadModel model = makeLoadModel(study, contacts);
    Progress progress;
    const auto one = runSamples(study, model, 0, 24, 1, progress, 0, 1);
    const auto three = runSamples(study, model, 0, 24, 3, progress, 0, 1);
    EXPECT_EQ(samplesJson(one).dump(), samplesJson(three).dump());

    const Domain* prs = findDomain("prs");
    ASSERT_NE(prs, nullptr);
    const Command* run = findCommand(*prs, "run");
    CommandInput in;
    in.path = "mc.json";
    in.study = json;
    std::string reference;
    for (const int parts : {1, 2, 3})
    {
        std::vector<Json> pieces;
        for (int p = 0; p < parts; ++p)
            pieces.push_back(Json::parse(run->runPart(in, p, parts, progress).dump())); // as sent between processes
        const std::string result = run->mergeParts(in, pieces).result.dump();
        if (reference.empty())
            reference = result;
        EXPECT_EQ(result, reference) << parts << " parts";
    }
    EXPECT_NE(reference.find("\"monte_carlo\""), std::string::npos);
}

TEST(PrsMonteCarlo, WiderTolerancesLowerTheMeanStiffnessAndSpreadIt)
{
    const Study base = example("standard_published");
    double previousMean = 0, previousSd = 0;
    for (const double scale : {0.5, 1.0, 2.0}) // beyond, diameter errors start to preload some sets
    {
        Study study = base;
        for (auto* t : {&study.tolerances.pitch, &study.tolerances.diameter})
        {
            t->screw *= scale;
            t->roller *= scale;
            t->nut *= scale;
        }
        const LoadModel model = makeLoadModel(study, solveContacts(study));
        Progress progress;
        const auto samples = runSamples(study, model, 0, 60, 0, progress, 0, 1);
        const auto d = summarise(samples, 10);
        const Distribution& k = d.front();
        ASSERT_EQ(k.quantity, "stiffness_N_per_mm");
        if (previousMean > 0)
        {
            EXPECT_LT(k.mean, previousMean) << "scale " << scale;
            EXPECT_GT(k.sd, previousSd) << "scale " << scale;
        }
        previousMean = k.mean;
        previousSd = k.sd;
    }
}

TEST(PrsStudy, BadGeometryNamesTheField)
{
    Json json = exampleJson("standard_published");
    auto with = [&](const std::string& part, const std::string& key, const Json& value) {
        Json j = json;
        j[part][key] = value;
        return inputError(j);
    };
    EXPECT_EQ(with("rollers", "count", 12).rfind("bad.json: rollers.count:", 0), 0u) << with("rollers", "count", 12);
    EXPECT_NE(with("rollers", "count", 12).find("at most 11 fit"), std::string::npos) << with("rollers", "count", 12);
    // 5 − 5 starts is a multiple of any count; a nut of 4 starts is not for 3 rollers.
    Json assembly = json;
    assembly["type"] = "differential";
    assembly["rollers"]["starts"] = 0;
    assembly["nut"]["starts"] = 0;
    assembly["rollers"]["count"] = 3;
    EXPECT_EQ(inputError(assembly).rfind("bad.json: rollers.count:", 0), 0u) << inputError(assembly);
    EXPECT_EQ(with("nut", "starts", 4).rfind("bad.json: nut.starts:", 0), 0u) << with("nut", "starts", 4);
    EXPECT_EQ(with("rollers", "starts", 2).rfind("bad.json: rollers.starts:", 0), 0u) << with("rollers", "starts", 2);
    EXPECT_EQ(with("rollers", "hand", "left").rfind("bad.json: rollers.hand:", 0), 0u);
    const std::string negative = with("screw", "pitch_diameter_mm", -19.5);
    EXPECT_EQ(negative.rfind("bad.json: screw.pitch_diameter_mm: expected", 0), 0u) << negative;
    EXPECT_NE(negative.find("-19.5"), std::string::npos) << negative;
    EXPECT_EQ(with("nut", "pitch_diameter_mm", 33.0).rfind("bad.json: nut.pitch_diameter_mm:", 0), 0u);
    EXPECT_EQ(with("rollers", "profile_radius_mm", 1.0).rfind("bad.json: rollers.profile_radius_mm:", 0), 0u)
        << with("rollers", "profile_radius_mm", 1.0);
    EXPECT_EQ(with("rollers", "crest_diameter_mm", 6.2).rfind("bad.json: rollers.pitch_diameter_mm:", 0), 0u)
        << with("rollers", "crest_diameter_mm", 6.2);
    EXPECT_EQ(with("rollers", "flank", "straight").rfind("bad.json: rollers.flank:", 0), 0u);
    EXPECT_EQ(with("screw", "pitch_diametre_mm", 19.5).rfind("bad.json: screw.pitch_diametre_mm:", 0), 0u)
        << with("screw", "pitch_diametre_mm", 19.5);
    Json noOuter = json;
    noOuter["nut"].erase("outer_diameter_mm");
    noOuter["model"]["bodies"] = "elastic";
    EXPECT_EQ(inputError(noOuter).rfind("bad.json: nut.outer_diameter_mm:", 0), 0u) << inputError(noOuter);
}

TEST(PrsStudy, OutOfRangeValuesAreEchoedWithTheRange)
{
    Json json = exampleJson("standard_published");
    json["rollers"]["count"] = 2.5;
    EXPECT_EQ(inputError(json), "bad.json: rollers.count: expected an integer in 1…64, found 2.5");
    json["rollers"]["count"] = 65;
    EXPECT_EQ(inputError(json), "bad.json: rollers.count: expected 1…64, found 65");
    json = exampleJson("standard_published");
    json["profile_angle_deg"] = 150;
    EXPECT_EQ(inputError(json), "bad.json: profile_angle_deg: expected 20…140, found 150");
    json = exampleJson("standard_published");
    json["rollers"]["hand"] = std::string(500, 'x');
    const std::string hand = inputError(json);
    EXPECT_EQ(hand.rfind("bad.json: rollers.hand: expected \"right\" or \"left\", found \"xxx", 0), 0u) << hand;
    EXPECT_LT(hand.size(), 200u) << hand;
}

TEST(PrsRun, WorkBeyondTheLimitIsRefusedUnlessAllowLarge)
{
    // 10⁶ samples × 5 rollers × 31 turns × two equilibria ≈ 2·10¹¹ contact evaluations.
    Json json = exampleJson("standard_published");
    json["monte_carlo"]["samples"] = 1000000;
    const Domain prs = domain();
    const Command& run = prs.commands.front();
    CommandInput in{"big.json", json, {{"threads", "1"}}};
    Progress progress;
    try
    {
        run.runPart(in, 0, 1, progress);
        ADD_FAILURE() << "a run of 10⁶ samples was not refused";
    }
    catch (const InputError& e)
    {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind("monte_carlo.samples: the run would need about", 0), 0u) << message;
        EXPECT_NE(message.find("--allow-large"), std::string::npos) << message;
    }
    // Allowed, the run starts: a cancelled progress stops it at once.
    in.allowLarge = true;
    progress.cancel();
    EXPECT_THROW(run.runPart(in, 0, 1, progress), Cancelled);
}

TEST(PrsStudy, EveryExampleRunsCleanly)
{
    for (const std::string name : {"standard_published", "standard_elastic", "inverted", "recirculating", "differential"})
    {
        SCOPED_TRACE(name);
        const Analysis a = analyse(example(name));
        EXPECT_TRUE(a.warnings.empty());
        EXPECT_GT(a.play.backlash(), 0.0);
        EXPECT_GT(a.nominal.stiffness, 1e4);
        EXPECT_NEAR(sum(a.atLoad.screwLoad[0]) - sum(a.atLoad.screwLoad[1]), a.study.load.axial, 1e-8 * a.study.load.axial);
        for (const auto* branch : {&a.curve.loadingPositive, &a.curve.unloadingPositive})
            for (std::size_t k = 1; k < branch->force.size(); ++k)
                EXPECT_EQ(branch->displacement[k] > branch->displacement[k - 1], branch->force[k] > branch->force[k - 1]);
    }
}
