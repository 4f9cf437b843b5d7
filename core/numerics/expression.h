// User expressions (muparser) over named variables, e.g. "x1^2 + sin(x2)".
// Compilation errors name the study field and say what muparser objected to.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace verstak {

class Expression
{
public:
    /// `variables` are the names the expression may use; their values are passed to
    /// evaluate() in the same order. Throws InputError(field, reason) for a bad expression
    /// or a use of an unknown variable.
    Expression(const std::string& text, const std::vector<std::string>& variables, const std::string& field);
    ~Expression();
    Expression(Expression&&) noexcept;
    Expression& operator=(Expression&&) noexcept;
    Expression(const Expression& other);
    Expression& operator=(const Expression& other);

    /// Evaluate at the given variable values (size = number of variables). Throws
    /// NumericError naming the field if the value is not finite.
    double evaluate(const double* values) const;
    const std::string& text() const { return text_; }
    const std::string& field() const { return field_; }

private:
    struct Impl;
    std::string text_;
    std::vector<std::string> variables_;
    std::string field_;
    std::unique_ptr<Impl> impl_;
};

} // namespace verstak
