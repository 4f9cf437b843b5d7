// INS studies: field-named validation errors, the shipped examples, the run output
// (figures with data, the comparison table, no NaN), Monte Carlo split over parts equal
// to one process, cancellation.
#include "common/domain.h"
#include "common/error.h"
#include "common/progress.h"
#include "ins/engine.h"
#include "ins/run.h"
#include "ins/study.h"
#include "io/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

using namespace verstak;
using namespace verstak::ins;

namespace {

Json small()
{
    return Json{{"verstak", 1},
                {"domain", "ins"},
                {"model", "channel"},
                {"duration_s", 60},
                {"step_s", 0.1},
                {"truth", {{"sensors", {{"accel_bias_mg", 0.2}, {"gyro_markov_sigma_dph", 1}}}}},
                {"gnss", {{"period_s", 1}, {"outages", {{20, 30}}}}}};
}

std::string errorOf(const Json& json)
{
    try
    {
        parseStudy(json, "bad.json");
    }
    catch (const InputError& e)
    {
        return e.what();
    }
    return "no error";
}

/// Remove what a timing measurement puts into a result, so results can be compared.
void dropTimings(Json& j)
{
    if (j.is_object())
    {
        for (const char* key : {"ns_per_prediction", "ns_per_update", "ns_per_model_rebuild", "total_ms",
                                "clock_overhead_ns", "ns"})
            j.erase(key);
        for (auto& [key, value] : j.items())
            dropTimings(value);
    }
    else if (j.is_array())
        for (auto& value : j)
            dropTimings(value);
}

void expectFinite(const Json& j, const std::string& where = "result")
{
    if (j.is_number_float())
        EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
    else if (j.is_object())
        for (const auto& [key, value] : j.items())
            expectFinite(value, where + "." + key);
    else if (j.is_array())
        for (std::size_t i = 0; i < j.size(); ++i)
            expectFinite(j[i], where + "[" + std::to_string(i) + "]");
}

} // namespace

TEST(InsStudy, BadFieldsAreNamed)
{
    Json j = small();
    j["duration_s"] = -5;
    EXPECT_NE(errorOf(j).find("bad.json: duration_s: expected 1…1e+06, found -5"), std::string::npos) << errorOf(j);
    j = small();
    j["gnss"]["outages"] = {{30, 20}};
    EXPECT_NE(errorOf(j).find("gnss.outages[0]: the outage ends (20 s) before it starts (30 s)"), std::string::npos)
        << errorOf(j);
    j = small();
    j["estimators"] = {"kf", "ukf"};
    EXPECT_NE(errorOf(j).find("estimators[1]: unknown estimator \"ukf\""), std::string::npos) << errorOf(j);
    j = small();
    j["filter"] = {{"discretisation", "tustin"}};
    EXPECT_NE(errorOf(j).find("filter.discretisation: expected \"exact\" or \"euler\""), std::string::npos);
    j = small();
    j["truth"]["sensors"]["gyro_drift"] = 1;
    EXPECT_NE(errorOf(j).find("truth.sensors"), std::string::npos) << errorOf(j);
    EXPECT_NE(errorOf(j).find("gyro_drift"), std::string::npos) << errorOf(j);
    j = small();
    j["duration_s"] = 1e6;
    j["step_s"] = 1e-4;
    EXPECT_NE(errorOf(j).find("filter steps"), std::string::npos) << errorOf(j);
}

TEST(InsStudy, ExamplesValidate)
{
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/ins"))
    {
        const Json json = loadJsonFile(entry.path().string());
        EXPECT_NO_THROW(findDomain("ins")->validate(json, entry.path().string())) << entry.path();
        ++count;
    }
    EXPECT_GE(count, 2);
}

TEST(InsStudy, RunOutputHasDataEverywhereAndNoNaN)
{
    const Json json = small();
    CommandInput input;
    input.path = "small.json";
    input.study = json;
    Progress progress;
    const RunOutput out = findCommand(*findDomain("ins"), "run")->run(input, progress);
    expectFinite(out.result);
    ASSERT_FALSE(out.figures.empty());
    for (const auto& f : out.figures)
    {
        ASSERT_FALSE(f.series.empty()) << f.id;
        for (const auto& s : f.series)
            for (double v : s.y)
                ASSERT_TRUE(std::isfinite(v)) << f.id << " " << s.name;
    }
    ASSERT_EQ(out.tables[0].id, "comparison");
    EXPECT_EQ(out.tables[0].rows.size(), 5u);
    // No GNSS in the outage: the epochs skip 20..30 s.
    for (const auto& t : out.result.at("gnss_epochs_s"))
        EXPECT_FALSE(t.get<double>() >= 20.0 && t.get<double>() < 30.0);
    EXPECT_EQ(out.result.at("gnss_epochs_s").size(), 51u);
}

TEST(InsStudy, MonteCarloSplitIntoPartsEqualsOneProcess)
{
    Json json = small();
    json["monte_carlo_runs"] = 5;
    CommandInput input;
    input.path = "mc.json";
    input.study = json;
    const Command& run = *findCommand(*findDomain("ins"), "run");
    Progress progress;
    Json whole = run.run(input, progress).result;
    std::vector<Json> parts;
    for (int p = 0; p < 3; ++p)
        parts.push_back(run.runPart(input, p, 3, progress));
    Json merged = run.mergeParts(input, parts).result;
    dropTimings(whole);
    dropTimings(merged);
    EXPECT_EQ(whole, merged);
    EXPECT_EQ(whole.at("monte_carlo").at("runs").get<int>(), 5);
}

TEST(InsStudy, CancelStopsTheRun)
{
    const Study study = parseStudy(small(), "small.json");
    Progress progress;
    progress.cancel();
    EXPECT_THROW(runStudy(study, progress), Cancelled);
}
