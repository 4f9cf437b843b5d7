// The column model against the literature's benchmark of distillation dynamics, Skogestad
// and Morari's column A: the published steady state, the known ill-conditioning and signs
// of its LV gain matrix, step identification against the linearised model, and its
// published gains and dominant time constant.
#include "column/design.h"
#include "column/openloop.h"
#include "column/study.h"
#include "io/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace verstak;
using namespace verstak::column;

namespace {

Json benchmarkJson()
{
    return loadJsonFile(std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/column/benchmark_column_a.json");
}

/// Column A with the identification only (no experiments).
Study identificationStudy()
{
    Json s = benchmarkJson();
    s["experiments"] = Json::array();
    return parseStudy(s, "benchmark_column_a.json");
}

} // namespace

TEST(ColumnBenchmark, ColumnASteadyStateIsThePublishedOne)
{
    const Study study = parseStudy(benchmarkJson(), "benchmark_column_a.json");
    const DesignPoint point = designPlant(study);
    ASSERT_EQ(point.columns.size(), 1u);
    const ColumnDesign& d = point.columns[0];
    EXPECT_EQ(d.stages, 39);
    EXPECT_NEAR(d.D, 30.0, 1e-9);                    // V − L = 0.5 kmol/min
    const double xD = point.profiles[0].front()[0];
    const double xB = point.profiles[0].back()[0];
    std::printf("column A steady state: xD = %.6f, xB = %.6f\n", xD, xB);
    EXPECT_NEAR(xD, 0.99, 1e-4);
    EXPECT_NEAR(xB, 0.01, 1e-4);
}

TEST(ColumnBenchmark, GainMatrixIsIllConditionedWithTheLvSignsAndStepsAgreeWithTheLinearisation)
{
    Progress progress;
    const Study study = identificationStudy();
    const OpenLoopResult result = runOpenLoop(study, progress);
    ASSERT_TRUE(result.identified);
    const IdentificationResult& id = result.identification;
    const Eigen::MatrixXd G = 60.0 * id.gainStep;      // per kmol/min, as published
    const Eigen::MatrixXd Gl = 60.0 * id.gainLinear;
    std::printf("G (steps)      = [%.4f %.4f; %.4f %.4f], condition %.1f, RGA11 %.2f\n", G(0, 0), G(0, 1), G(1, 0),
                G(1, 1), id.conditionStep, id.rgaStep11);
    std::printf("G (linearised) = [%.4f %.4f; %.4f %.4f], condition %.1f\n", Gl(0, 0), Gl(0, 1), Gl(1, 0), Gl(1, 1),
                id.conditionLinear);
    std::printf("slowest time constant %.2f min (eigenvalue), %.2f min (step tail)\n", id.slowestTimeConstant_s / 60.0,
                id.tailTimeConstant_s / 60.0);
    // LV: more reflux at the same boil-up means less distillate, so the light key stays in
    // the column and both Xd and Xw rise; more boil-up lowers both.
    EXPECT_GT(G(0, 0), 0.0);
    EXPECT_LT(G(0, 1), 0.0);
    EXPECT_GT(G(1, 0), 0.0);
    EXPECT_LT(G(1, 1), 0.0);
    EXPECT_GT(id.conditionStep, 100.0);
    EXPECT_GT(id.conditionLinear, 100.0);
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            EXPECT_NEAR(G(i, j) / Gl(i, j), 1.0, 0.02) << i << ", " << j;
    EXPECT_NEAR(id.tailTimeConstant_s / id.slowestTimeConstant_s, 1.0, 0.02);
    // The literature's column A: G(0) = [0.878 −0.864; 1.082 −1.096] per kmol/min (Skogestad and
    // Postlethwaite, Multivariable Feedback Control), dominant time constant 194 min (Skogestad 1997).
    const double published[2][2] = {{0.878, -0.864}, {1.082, -1.096}};
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            EXPECT_NEAR(G(i, j) / published[i][j], 1.0, 0.01) << i << ", " << j;
    EXPECT_NEAR(id.slowestTimeConstant_s / 60.0 / 194.0, 1.0, 0.01);
}
