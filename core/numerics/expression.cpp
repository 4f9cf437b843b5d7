#include "numerics/expression.h"

#include "common/error.h"

#include <muParser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace verstak {

namespace {

/// The parser and the storage its variables are bound to. muparser keeps raw pointers to
/// the storage, so this is never copied or moved: a copy of an Expression compiles anew.
struct CompiledExpression
{
    mu::Parser parser;
    std::vector<double> storage;
};

} // namespace

struct Expression::Impl
{
    CompiledExpression compiled;
};

namespace {

std::string quoted(const std::string& text)
{
    return "'" + text + "'";
}

/// "field: " as the start of a NumericError message (InputError adds it by itself).
std::string where(const std::string& field)
{
    return field.empty() ? std::string() : field + ": ";
}

std::string joined(const std::vector<std::string>& names)
{
    std::string list;
    for (const auto& name : names)
        list += (list.empty() ? "" : ", ") + name;
    return list.empty() ? "none" : list;
}

bool isIdentifier(const std::string& token)
{
    return !token.empty() && (std::isalpha(static_cast<unsigned char>(token[0])) || token[0] == '_') &&
           std::all_of(token.begin(), token.end(),
                       [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

/// muparser's text without its own "at position N" (we append position and expression).
std::string muparserReason(const mu::ParserError& error)
{
    std::string reason = error.GetMsg();
    for (const std::string marker : {" at expression position ", " at position "}) {
        const std::size_t at = reason.rfind(marker);
        if (at == std::string::npos)
            continue;
        const std::size_t digits = reason.find_first_not_of("-0123456789", at + marker.size());
        if (digits == std::string::npos || reason.find_first_not_of(". ", digits) == std::string::npos) {
            reason.erase(at);
            break;
        }
    }
    while (!reason.empty() && (reason.back() == '.' || reason.back() == ' '))
        reason.pop_back();
    return reason;
}

std::string positionSuffix(int position, const std::string& text)
{
    return (position >= 0 ? " at position " + std::to_string(position) : std::string()) + " in " + quoted(text);
}

/// Translate a compile error into the user's terms. Unknown names are the commonest slip,
/// so they get their own message listing what is allowed.
[[noreturn]] void failCompile(const mu::ParserError& error, mu::Parser& parser, const std::string& text,
                              const std::vector<std::string>& variables, const std::string& field)
{
    const std::string token = error.GetToken();
    const int position = error.GetPos();
    if (error.GetCode() == mu::ecUNASSIGNABLE_TOKEN && isIdentifier(token)) {
        // An identifier followed by "(" is a function call.
        std::size_t after = static_cast<std::size_t>(std::max(position, 0)) + token.size();
        while (after < text.size() && std::isspace(static_cast<unsigned char>(text[after])))
            ++after;
        if (after < text.size() && text[after] == '(')
            throw InputError(field, "unknown function " + quoted(token) + positionSuffix(position, text));
        // GetUsedVar also lists names that are not defined: report all of them at once.
        std::vector<std::string> unknown;
        try {
            for (const auto& entry : parser.GetUsedVar())
                if (std::find(variables.begin(), variables.end(), entry.first) == variables.end())
                    unknown.push_back(entry.first);
        } catch (const mu::ParserError&) {
        }
        if (unknown.empty())
            unknown.push_back(token);
        std::string names;
        for (const auto& name : unknown)
            names += (names.empty() ? "" : ", ") + quoted(name);
        throw InputError(field, std::string(unknown.size() == 1 ? "unknown variable " : "unknown variables ") + names +
                                    " (allowed: " + joined(variables) + ")" + positionSuffix(position, text));
    }
    throw InputError(field, muparserReason(error) + positionSuffix(position, text));
}

void compile(CompiledExpression& impl, const std::string& text, const std::vector<std::string>& variables,
             const std::string& field)
{
    if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
        throw InputError(field, "the expression is empty");
    impl.storage.assign(variables.size(), 0.0);
    // muparser's built-in _pi and _e carry only 12 digits (3.141592653589): redefine them.
    impl.parser.DefineConst("_pi", std::numbers::pi);
    impl.parser.DefineConst("_e", std::numbers::e);
    for (std::size_t i = 0; i < variables.size(); ++i) {
        if (std::count(variables.begin(), variables.end(), variables[i]) > 1)
            throw InputError(field, "variable " + quoted(variables[i]) + " is defined twice");
        try {
            impl.parser.DefineVar(variables[i], &impl.storage[i]);
        } catch (const mu::ParserError& error) {
            throw InputError(field, "invalid variable name " + quoted(variables[i]) + ": " + muparserReason(error));
        }
    }
    try {
        impl.parser.SetExpr(text);
        // muparser parses lazily, on the first Eval: force it now so that errors surface at
        // construction, where the field is known, instead of in the middle of a run.
        impl.parser.Eval();
    } catch (const mu::ParserError& error) {
        failCompile(error, impl.parser, text, variables, field);
    }
}

} // namespace

Expression::Expression(const std::string& text, const std::vector<std::string>& variables, const std::string& field)
    : text_(text), variables_(variables), field_(field), impl_(std::make_unique<Impl>())
{
    compile(impl_->compiled, text_, variables_, field_);
}

Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

Expression::Expression(const Expression& other)
    : text_(other.text_), variables_(other.variables_), field_(other.field_),
      impl_(std::make_unique<Impl>())
{
    compile(impl_->compiled, text_, variables_, field_);  // binds to this object's own storage
}

Expression& Expression::operator=(const Expression& other)
{
    if (this != &other) {
        Expression copy(other);  // compile first: *this is unchanged if that throws
        *this = std::move(copy);
    }
    return *this;
}

double Expression::evaluate(const double* values) const
{
    if (!impl_)
        throw NumericError(where(field_) + "evaluating a moved-from expression");
    std::copy(values, values + impl_->compiled.storage.size(), impl_->compiled.storage.begin());
    double value = 0.0;
    try {
        value = impl_->compiled.parser.Eval();
    } catch (const mu::ParserError& error) {
        throw NumericError(where(field_) + "expression " + quoted(text_) + " failed: " + error.GetMsg());
    }
    if (!std::isfinite(value)) {
        std::string point;
        for (std::size_t i = 0; i < impl_->compiled.storage.size(); ++i) {
            char buffer[48];
            std::snprintf(buffer, sizeof buffer, "%.10g", values[i]);
            point += (i == 0 ? "" : ", ") + std::string(buffer);
        }
        throw NumericError(where(field_) + "expression " + quoted(text_) + " is not finite at x = (" + point + ")");
    }
    return value;
}

} // namespace verstak
