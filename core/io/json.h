// Study JSON access with errors that name the field.
//
//   JsonField study = JsonField::root(doc, "article.json");
//   double T = study["horizon_s"].number();          // "article.json: horizon_s: expected a number"
//   auto Q = study["Q"].matrix();                     // rows of equal length
//
// Loading reports the file and the line of a syntax error. Studies carry a header
// {"verstak": <version>, "domain": "<id>"}; checkStudyHeader() validates it.
#pragma once

#include "common/error.h"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace verstak {

using Json = nlohmann::json;

/// Current study file format version written by this program.
inline constexpr int kStudyFormatVersion = 1;

class JsonField
{
public:
    JsonField(const Json& value, std::string path, std::string source = {})
        : value_(&value), path_(std::move(path)), source_(std::move(source))
    {
    }
    static JsonField root(const Json& value, std::string source = {}) { return {value, "", std::move(source)}; }

    /// Required member; error "path.key: missing" if absent.
    JsonField operator[](const std::string& key) const;
    /// Array element; error if not an array or out of range.
    JsonField operator[](std::size_t index) const;
    std::optional<JsonField> optional(const std::string& key) const;
    bool has(const std::string& key) const;

    double number() const;                      ///< finite number
    double numberOr(const std::string& key, double fallback) const;
    int integer() const;
    int integerOr(const std::string& key, int fallback) const;
    /// A finite number in [lo, hi]; "ports: expected 1…64, found 30000" otherwise.
    double numberIn(double lo, double hi) const;
    double numberInOr(const std::string& key, double lo, double hi, double fallback) const;
    /// An integer in [lo, hi] (a number with an integral value, e.g. 1e3, counts).
    long long integerIn(long long lo, long long hi) const;
    long long integerInOr(const std::string& key, long long lo, long long hi, long long fallback) const;
    bool boolean() const;
    bool booleanOr(const std::string& key, bool fallback) const;
    std::string string() const;                 ///< valid UTF-8
    std::string stringOr(const std::string& key, const std::string& fallback) const;
    std::size_t size() const;                   ///< array length (error if not an array)
    std::vector<double> numbers() const;        ///< array of finite numbers
    std::vector<std::string> strings() const;   ///< array of strings
    /// A matrix given as an array of rows, or a single number for a 1×1 matrix.
    Eigen::MatrixXd matrix() const;
    /// A vector given as an array of numbers, or a single number for length 1.
    Eigen::VectorXd vector() const;

    const Json& json() const { return *value_; }
    const std::string& path() const { return path_; }
    [[noreturn]] void fail(const std::string& what) const;

private:
    std::string where() const;
    std::string childPath(const std::string& key) const;
    const Json* value_;
    std::string path_;
    std::string source_;
};

/// Reject members of `object` that are not in `known`, so that a typo ("horizon" for
/// "horizon_s") is an error naming the field instead of a silently used default.
void rejectUnknownFields(const JsonField& object, const std::set<std::string>& known);

/// Deepest nesting of arrays and objects a study may have (deeper text is refused, not
/// recursed into).
inline constexpr std::size_t kMaxJsonDepth = 200;

/// Read (readInputFile, at most kMaxStudyBytes) and parse a JSON file; InputError names
/// the file and the line/column of a syntax error.
Json loadJsonFile(const std::string& path);
/// Parse JSON text; `source` names it in errors: "<source>:<line>:<col>: <field>: ...",
/// also for numbers out of range (1e400) and nesting deeper than kMaxJsonDepth.
Json parseJson(const std::string& text, const std::string& source);

/// JSON text that may also be meant as a plain string (a --set value): the value, or
/// nullopt if the text is not JSON syntax. Numbers out of range and nesting deeper than
/// kMaxJsonDepth still throw InputError naming `source`.
std::optional<Json> parseJsonValue(const std::string& text, const std::string& source);

/// Text for a message about `value`: its JSON, cut to ~80 characters.
std::string describeForMessage(const Json& value);

/// Validate {"verstak": version, "domain": id}: version in 1..kStudyFormatVersion,
/// domain equal to expectedDomain (if non-empty). Returns the domain.
std::string checkStudyHeader(const Json& study, const std::string& source, const std::string& expectedDomain = {});

/// Apply a command-line override "key.path[2].name=value" to a study. The value is read
/// as JSON if it parses (numbers, arrays, true/false), otherwise as a string. The key
/// must already exist unless its parent object exists.
void applyOverride(Json& study, const std::string& assignment);

/// Eigen ↔ JSON helpers for results.
Json toJson(const Eigen::MatrixXd& m);
Json toJson(const Eigen::VectorXd& v);

} // namespace verstak
