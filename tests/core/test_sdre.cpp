// SDRE domain: the article's example against its closed forms, the suboptimal method's
// qualitative claims (figs. 1–3), LQR on the linearisation, input validation with
// field-named errors, the shipped examples, the run output and cancellation.
#include "common/domain.h"
#include "common/error.h"
#include "io/json.h"
#include "sdre/model.h"
#include "sdre/run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

using namespace verstak;
using namespace verstak::sdre;

namespace {

std::string studyPath(const std::string& name)
{
    return std::string(VERSTAK_SOURCE_DIR) + "/resources/studies/sdre/" + name;
}

Json loadStudyJson(const std::string& name)
{
    return loadJsonFile(studyPath(name));
}

Study loadStudy(const std::string& name)
{
    return parseStudy(loadStudyJson(name), name);
}

/// Closed-form optimal path of the article's example: dx/dt = −x√(x² + 3) (24), x(0) = x0.
double optimalPath(double x0, double t)
{
    const double root3 = std::sqrt(3.0);
    return root3 / std::sinh(std::asinh(root3 / x0) + root3 * t);
}

/// Value function V(x0) = ∫0^x0 S(ξ)ξ dξ with S(x) = x + √(x² + 3).
double valueFunction(double x0)
{
    return x0 * x0 * x0 / 3.0 + (std::pow(x0 * x0 + 3.0, 1.5) - std::pow(3.0, 1.5)) / 3.0;
}

const ControllerResult& controller(const Result& result, const std::string& name)
{
    const ControllerResult* found = result.find(name);
    if (!found)
        throw std::runtime_error("controller " + name + " missing from the result");
    return *found;
}

/// Result of the article study, computed once for the tests that only read it.
const Result& articleResult()
{
    static const Result result = [] {
        Progress progress;
        return runStudy(loadStudy("article.json"), progress);
    }();
    return result;
}

/// The InputError message parseStudy() gives for `study` (empty if it parses).
std::string inputErrorOf(const Json& study)
{
    try
    {
        parseStudy(study, "test.json");
    }
    catch (const InputError& error)
    {
        return error.what();
    }
    return {};
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

// ---- the article's example -----------------------------------------------------------

TEST(SdreArticle, OptimalPathMatchesClosedForm)
{
    const ControllerResult& sdre = controller(articleResult(), "sdre");
    ASSERT_EQ(sdre.t.size(), 501u);
    double worst = 0.0;
    for (std::size_t k = 0; k < sdre.t.size(); ++k)
        worst = std::max(worst, std::abs(sdre.x[k](0) - optimalPath(1.0, sdre.t[k])));
    std::cout << "[ measured ] max |x_sdre(t) - sqrt(3)/sinh(asinh(sqrt(3)) + sqrt(3) t)| = " << worst << "\n";
    EXPECT_LT(worst, 1e-6);
    // S(x0) = x0 + √(x0² + 3) = 3 at x0 = 1; u = −S(x)x.
    EXPECT_NEAR(sdre.riccatiAtStart(0, 0), 3.0, 1e-10);
    EXPECT_NEAR(sdre.u.front()(0), -3.0, 1e-10);
    for (std::size_t k = 0; k < sdre.t.size(); k += 50)
    {
        const double x = sdre.x[k](0);
        EXPECT_NEAR(sdre.u[k](0), -(x + std::sqrt(x * x + 3.0)) * x, 1e-9) << "t = " << sdre.t[k];
    }
}

TEST(SdreArticle, OptimalCostEqualsValueFunction)
{
    const ControllerResult& sdre = controller(articleResult(), "sdre");
    const double V = valueFunction(1.0);
    EXPECT_NEAR(V, 1.26795, 1e-5);
    std::cout << "[ measured ] J_sdre(5 s) = " << sdre.J_final << ", V(x0) = " << V
              << ", difference = " << sdre.J_final - V << "\n";
    EXPECT_NEAR(sdre.J_final, V, 1e-5);
    // J(t) = V(x0) − V(x(t)) along the optimal path.
    for (std::size_t k = 0; k < sdre.t.size(); k += 25)
        EXPECT_NEAR(sdre.J[k], V - valueFunction(sdre.x[k](0)), 1e-6) << "t = " << sdre.t[k];
}

TEST(SdreArticle, SuboptimalStartsFromS0AndRunsBelowTheOptimalPath)
{
    const ControllerResult& sdre = controller(articleResult(), "sdre");
    const ControllerResult& suboptimal = controller(articleResult(), "suboptimal");
    // S0 solves S0² − 2 S0 − 3 = 0 (16): S0 = 3.
    EXPECT_NEAR(suboptimal.riccatiAtStart(0, 0), 3.0, 1e-10);
    ASSERT_EQ(suboptimal.s.size(), suboptimal.t.size());
    EXPECT_EQ(suboptimal.s.front()(0, 0), 0.0);
    // Fig. 1: the suboptimal path lies below the optimal one for t > 0 ...
    for (std::size_t k = 1; k < sdre.t.size(); ++k)
        ASSERT_LT(suboptimal.x[k](0), sdre.x[k](0)) << "t = " << sdre.t[k];
    // ... fig. 2: at a higher cost.
    std::cout << "[ measured ] article J: sdre " << sdre.J_final << ", suboptimal " << suboptimal.J_final << ", lqr "
              << controller(articleResult(), "lqr").J_final << "\n";
    EXPECT_GT(suboptimal.J_final, sdre.J_final + 1e-4);
}

TEST(SdreArticle, SuboptimalFollowsTheArticlesScalarLaw)
{
    // For the scalar example (20) reads ds/dt = −(x³ − x²(S0 + s))·H with
    // H = 3/2 x² − ½(S0 + s)² x² + (S0 + s) x³, and (25) dx/dt = x² − 3x − s x.
    const Study study = loadStudy("article.json");
    const ClosedLoop loop(study, ControllerKind::Suboptimal);
    Eigen::VectorXd y(3);
    y << 0.7, 0.1, 0.2; // x, J, s
    Eigen::VectorXd dydt;
    loop.rhs(0.3, y, dydt);
    const double x = 0.7, s = 0.2, S = 3.0 + s;
    const double H = 1.5 * x * x - 0.5 * S * S * x * x + S * x * x * x;
    EXPECT_NEAR(dydt(0), x * x - 3.0 * x - s * x, 1e-12);
    EXPECT_NEAR(dydt(2), -(x * x * x - x * x * S) * H, 1e-12);
    EXPECT_NEAR(loop.evaluate(0.3, y).hamiltonian, H, 1e-12);
    EXPECT_NEAR(dydt(1), 0.5 * (3.0 * x * x + S * S * x * x), 1e-12);
}

TEST(SdreArticle, HamiltoniansVanish)
{
    const ControllerResult& sdre = controller(articleResult(), "sdre");
    const ControllerResult& suboptimal = controller(articleResult(), "suboptimal");
    const double sdreMax = maxAbsHamiltonian(sdre);
    std::cout << "[ measured ] max |H_sdre| = " << sdreMax << ", max |H_suboptimal| = " << maxAbsHamiltonian(suboptimal)
              << ", |H_suboptimal(T)| = " << std::abs(suboptimal.H.back()) << "\n";
    EXPECT_LT(sdreMax, 1e-10);
    // Fig. 3: the suboptimal Hamiltonian is zero at x0 (S0 solves (16) there), departs from
    // zero during the transient and returns to it.
    EXPECT_NEAR(suboptimal.H.front(), 0.0, 1e-12);
    const double suboptimalMax = maxAbsHamiltonian(suboptimal);
    EXPECT_GT(suboptimalMax, 1e-3);
    EXPECT_LT(std::abs(suboptimal.H.back()), 1e-6 * suboptimalMax);
}

TEST(SdreArticle, LqrOnTheLinearisation)
{
    const Result& result = articleResult();
    const ControllerResult& lqr = controller(result, "lqr");
    // f(x) = x²: ∂f/∂x(0) = 0, so the ARE is −P² + 3 = 0, P = K = √3.
    EXPECT_NEAR(result.linearisedA(0, 0), 0.0, 1e-9);
    EXPECT_NEAR(result.linearisedB(0, 0), 1.0, 1e-15);
    EXPECT_NEAR(lqr.riccatiAtStart(0, 0), std::sqrt(3.0), 1e-9);
    EXPECT_NEAR(lqr.gainAtStart(0, 0), std::sqrt(3.0), 1e-9);
    for (std::size_t k = 0; k < lqr.t.size(); k += 50)
        EXPECT_NEAR(lqr.u[k](0), -std::sqrt(3.0) * lqr.x[k](0), 1e-9);
    EXPECT_GE(lqr.J_final, controller(result, "sdre").J_final);
    // Closed-loop eigenvalue of A(x) − B K = x − √3 at the start.
    EXPECT_NEAR(lqr.eigenvalues.front()(0).real(), 1.0 - std::sqrt(3.0), 1e-9);
}

TEST(SdreArticle, HigherInitialStateCostsTheValueFunction)
{
    Json json = loadStudyJson("article.json");
    json["x0"] = Json::array({2.0});
    json["controllers"] = Json::array({"sdre"});
    json["horizon_s"] = 6.0;
    Progress progress;
    const Result result = runStudy(parseStudy(json, "x0=2"), progress);
    ASSERT_EQ(result.controllers.size(), 1u);
    EXPECT_NEAR(result.controllers[0].J_final, valueFunction(2.0), 1e-5);
}

// ---- input validation ------------------------------------------------------------------

TEST(SdreStudy, ParsesTheArticleStudy)
{
    const Study study = loadStudy("article.json");
    EXPECT_EQ(study.plant.states, 1);
    EXPECT_EQ(study.plant.inputs, 1);
    EXPECT_EQ(study.Q(0, 0), 3.0);
    EXPECT_EQ(study.R(0, 0), 1.0);
    EXPECT_EQ(study.x0(0), 1.0);
    EXPECT_EQ(study.samples, 501);
    EXPECT_EQ(study.controllers.size(), 3u);
    EXPECT_EQ(study.gamma, 1.0);
    EXPECT_EQ(study.integrator.method, OdeOptions::Method::Bdf);
}

TEST(SdreStudy, RoundTripsThroughJson)
{
    for (const char* name : {"article.json", "pendulum.json", "vanderpol.json", "attitude3.json"})
    {
        const Study study = loadStudy(name);
        const Json saved = toJson(study);
        const Study again = parseStudy(saved, name);
        EXPECT_EQ(toJson(again), saved) << name;
        EXPECT_EQ(again.x0, study.x0) << name;
        EXPECT_EQ(again.Q, study.Q) << name;
    }
}

TEST(SdreStudy, BadExpressionNamesTheEntry)
{
    Json json = loadStudyJson("pendulum.json");
    json["plant"]["A"][1][0] = "9.81*sin(x1 +* 2)";
    std::string message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "test.json: plant.A[1][0]: ")) << message;

    json = loadStudyJson("pendulum.json");
    json["plant"]["B"][1][0] = "y + 1";
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "plant.B[1][0]")) << message;
    EXPECT_TRUE(contains(message, "'y'")) << message;

    json = loadStudyJson("pendulum.json");
    json["plant"]["f"][0] = true;
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "plant.f[0]: expected an expression")) << message;
}

TEST(SdreStudy, MatrixShapesAreChecked)
{
    Json json = loadStudyJson("vanderpol.json");
    json["Q"] = Json::parse("[[1, 0, 0], [0, 1, 0]]");
    std::string message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "Q: expected 2×2, found 2×3")) << message;

    json = loadStudyJson("vanderpol.json");
    json["plant"]["A"] = Json::parse(R"([[0, 1, 2], [-1, "1 - x1^2", 0]])");
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "plant.A: expected 2×2, found 2×3")) << message;

    json = loadStudyJson("vanderpol.json");
    json["plant"]["B"] = Json::parse("[[0, 1], [1, 0]]");
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "plant.B: expected 2×1, found 2×2")) << message;

    json = loadStudyJson("vanderpol.json");
    json["plant"]["f"] = Json::parse(R"(["x2"])");
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "plant.f: expected 2 expressions")) << message;

    json = loadStudyJson("vanderpol.json");
    json["x0"] = Json::parse("[1, 2, 3]");
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "x0: expected 2 entries")) << message;
}

TEST(SdreStudy, WeightsMustBeDefinite)
{
    Json json = loadStudyJson("vanderpol.json");
    json["R"] = Json::parse("[[0]]");
    std::string message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "R: not symmetric positive definite")) << message;

    json = loadStudyJson("vanderpol.json");
    json["Q"] = Json::parse("[[1, 2], [2, 1]]");
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "Q: not symmetric positive semi-definite")) << message;

    json = loadStudyJson("vanderpol.json");
    json["Q"] = Json::parse("[[1, 0.5], [0, 1]]");
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "Q: not symmetric positive semi-definite")) << message;

    json = loadStudyJson("vanderpol.json");
    json["Q"] = Json::parse("[[0, 0], [0, 1]]"); // semi-definite is allowed
    EXPECT_EQ(inputErrorOf(json), "");
}

TEST(SdreStudy, ControllersAndScalarsAreChecked)
{
    Json json = loadStudyJson("article.json");
    json["controllers"] = Json::parse(R"(["sdre", "foo"])");
    std::string message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "controllers[1]: unknown controller 'foo' (sdre, suboptimal, lqr)")) << message;

    json["controllers"] = Json::parse(R"(["lqr", "lqr"])");
    EXPECT_TRUE(contains(inputErrorOf(json), "controllers[1]")) << inputErrorOf(json);

    json = loadStudyJson("article.json");
    json["horizon_s"] = 0;
    EXPECT_TRUE(contains(inputErrorOf(json), "horizon_s: must be > 0")) << inputErrorOf(json);

    json = loadStudyJson("article.json");
    json["samples"] = 1;
    EXPECT_TRUE(contains(inputErrorOf(json), "samples: ")) << inputErrorOf(json);

    json = loadStudyJson("article.json");
    json["suboptimal"]["gamma"] = -1;
    EXPECT_TRUE(contains(inputErrorOf(json), "suboptimal.gamma: must be > 0")) << inputErrorOf(json);

    json = loadStudyJson("article.json");
    json["integrator"]["method"] = "euler";
    EXPECT_TRUE(contains(inputErrorOf(json), "integrator.method: unknown method 'euler'")) << inputErrorOf(json);

    json = loadStudyJson("article.json");
    json["horizon"] = 3; // a typo of horizon_s must not be silently ignored
    EXPECT_TRUE(contains(inputErrorOf(json), "horizon: unknown field")) << inputErrorOf(json);

    json = loadStudyJson("article.json");
    json["domain"] = "column";
    EXPECT_TRUE(contains(inputErrorOf(json), "domain")) << inputErrorOf(json);
}

TEST(SdreStudy, SdcFactorisationMustReproduceF)
{
    // A(x) = 2 x1 does not factor f = x1²: A(x)·x = 2x1² ≠ x1².
    Json json = loadStudyJson("article.json");
    json["plant"]["A"] = Json::parse(R"([["2*x1"]])");
    std::string message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "test.json: plant.A: the SDC form must satisfy A(x)·x = f(x)")) << message;

    // Consistent at x0 = (2, 0) but not elsewhere: only the sample points around x0 catch it.
    json = loadStudyJson("vanderpol.json");
    json["plant"]["A"][1][1] = "1 - 4";
    json["plant"]["f"][1] = "-x1 - 3*x2";
    EXPECT_EQ(inputErrorOf(json), ""); // consistent, just another plant
    json["plant"]["f"][1] = "-x1 + (1 - x1^2)*x2";
    json["plant"]["A"][1][1] = "1 - 4 + x2";
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "plant.A: the SDC form must satisfy")) << message;

    json = loadStudyJson("article.json");
    json["plant"]["f"] = Json::parse(R"(["x1^2 + 1"])");
    json["plant"]["A"] = Json::parse(R"([["x1 + 1/x1"]])");
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "plant.")) << message;

    json = loadStudyJson("article.json");
    json["plant"]["f"] = Json::parse(R"(["x1^2 + 1"])");
    json["plant"]["A"] = Json::parse(R"([["x1"]])");
    message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "plant.f[0]: f(0) must be 0")) << message;
}

TEST(SdreStudy, UnguardedSingularityIsReportedAtTheEntry)
{
    Json json = loadStudyJson("pendulum.json");
    json["plant"]["A"][1][0] = "9.81*sin(x1)/x1";
    const std::string message = inputErrorOf(json);
    EXPECT_TRUE(contains(message, "plant.A[1][0]: not finite at x = 0")) << message;
}

// ---- examples, output, registry --------------------------------------------------------

TEST(SdreExamples, AllControllersSucceedOnEveryExample)
{
    for (const char* name : {"article.json", "pendulum.json", "vanderpol.json", "attitude3.json"})
    {
        const Study study = loadStudy(name);
        EXPECT_FALSE(study.description.empty()) << name;
        Progress progress;
        const Result result = runStudy(study, progress);
        ASSERT_EQ(result.controllers.size(), 3u) << name;
        std::cout << "[ measured ] " << name << ":";
        for (const auto& c : result.controllers)
        {
            std::cout << "  J_" << c.name << " = " << c.J_final << " (steps " << c.integratorSteps << ", "
                      << c.warnings.size() << " warnings)";
            for (std::size_t k = 0; k < c.t.size(); ++k)
                ASSERT_TRUE(c.x[k].allFinite() && c.u[k].allFinite() && std::isfinite(c.H[k])) << name << " " << c.name;
            // Every example settles: no "did not settle" warning, and the state decays.
            EXPECT_LT(c.x.back().norm(), 0.02 * study.x0.norm()) << name << " " << c.name;
            for (const auto& warning : c.warnings)
                std::cout << "\n    warning: " << warning;
        }
        std::cout << "\n";
        // The article's claim J(x*, u*) > J(x, u): the suboptimal controller costs more than
        // SDRE. Proven only for the scalar case; the shipped examples all show it.
        EXPECT_GT(controller(result, "suboptimal").J_final, controller(result, "sdre").J_final) << name;
        EXPECT_NEAR(maxAbsHamiltonian(controller(result, "sdre")), 0.0,
                    1e-8 * std::max(1.0, controller(result, "sdre").J.back()))
            << name;
    }
}

TEST(SdreExamples, ThreeStatePlantGivesAPhaseSpaceScene)
{
    const Study study = loadStudy("attitude3.json");
    Progress progress;
    const Result result = runStudy(study, progress);
    const RunOutput output = makeRunOutput(study, result);
    ASSERT_EQ(output.scenes.size(), 1u);
    const Scene3D& scene = output.scenes.front();
    EXPECT_EQ(scene.id, "phase3d");
    ASSERT_EQ(scene.polylines.size(), 3u);
    for (const auto& line : scene.polylines)
    {
        ASSERT_EQ(line.points.size(), static_cast<std::size_t>(study.samples));
        EXPECT_DOUBLE_EQ(line.points.front()[2], 2.0);
    }
    ASSERT_EQ(scene.markers.size(), 2u);
    EXPECT_EQ(scene.markers[0].second[0], 1.5);
    // s(t) stays symmetric (only its upper triangle is integrated).
    const ControllerResult& suboptimal = controller(result, "suboptimal");
    EXPECT_EQ(suboptimal.s.back(), suboptimal.s.back().transpose());
    EXPECT_GT(suboptimal.s.back().norm(), 0.0);
    // The phase portrait of a 3-state plant is the scene, plus the x1–x2 projection.
    bool phase = false;
    for (const auto& figure : output.figures)
        phase = phase || figure.id == "phase";
    EXPECT_TRUE(phase);
}

TEST(SdreExamples, KineticEnergyIsTheExactValueFunctionOfTheRigidBody)
{
    // Euler's equations: the gyroscopic terms do no work, so V = ½ωᵀJω solves the HJB
    // exactly with u = −ω, which is the LQR design at 0 (P = J). An independent check of
    // the n = 3 pipeline: J_lqr(t) = V(x0) − V(x(t)), H_lqr ≡ 0, and SDRE costs no less.
    const Study study = loadStudy("attitude3.json");
    Progress progress;
    const Result result = runStudy(study, progress);
    const Eigen::Vector3d inertia(2.0, 1.5, 1.0);
    auto kinetic = [&](const Eigen::VectorXd& w) { return 0.5 * w.dot(inertia.cwiseProduct(w)); };
    const ControllerResult& lqr = controller(result, "lqr");
    EXPECT_NEAR(kinetic(study.x0), 5.0, 1e-12);
    EXPECT_LT((lqr.riccatiAtStart - Eigen::MatrixXd(inertia.asDiagonal())).norm(), 1e-9);
    for (std::size_t k = 0; k < lqr.t.size(); k += 20)
        EXPECT_NEAR(lqr.J[k], kinetic(study.x0) - kinetic(lqr.x[k]), 1e-6) << "t = " << lqr.t[k];
    EXPECT_LT(maxAbsHamiltonian(lqr), 1e-10);
    std::cout << "[ measured ] attitude3: J_lqr = " << lqr.J_final << " (V(x0) = 5), J_sdre = "
              << controller(result, "sdre").J_final << "\n";
    EXPECT_GT(controller(result, "sdre").J_final, lqr.J_final);
}

TEST(SdreExamples, DivergingAdaptationIsReportedWithAHint)
{
    // From x0 = (2, 0) the Van der Pol damping at x0 is −3, S0 is far too weak for the
    // origin and the gradient law (20) runs away.
    Json json = loadStudyJson("vanderpol.json");
    json["x0"] = Json::parse("[2, 0]");
    json["controllers"] = Json::parse(R"(["suboptimal"])");
    const Study study = parseStudy(json, "vanderpol-far");
    Progress progress;
    try
    {
        runStudy(study, progress);
        FAIL() << "the adaptation was expected to diverge";
    }
    catch (const NumericError& error)
    {
        const std::string message = error.what();
        EXPECT_EQ(message.rfind("suboptimal: ", 0), 0u) << message;
        EXPECT_TRUE(contains(message, "suboptimal.gamma")) << message;
    }
}

TEST(SdreOutput, ResultJsonHasAllKeys)
{
    const Study study = loadStudy("article.json");
    const RunOutput output = makeRunOutput(study, articleResult());
    const Json& json = output.result;
    EXPECT_EQ(json["domain"], "sdre");
    EXPECT_EQ(json["study"], study.name);
    ASSERT_TRUE(json["controllers"].is_object());
    for (const char* name : {"sdre", "suboptimal", "lqr"})
    {
        ASSERT_TRUE(json["controllers"].contains(name)) << name;
        const Json& c = json["controllers"][name];
        for (const char* key : {"t", "x", "u", "J", "H", "J_final", "eigenvalues", "warnings"})
            EXPECT_TRUE(c.contains(key)) << name << "." << key;
        EXPECT_EQ(c.contains("s"), std::string(name) == "suboptimal") << name;
        EXPECT_EQ(c["t"].size(), 501u);
        EXPECT_EQ(c["x"].size(), 501u);
        EXPECT_EQ(c["x"][0].size(), 1u);
        EXPECT_EQ(c["u"].size(), 501u);
        EXPECT_EQ(c["J"].size(), 501u);
        EXPECT_EQ(c["H"].size(), 501u);
        EXPECT_TRUE(c["J_final"].is_number());
    }
    EXPECT_EQ(json["controllers"]["suboptimal"]["s"].size(), 501u);
    EXPECT_EQ(json["controllers"]["suboptimal"]["s"][0][0][0], 0.0);
}

TEST(SdreOutput, FiguresTablesAndColours)
{
    const Study study = loadStudy("article.json");
    const RunOutput output = makeRunOutput(study, articleResult());
    EXPECT_FALSE(output.title.empty());
    EXPECT_FALSE(output.parameters.empty());
    std::map<std::string, const Figure*> figures;
    for (const auto& figure : output.figures)
        figures[figure.id] = &figure;
    for (const char* id : {"x_t", "u_t", "J_t", "H_t", "s_t"})
        ASSERT_TRUE(figures.count(id)) << id;
    EXPECT_FALSE(figures.count("phase")); // n = 1: no phase portrait
    EXPECT_TRUE(output.scenes.empty());
    const Figure& states = *figures["x_t"];
    ASSERT_EQ(states.series.size(), 3u);
    EXPECT_EQ(states.series[0].color, "#1f77b4");
    EXPECT_EQ(states.series[1].color, "#d62728");
    EXPECT_EQ(states.series[2].color, "#2ca02c");
    for (const auto& figure : output.figures)
        for (const auto& series : figure.series)
        {
            ASSERT_EQ(series.x.size(), series.y.size()) << figure.id;
            for (double v : series.y)
                ASSERT_TRUE(std::isfinite(v)) << figure.id << " " << series.name;
        }

    std::map<std::string, const Table*> tables;
    for (const auto& table : output.tables)
        tables[table.id] = &table;
    ASSERT_TRUE(tables.count("comparison"));
    EXPECT_EQ(tables["comparison"]->rows.size(), 3u);
    EXPECT_EQ(tables["comparison"]->columns.size(), 6u);
    for (const char* id : {"series_sdre", "series_suboptimal", "series_lqr"})
    {
        ASSERT_TRUE(tables.count(id)) << id;
        EXPECT_FALSE(tables[id]->inReport);
        EXPECT_EQ(tables[id]->columns, (std::vector<std::string>{"t", "x1", "u1", "J", "H"}));
        EXPECT_EQ(tables[id]->rows.size(), 501u);
    }
}

TEST(SdreOutput, TwoStatePhasePortrait)
{
    const Study study = loadStudy("vanderpol.json");
    Progress progress;
    const RunOutput output = makeRunOutput(study, runStudy(study, progress));
    const Figure* phase = nullptr;
    for (const auto& figure : output.figures)
        if (figure.id == "phase")
            phase = &figure;
    ASSERT_TRUE(phase);
    EXPECT_TRUE(phase->equalAspect);
    ASSERT_GE(phase->series.size(), 3u);
    EXPECT_EQ(phase->series[0].x.front(), study.x0(0));
    EXPECT_EQ(phase->series[0].y.front(), study.x0(1));
    // Two state components per controller in x_t: solid and dashed in the controller's colour.
    for (const auto& figure : output.figures)
        if (figure.id == "x_t")
        {
            ASSERT_EQ(figure.series.size(), 6u);
            EXPECT_EQ(figure.series[0].color, figure.series[1].color);
            EXPECT_FALSE(figure.series[0].dashed);
            EXPECT_TRUE(figure.series[1].dashed);
        }
    EXPECT_TRUE(output.scenes.empty());
}

TEST(SdreRun, DivergingPathIsANumericErrorNamingTheController)
{
    // An unstable plant whose input cannot act (B = 0 away from x0 is rejected at parse, so
    // use a finite-escape drift that outruns a tiny control): dx/dt = x³ + 1e-3 u.
    Json json = loadStudyJson("article.json");
    json["plant"]["f"] = Json::parse(R"(["x1^3"])");
    json["plant"]["A"] = Json::parse(R"([["x1^2"]])");
    json["plant"]["B"] = Json::parse("[[1e-3]]");
    json["Q"] = Json::parse("[[1e-6]]");
    json["R"] = Json::parse("[[1e6]]");
    json["x0"] = Json::parse("[3]");
    json["controllers"] = Json::parse(R"(["lqr"])");
    const Study study = parseStudy(json, "escape");
    Progress progress;
    try
    {
        runStudy(study, progress);
        FAIL() << "a finite-escape path must not produce a result";
    }
    catch (const NumericError& error)
    {
        EXPECT_EQ(std::string(error.what()).rfind("lqr: ", 0), 0u) << error.what();
    }
}

TEST(SdreRun, CancellingThroughProgressThrowsCancelled)
{
    const Study study = loadStudy("attitude3.json");
    Progress* handle = nullptr;
    int reports = 0;
    Progress progress([&](double fraction, const std::string&) {
        ++reports;
        if (fraction > 0.2)
            handle->cancel();
    });
    handle = &progress;
    EXPECT_THROW(runStudy(study, progress), Cancelled);
    EXPECT_GT(reports, 1);
    EXPECT_LT(progress.fraction(), 0.5);
}

TEST(SdreRun, ProgressIsSplitOverTheControllers)
{
    const Study study = loadStudy("article.json");
    std::vector<double> fractions;
    Progress progress([&](double fraction, const std::string&) { fractions.push_back(fraction); });
    runStudy(study, progress);
    ASSERT_GT(fractions.size(), 3u);
    EXPECT_EQ(fractions.back(), 1.0);
    for (std::size_t i = 1; i < fractions.size(); ++i)
        EXPECT_GE(fractions[i], fractions[i - 1] - 1e-12);
}

TEST(SdreDomain, RegisteredAndRunnable)
{
    const Domain* sdreDomain = findDomain("sdre");
    ASSERT_TRUE(sdreDomain);
    EXPECT_EQ(sdreDomain->title, "SDRE — optimal and suboptimal control");
    const Command* run = findCommand(*sdreDomain, "run");
    ASSERT_TRUE(run);
    EXPECT_TRUE(run->inputIsStudy);
    CommandInput input;
    input.path = studyPath("article.json");
    input.study = loadStudyJson("article.json");
    input.study["controllers"] = Json::array({"sdre"});
    Progress progress;
    const RunOutput output = run->run(input, progress);
    EXPECT_NEAR(output.result["controllers"]["sdre"]["J_final"].get<double>(), valueFunction(1.0), 1e-5);

    input.study["plant"]["A"] = Json::parse(R"([["x1 +* 2"]])");
    try
    {
        run->run(input, progress);
        FAIL() << "bad expression accepted";
    }
    catch (const InputError& error)
    {
        EXPECT_TRUE(contains(error.what(), "article.json: plant.A[0][0]: ")) << error.what();
    }
}
