// Errors about user input. Every message names where the problem is (file, field, line)
// and what is wrong, so the GUI and the CLI can show it as it is.
#pragma once

#include "common/text.h"

#include <stdexcept>
#include <string>

namespace verstak {

/// Bad input: the message is "<where>: <what>", e.g. "plant.Q[1][0]: expected a number".
/// Quoted values in it are cut to ~80 characters (clipQuotedValues), so that an error
/// about a 1 MB value is still one short line.
class InputError : public std::runtime_error
{
public:
    InputError(const std::string& where, const std::string& what)
        : std::runtime_error(clipQuotedValues(where.empty() ? what : where + ": " + what)),
          where_(clipQuotedValues(where)), what_(clipQuotedValues(what))
    {
    }
    const std::string& where() const { return where_; }
    const std::string& problem() const { return what_; }

private:
    std::string where_;
    std::string what_;
};

/// A numerical method failed for a reason the user can act on (no stabilising CARE
/// solution, integrator step size underflow, ...).
class NumericError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

} // namespace verstak
