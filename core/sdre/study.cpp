#include "sdre/study.h"

#include "common/error.h"
#include "common/output.h"
#include "sdre/model.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

namespace verstak::sdre {

std::string controllerId(ControllerKind kind)
{
    switch (kind)
    {
    case ControllerKind::Sdre:
        return "sdre";
    case ControllerKind::Suboptimal:
        return "suboptimal";
    case ControllerKind::Lqr:
        return "lqr";
    }
    return "?";
}

std::string controllerLabel(ControllerKind kind)
{
    switch (kind)
    {
    case ControllerKind::Sdre:
        return "SDRE";
    case ControllerKind::Suboptimal:
        return "suboptimal S0 + s(t)";
    case ControllerKind::Lqr:
        return "LQR at x = 0";
    }
    return "?";
}

const std::vector<ControllerKind>& allControllers()
{
    static const std::vector<ControllerKind> all = {ControllerKind::Sdre, ControllerKind::Suboptimal,
                                                    ControllerKind::Lqr};
    return all;
}

std::string coefficientText(const Coefficient& coefficient)
{
    if (const auto* text = std::get_if<std::string>(&coefficient))
        return *text;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", std::get<double>(coefficient));
    return buffer;
}

std::vector<std::string> expressionVariables(int states)
{
    std::vector<std::string> names;
    for (int i = 1; i <= states; ++i)
    {
        std::string name = "x"; // not "x" + to_string(i): GCC 12 warns falsely (-Wrestrict)
        name += std::to_string(i);
        names.push_back(std::move(name));
    }
    names.push_back("t");
    return names;
}

namespace {

constexpr int kMaxDimension = 50;

std::string dimensions(Eigen::Index rows, Eigen::Index columns)
{
    return std::to_string(rows) + "×" + std::to_string(columns);
}

Coefficient parseCoefficient(const JsonField& field)
{
    if (field.json().is_number())
        return field.number();
    if (field.json().is_string())
    {
        const std::string text = field.string();
        if (text.find_first_not_of(" \t\r\n") == std::string::npos)
            field.fail("empty expression");
        return text;
    }
    field.fail(std::string("expected an expression (string) or a number, found ") + field.json().type_name());
}

std::vector<std::vector<Coefficient>> parseCoefficientMatrix(const JsonField& field, int rows, int columns)
{
    const Json& json = field.json();
    if ((json.is_number() || json.is_string()) && rows == 1 && columns == 1)
        return {{parseCoefficient(field)}}; // a 1×1 matrix may be written as its entry
    if (!json.is_array() || json.empty())
        field.fail("expected a " + dimensions(rows, columns) + " matrix (array of rows)");
    std::vector<std::vector<Coefficient>> matrix;
    std::size_t width = 0;
    for (std::size_t i = 0; i < json.size(); ++i)
    {
        const JsonField row = field[i];
        if (!row.json().is_array())
            row.fail("expected a row (array of expressions or numbers); write a matrix as [[a, b], [c, d]]");
        if (i == 0)
            width = row.size();
        else if (row.size() != width)
            row.fail("row has " + std::to_string(row.size()) + " entries, row 0 has " + std::to_string(width));
        std::vector<Coefficient> entries;
        for (std::size_t k = 0; k < row.size(); ++k)
            entries.push_back(parseCoefficient(row[k]));
        matrix.push_back(std::move(entries));
    }
    if (matrix.size() != static_cast<std::size_t>(rows) || width != static_cast<std::size_t>(columns))
        field.fail("expected " + dimensions(rows, columns) + ", found " +
                   dimensions(static_cast<Eigen::Index>(matrix.size()), static_cast<Eigen::Index>(width)));
    return matrix;
}

Eigen::MatrixXd parseWeight(const JsonField& field, int size, bool strictlyPositive)
{
    const Eigen::MatrixXd M = field.matrix();
    if (M.rows() != size || M.cols() != size)
        field.fail("expected " + dimensions(size, size) + ", found " + dimensions(M.rows(), M.cols()));
    const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
    const std::string requirement =
        strictlyPositive ? "not symmetric positive definite" : "not symmetric positive semi-definite";
    if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
        field.fail(requirement + " (it is not symmetric)");
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues()(0);
    if (strictlyPositive ? smallest <= 1e-12 * scale : smallest < -1e-12 * scale)
        field.fail(requirement + " (smallest eigenvalue " + formatNumber(smallest) + ")");
    return 0.5 * (M + M.transpose());
}

/// Largest |x0|, γ (the plants are scaled to order 1; 10⁶ only overflows) and horizon.
constexpr double kMaxMagnitude = 1e6;
constexpr double kMaxHorizon_s = 1e6;

int parseDimension(const JsonField& field)
{
    const int value = field.integer();
    if (value < 1 || value > kMaxDimension)
        field.fail("must be between 1 and " + std::to_string(kMaxDimension) + ", found " + std::to_string(value));
    return value;
}

/// Deterministic points around x0 for the SDC consistency check: x0 itself, ½x0, −x0 and
/// a few fixed directions of size ~¼ max(|x0|, 1) around x0 and around the origin.
std::vector<Eigen::VectorXd> checkPoints(const Eigen::VectorXd& x0)
{
    const Eigen::Index n = x0.size();
    const double radius = 0.25 * std::max(1.0, x0.cwiseAbs().maxCoeff());
    std::vector<Eigen::VectorXd> points = {x0, 0.5 * x0, -x0};
    for (int k = 1; k <= 3; ++k)
    {
        Eigen::VectorXd direction(n);
        for (Eigen::Index i = 0; i < n; ++i)
            direction(i) = std::sin(1.7 * k * static_cast<double>(i + 1) + 0.3 * k);
        points.push_back(x0 + radius * direction);
        points.push_back(0.5 * radius * direction);
    }
    return points;
}

/// f(0) = 0 (assumption 2), A(x)·x = f(x) (6) and B(x0) ≠ 0 (assumption 2).
void checkSdcForm(const Plant& plant, const Eigen::VectorXd& x0, const JsonField& plantField)
{
    const int n = plant.states();
    const Eigen::VectorXd origin = Eigen::VectorXd::Zero(n);
    const std::string hint = "; guard removable singularities with a conditional, e.g. (x1 == 0 ? 1 : sin(x1)/x1)";
    if (const std::string entry = plant.firstNonFiniteEntry(0.0, origin); !entry.empty())
        throw InputError(entry, "not finite at x = 0, t = 0" + hint);
    if (const std::string entry = plant.firstNonFiniteEntry(0.0, x0); !entry.empty())
        throw InputError(entry, "not finite at x0, t = 0" + hint);

    const Eigen::VectorXd f0 = plant.f(0.0, origin);
    for (int i = 0; i < n; ++i)
        if (std::abs(f0(i)) > 1e-12)
        {
            const JsonField fField = plantField["f"];
            (fField.json().is_array() ? fField[static_cast<std::size_t>(i)] : fField).fail(
                "f(0) must be 0 for the SDC form f(x) = A(x) x, found " + formatNumber(f0(i)));
        }

    const auto points = checkPoints(x0);
    for (std::size_t p = 0; p < points.size(); ++p)
    {
        const Eigen::VectorXd& x = points[p];
        // Away from x0 the expressions may be outside their domain (log, sqrt); skip those.
        if (p > 0 && !plant.firstNonFiniteEntry(0.0, x).empty())
            continue;
        const Eigen::VectorXd f = plant.f(0.0, x);
        const Eigen::MatrixXd A = plant.A(0.0, x);
        const Eigen::VectorXd Ax = A * x;
        const Eigen::VectorXd scale = f.cwiseAbs() + A.cwiseAbs() * x.cwiseAbs();
        for (int i = 0; i < n; ++i)
            if (std::abs(Ax(i) - f(i)) > 1e-8 * scale(i) + 1e-12)
                plantField["A"].fail("the SDC form must satisfy A(x)·x = f(x), but at " + describeState(x) +
                                     " row " + std::to_string(i) + " of A(x)·x is " + formatNumber(Ax(i), 10) +
                                     " and f" + std::to_string(i + 1) + "(x) = " + formatNumber(f(i), 10));
    }

    if (plant.B(0.0, x0).cwiseAbs().maxCoeff() == 0.0)
        plantField["B"].fail("B(x0) = 0: the plant cannot be controlled from x0 (the method needs B(x) ≠ 0)");
}

ControllerKind parseController(const JsonField& field)
{
    const std::string id = field.string();
    for (ControllerKind kind : allControllers())
        if (controllerId(kind) == id)
            return kind;
    field.fail("unknown controller '" + id + "' (sdre, suboptimal, lqr)");
}

} // namespace

Study parseStudy(const Json& json, const std::string& source)
{
    checkStudyHeader(json, source, "sdre");
    const JsonField root = JsonField::root(json, source);
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "plant", "Q", "R", "x0", "horizon_s",
                               "samples", "controllers", "suboptimal", "integrator"});

    Study study;
    const std::string stem = source.empty() ? "untitled" : toValidUtf8(std::filesystem::path(source).stem().string());
    study.name = root.stringOr("name", stem);
    study.description = root.stringOr("description", "");

    const JsonField plantField = root["plant"];
    rejectUnknownFields(plantField, {"states", "inputs", "f", "A", "B"});
    PlantSpec& plant = study.plant;
    plant.states = parseDimension(plantField["states"]);
    plant.inputs = parseDimension(plantField["inputs"]);
    const int n = plant.states;
    const int r = plant.inputs;

    const JsonField fField = plantField["f"];
    if (fField.json().is_array())
    {
        if (fField.size() != static_cast<std::size_t>(n))
            fField.fail("expected " + std::to_string(n) + " expressions, found " + std::to_string(fField.size()));
        for (std::size_t i = 0; i < fField.size(); ++i)
            plant.f.push_back(parseCoefficient(fField[i]));
    }
    else if (n == 1)
        plant.f.push_back(parseCoefficient(fField));
    else
        fField.fail("expected " + std::to_string(n) + " expressions");
    plant.A = parseCoefficientMatrix(plantField["A"], n, n);
    plant.B = parseCoefficientMatrix(plantField["B"], n, r);

    study.Q = parseWeight(root["Q"], n, false);
    study.R = parseWeight(root["R"], r, true);

    const JsonField x0Field = root["x0"];
    study.x0 = x0Field.vector();
    if (study.x0.size() != n)
        x0Field.fail("expected " + std::to_string(n) + " entries, found " + std::to_string(study.x0.size()));
    if (x0Field.json().is_array()) // far beyond any plant's scale: the integration would only overflow
        for (Eigen::Index i = 0; i < n; ++i)
            x0Field[static_cast<std::size_t>(i)].numberIn(-kMaxMagnitude, kMaxMagnitude);
    else
        x0Field.numberIn(-kMaxMagnitude, kMaxMagnitude);

    study.horizon = root["horizon_s"].numberIn(0.0, kMaxHorizon_s);
    if (study.horizon <= 0.0)
        root["horizon_s"].fail("must be > 0, found " + formatNumber(study.horizon));
    study.samples = root.integerOr("samples", 501);
    if (study.samples < 2 || study.samples > 1000000)
        root["samples"].fail("must be between 2 and 1000000, found " + std::to_string(study.samples));

    if (const auto controllers = root.optional("controllers"))
    {
        if (controllers->size() == 0)
            controllers->fail("list at least one controller (sdre, suboptimal, lqr)");
        for (std::size_t i = 0; i < controllers->size(); ++i)
        {
            const ControllerKind kind = parseController((*controllers)[i]);
            if (std::find(study.controllers.begin(), study.controllers.end(), kind) != study.controllers.end())
                (*controllers)[i].fail("'" + controllerId(kind) + "' is listed twice");
            study.controllers.push_back(kind);
        }
    }
    else
        study.controllers = allControllers();

    if (const auto suboptimal = root.optional("suboptimal"))
    {
        rejectUnknownFields(*suboptimal, {"gamma"});
        study.gamma = suboptimal->numberOr("gamma", 1.0);
        if (study.gamma <= 0.0)
            (*suboptimal)["gamma"].fail("must be > 0, found " + formatNumber(study.gamma));
        suboptimal->numberInOr("gamma", 0.0, kMaxMagnitude, 1.0);
    }

    if (const auto integrator = root.optional("integrator"))
    {
        rejectUnknownFields(*integrator, {"method", "rtol", "atol"});
        const std::string method = integrator->stringOr("method", "bdf");
        if (method == "bdf")
            study.integrator.method = OdeOptions::Method::Bdf;
        else if (method == "adams")
            study.integrator.method = OdeOptions::Method::Adams;
        else
            (*integrator)["method"].fail("unknown method '" + method + "' (bdf, adams)");
        study.integrator.relativeTolerance = integrator->numberOr("rtol", study.integrator.relativeTolerance);
        study.integrator.absoluteTolerance = integrator->numberInOr("atol", 0.0, 1.0, study.integrator.absoluteTolerance);
        if (study.integrator.relativeTolerance < 1e-15) // below the double precision: CVODE only fails
            (*integrator)["rtol"].fail("must be at least 1e-15, found " + formatNumber(study.integrator.relativeTolerance));
        if (study.integrator.relativeTolerance <= 0.0 || study.integrator.relativeTolerance >= 1.0)
            (*integrator)["rtol"].fail("must be in (0, 1)");
        if (study.integrator.absoluteTolerance <= 0.0)
            (*integrator)["atol"].fail("must be > 0");
    }

    // Compiling the plant reports muparser's objection per entry ("plant.A[1][0]: …").
    const Plant compiled(plant, source);
    checkSdcForm(compiled, study.x0, plantField);
    return study;
}

namespace {

Json coefficientJson(const Coefficient& coefficient)
{
    if (const auto* text = std::get_if<std::string>(&coefficient))
        return *text;
    return std::get<double>(coefficient);
}

Json coefficientMatrixJson(const std::vector<std::vector<Coefficient>>& matrix)
{
    Json rows = Json::array();
    for (const auto& row : matrix)
    {
        Json entries = Json::array();
        for (const auto& coefficient : row)
            entries.push_back(coefficientJson(coefficient));
        rows.push_back(std::move(entries));
    }
    return rows;
}

} // namespace

Json toJson(const Study& study)
{
    Json f = Json::array();
    for (const auto& coefficient : study.plant.f)
        f.push_back(coefficientJson(coefficient));
    Json controllers = Json::array();
    for (ControllerKind kind : study.controllers)
        controllers.push_back(controllerId(kind));
    return Json{
        {"verstak", kStudyFormatVersion},
        {"domain", "sdre"},
        {"name", study.name},
        {"description", study.description},
        {"plant",
         {{"states", study.plant.states},
          {"inputs", study.plant.inputs},
          {"f", f},
          {"A", coefficientMatrixJson(study.plant.A)},
          {"B", coefficientMatrixJson(study.plant.B)}}},
        {"Q", verstak::toJson(study.Q)},
        {"R", verstak::toJson(study.R)},
        {"x0", verstak::toJson(study.x0)},
        {"horizon_s", study.horizon},
        {"samples", study.samples},
        {"controllers", controllers},
        {"suboptimal", {{"gamma", study.gamma}}},
        {"integrator",
         {{"method", study.integrator.method == OdeOptions::Method::Adams ? "adams" : "bdf"},
          {"rtol", study.integrator.relativeTolerance},
          {"atol", study.integrator.absoluteTolerance}}},
    };
}

} // namespace verstak::sdre
