// muparser-backed expressions: values against the C++ formula, error messages, copies.
#include "common/error.h"
#include "numerics/expression.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

using verstak::Expression;
using verstak::InputError;
using verstak::NumericError;

namespace {

const std::vector<std::string> kStateNames = {"x1", "x2"};

InputError compileError(const std::string& text, const std::vector<std::string>& variables = kStateNames)
{
    try {
        Expression expression(text, variables, "plant.f[0]");
    } catch (const InputError& error) {
        return error;
    }
    ADD_FAILURE() << "'" << text << "' compiled";
    return InputError("", "");
}

} // namespace

TEST(Expression, ValuesMatchTheSameFormulaInCpp)
{
    const Expression f("x1^2 + sin(x2)", kStateNames, "plant.f[0]");
    for (const auto& [x1, x2] : std::vector<std::pair<double, double>>{{3.0, 0.5}, {-1.25, 2.0}, {0.0, -7.0}}) {
        const double values[] = {x1, x2};
        EXPECT_DOUBLE_EQ(f.evaluate(values), x1 * x1 + std::sin(x2));
    }
    const double at[] = {2.0, -0.5};
    EXPECT_DOUBLE_EQ(Expression("sqrt(x1) * exp(x2) - abs(x2)", kStateNames, "f").evaluate(at),
                     std::sqrt(2.0) * std::exp(-0.5) - 0.5);
    EXPECT_DOUBLE_EQ(Expression("x1 > 0 ? x2 : -x2", kStateNames, "f").evaluate(at), -0.5);
    // Full-precision constants (muparser's own _pi has 12 digits only).
    EXPECT_DOUBLE_EQ(Expression("_pi * x1", kStateNames, "f").evaluate(at), std::numbers::pi * 2.0);
    EXPECT_DOUBLE_EQ(Expression("_e^x2", kStateNames, "f").evaluate(at), std::exp(-0.5));
    // The article's optimal S(x) = x + sqrt(x² + 3) at x = 1 is 3.
    const double one[] = {1.0};
    EXPECT_DOUBLE_EQ(Expression("x + sqrt(x^2 + 3)", {"x"}, "S").evaluate(one), 3.0);
    EXPECT_DOUBLE_EQ(Expression("2^10", {}, "constant").evaluate(nullptr), 1024.0);
    EXPECT_EQ(f.text(), "x1^2 + sin(x2)");
    EXPECT_EQ(f.field(), "plant.f[0]");
}

TEST(Expression, SyntaxErrorNamesFieldPositionAndText)
{
    const InputError error = compileError("x1 + * 2");
    EXPECT_EQ(error.where(), "plant.f[0]");
    EXPECT_EQ(std::string(error.what()).rfind("plant.f[0]: ", 0), 0u) << error.what();
    EXPECT_NE(error.problem().find("Unexpected operator \"*\""), std::string::npos) << error.problem();
    EXPECT_NE(error.problem().find("at position 5 in 'x1 + * 2'"), std::string::npos) << error.problem();
    // muparser's own "at position" is not repeated.
    EXPECT_EQ(error.problem().find("position"), error.problem().rfind("position")) << error.problem();

    EXPECT_NE(compileError("sin(x1").problem().find("Missing parenthesis at position 7 in 'sin(x1'"), std::string::npos);
    EXPECT_NE(compileError("x1 +").problem().find("Unexpected end of expression"), std::string::npos);
    EXPECT_NE(compileError("   ").problem().find("empty"), std::string::npos);
}

TEST(Expression, UnknownNamesListWhatIsAllowed)
{
    const InputError one = compileError("x1 + y");
    EXPECT_EQ(one.where(), "plant.f[0]");
    EXPECT_NE(one.problem().find("unknown variable 'y' (allowed: x1, x2) at position 5 in 'x1 + y'"), std::string::npos)
        << one.problem();
    const InputError several = compileError("z*y + x1");
    EXPECT_NE(several.problem().find("unknown variables 'y', 'z' (allowed: x1, x2)"), std::string::npos)
        << several.problem();
    const InputError function = compileError("foo(x1)");
    EXPECT_NE(function.problem().find("unknown function 'foo'"), std::string::npos) << function.problem();
    // x3 is not a state of a 2-state plant.
    EXPECT_NE(compileError("x3").problem().find("unknown variable 'x3'"), std::string::npos);
    EXPECT_NE(compileError("x", {}).problem().find("(allowed: none)"), std::string::npos);
}

TEST(Expression, NonFiniteValueNamesFieldAndPoint)
{
    // Construction evaluates at zeros only to compile: 1/x1 = inf there must not fail.
    const Expression f("1/x1", kStateNames, "plant.A[0][1]");
    const double zero[] = {0.0, 2.0};
    try {
        f.evaluate(zero);
        ADD_FAILURE() << "expected NumericError";
    } catch (const NumericError& error) {
        EXPECT_STREQ(error.what(), "plant.A[0][1]: expression '1/x1' is not finite at x = (0, 2)");
    }
    const double one[] = {4.0, 2.0};
    EXPECT_DOUBLE_EQ(f.evaluate(one), 0.25);
    const double negative[] = {-1.0, 0.0};
    EXPECT_THROW(Expression("sqrt(x1)", kStateNames, "f").evaluate(negative), NumericError);
}

TEST(Expression, CopiesAreIndependent)
{
    auto original = std::make_unique<Expression>("x1 * x2", kStateNames, "f");
    Expression copy(*original);
    const double a[] = {2.0, 3.0};
    const double b[] = {4.0, 5.0};
    // Interleaved: each evaluation must see its own values, not the other object's storage.
    EXPECT_DOUBLE_EQ(original->evaluate(a), 6.0);
    EXPECT_DOUBLE_EQ(copy.evaluate(b), 20.0);
    EXPECT_DOUBLE_EQ(original->evaluate(a), 6.0);
    original.reset();  // the copy must not point into the destroyed original
    EXPECT_DOUBLE_EQ(copy.evaluate(a), 6.0);

    Expression assigned("x1 + x2", kStateNames, "g");
    EXPECT_DOUBLE_EQ(assigned.evaluate(a), 5.0);
    assigned = copy;
    EXPECT_DOUBLE_EQ(assigned.evaluate(b), 20.0);
    EXPECT_EQ(assigned.field(), "f");
    const Expression& alias = assigned;
    assigned = alias;  // self-assignment keeps it working
    EXPECT_DOUBLE_EQ(assigned.evaluate(a), 6.0);

    Expression moved(std::move(copy));
    EXPECT_DOUBLE_EQ(moved.evaluate(b), 20.0);
    std::vector<Expression> many;
    for (int k = 0; k < 20; ++k)  // reallocation moves the elements around
        many.emplace_back("x1 + " + std::to_string(k), kStateNames, "f[" + std::to_string(k) + "]");
    for (int k = 0; k < 20; ++k)
        EXPECT_DOUBLE_EQ(many[static_cast<std::size_t>(k)].evaluate(a), 2.0 + k);
}
