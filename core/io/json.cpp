#include "io/json.h"

#include "common/output.h"
#include "common/text.h"
#include "io/files.h"

#include <cmath>
#include <limits>

namespace verstak {

namespace {

const char* typeName(const Json& j)
{
    return j.type_name();
}

} // namespace

std::string JsonField::where() const
{
    if (source_.empty())
        return path_;
    return path_.empty() ? source_ : source_ + ": " + path_;
}

void JsonField::fail(const std::string& what) const
{
    throw InputError(where(), what);
}

std::string JsonField::childPath(const std::string& key) const
{
    return path_.empty() ? key : path_ + "." + key;
}

JsonField JsonField::operator[](const std::string& key) const
{
    if (!value_->is_object())
        fail(std::string("expected an object, found ") + typeName(*value_));
    auto it = value_->find(key);
    if (it == value_->end())
        JsonField(*value_, childPath(key), source_).fail("missing");
    return JsonField(*it, childPath(key), source_);
}

JsonField JsonField::operator[](std::size_t index) const
{
    if (!value_->is_array())
        fail(std::string("expected an array, found ") + typeName(*value_));
    const std::string p = path_ + "[" + std::to_string(index) + "]";
    if (index >= value_->size())
        JsonField(*value_, p, source_).fail("missing (the array has " + std::to_string(value_->size()) + " elements)");
    return JsonField((*value_)[index], p, source_);
}

bool JsonField::has(const std::string& key) const
{
    return value_->is_object() && value_->contains(key);
}

std::optional<JsonField> JsonField::optional(const std::string& key) const
{
    if (!has(key) || (*value_)[key].is_null())
        return std::nullopt;
    return (*this)[key];
}

double JsonField::number() const
{
    if (!value_->is_number())
        fail(std::string("expected a number, found ") + typeName(*value_));
    const double v = value_->get<double>();
    if (!std::isfinite(v))
        fail("expected a finite number");
    return v;
}

double JsonField::numberOr(const std::string& key, double fallback) const
{
    auto f = optional(key);
    return f ? f->number() : fallback;
}

int JsonField::integer() const
{
    return static_cast<int>(integerIn(-2000000000LL, 2000000000LL));
}

long long JsonField::integerIn(long long lo, long long hi) const
{
    const std::string range = formatNumber(static_cast<double>(lo), 19) + "…" + formatNumber(static_cast<double>(hi), 19);
    if (value_->is_number_unsigned())
    {
        // 2^64 − 1 is an unsigned JSON number: compare it as one, never as −1.
        const auto v = value_->get<std::uint64_t>();
        if (hi < 0 || v > static_cast<std::uint64_t>(hi) || (lo > 0 && v < static_cast<std::uint64_t>(lo)))
            fail("expected " + range + ", found " + std::to_string(v));
        return static_cast<long long>(v);
    }
    if (value_->is_number_integer())
    {
        const auto v = value_->get<std::int64_t>();
        if (v < lo || v > hi)
            fail("expected " + range + ", found " + std::to_string(v));
        return v;
    }
    if (value_->is_number_float())
    {
        const double v = value_->get<double>();
        if (!std::isfinite(v) || v != std::floor(v))
            fail("expected an integer in " + range + ", found " + formatNumber(v, 17));
        if (v < static_cast<double>(lo) || v > static_cast<double>(hi) || std::abs(v) >= 9.2e18)
            fail("expected " + range + ", found " + formatNumber(v, 17));
        return static_cast<long long>(v);
    }
    fail(std::string("expected an integer, found ") + typeName(*value_));
}

long long JsonField::integerInOr(const std::string& key, long long lo, long long hi, long long fallback) const
{
    auto f = optional(key);
    return f ? f->integerIn(lo, hi) : fallback;
}

double JsonField::numberIn(double lo, double hi) const
{
    const double v = number();
    if (!(v >= lo && v <= hi))
        fail("expected " + formatNumber(lo) + "…" + formatNumber(hi) + ", found " + formatNumber(v, 17));
    return v;
}

double JsonField::numberInOr(const std::string& key, double lo, double hi, double fallback) const
{
    auto f = optional(key);
    return f ? f->numberIn(lo, hi) : fallback;
}

int JsonField::integerOr(const std::string& key, int fallback) const
{
    auto f = optional(key);
    return f ? f->integer() : fallback;
}

bool JsonField::boolean() const
{
    if (!value_->is_boolean())
        fail(std::string("expected true or false, found ") + typeName(*value_));
    return value_->get<bool>();
}

bool JsonField::booleanOr(const std::string& key, bool fallback) const
{
    auto f = optional(key);
    return f ? f->boolean() : fallback;
}

std::string JsonField::string() const
{
    if (!value_->is_string())
        fail(std::string("expected a string, found ") + typeName(*value_));
    const auto& text = value_->get_ref<const std::string&>();
    requireUtf8(text, where());
    return text;
}

std::string JsonField::stringOr(const std::string& key, const std::string& fallback) const
{
    auto f = optional(key);
    return f ? f->string() : fallback;
}

std::size_t JsonField::size() const
{
    if (!value_->is_array())
        fail(std::string("expected an array, found ") + typeName(*value_));
    return value_->size();
}

std::vector<double> JsonField::numbers() const
{
    std::vector<double> out(size());
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = (*this)[i].number();
    return out;
}

std::vector<std::string> JsonField::strings() const
{
    std::vector<std::string> out(size());
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = (*this)[i].string();
    return out;
}

Eigen::VectorXd JsonField::vector() const
{
    if (value_->is_number())
        return Eigen::VectorXd::Constant(1, number());
    const auto v = numbers();
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::MatrixXd JsonField::matrix() const
{
    if (value_->is_number())
        return Eigen::MatrixXd::Constant(1, 1, number());
    const std::size_t rows = size();
    if (rows == 0)
        fail("expected a matrix (array of rows), found an empty array");
    std::size_t cols = 0;
    Eigen::MatrixXd m;
    for (std::size_t i = 0; i < rows; ++i)
    {
        JsonField row = (*this)[i];
        if (row.json().is_number() && rows >= 1)
            row.fail("expected a row (array of numbers); write a matrix as [[a, b], [c, d]]");
        const auto r = row.numbers();
        if (i == 0)
        {
            cols = r.size();
            if (cols == 0)
                row.fail("empty row");
            m.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
        }
        else if (r.size() != cols)
            row.fail("row has " + std::to_string(r.size()) + " entries, row 0 has " + std::to_string(cols));
        for (std::size_t k = 0; k < cols; ++k)
            m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = r[k];
    }
    return m;
}

void rejectUnknownFields(const JsonField& object, const std::set<std::string>& known)
{
    if (!object.json().is_object())
        object.fail(std::string("expected an object, found ") + object.json().type_name());
    for (const auto& item : object.json().items())
        if (!known.contains(item.key()))
        {
            std::string list;
            for (const auto& name : known)
                list += (list.empty() ? "" : ", ") + name;
            object[item.key()].fail("unknown field (this object has: " + list + ")");
        }
}

std::string checkStudyHeader(const Json& study, const std::string& source, const std::string& expectedDomain)
{
    const JsonField root = JsonField::root(study, source);
    if (!study.is_object())
        root.fail("a study must be a JSON object");
    const int version = root["verstak"].integer();
    if (version < 1 || version > kStudyFormatVersion)
        root["verstak"].fail("unsupported study format version " + std::to_string(version) + " (this program reads 1.." +
                             std::to_string(kStudyFormatVersion) + ")");
    const std::string domain = root["domain"].string();
    if (!expectedDomain.empty() && domain != expectedDomain)
        root["domain"].fail("this is a '" + domain + "' study, expected '" + expectedDomain + "'");
    return domain;
}

void applyOverride(Json& study, const std::string& assignment)
{
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError("--set " + clipForMessage(assignment), "expected key=value");
    const std::string key = assignment.substr(0, eq);
    const std::string text = assignment.substr(eq + 1);
    requireUtf8(key, "--set: the key");
    requireUtf8(text, "--set " + clipForMessage(key));
    // JSON if it is JSON (numbers, arrays, true/false), else the text as a string; a
    // number out of range is an error, not the string "1e400".
    std::optional<Json> parsed = parseJsonValue(text, "--set " + clipForMessage(key));
    Json value = parsed ? std::move(*parsed) : Json(text);

    // Walk "a.b[2].c": objects by name, arrays by index.
    Json* node = &study;
    std::size_t i = 0;
    std::string walked;
    auto fail = [&](const std::string& what) { throw InputError("--set " + clipForMessage(key), what); };
    while (i < key.size())
    {
        if (key[i] == '.')
        {
            ++i;
            continue;
        }
        if (key[i] == '[')
        {
            const auto close = key.find(']', i);
            if (close == std::string::npos)
                fail("missing ']'");
            std::size_t index = 0;
            try
            {
                index = std::stoul(key.substr(i + 1, close - i - 1));
            }
            catch (...)
            {
                fail("bad index in '" + clipForMessage(key.substr(i, close - i + 1)) + "'");
            }
            if (!node->is_array() || index >= node->size())
                fail("'" + clipForMessage(walked) + "' has no element [" + std::to_string(index) + "]");
            node = &(*node)[index];
            walked += key.substr(i, close - i + 1);
            i = close + 1;
            continue;
        }
        const auto next = key.find_first_of(".[", i);
        const std::string name = key.substr(i, next == std::string::npos ? std::string::npos : next - i);
        if (!node->is_object())
            fail("'" + clipForMessage(walked) + "' is not an object");
        const bool last = next == std::string::npos;
        if (!node->contains(name) && !last)
            fail("the study has no field '" + clipForMessage(walked.empty() ? name : walked + "." + name) + "'");
        node = &(*node)[name];
        walked += (walked.empty() ? "" : ".") + name;
        i = last ? key.size() : next;
    }
    *node = value;
}

Json toJson(const Eigen::MatrixXd& m)
{
    Json rows = Json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i)
    {
        Json row = Json::array();
        for (Eigen::Index k = 0; k < m.cols(); ++k)
            row.push_back(m(i, k));
        rows.push_back(std::move(row));
    }
    return rows;
}

Json toJson(const Eigen::VectorXd& v)
{
    Json out = Json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i)
        out.push_back(v(i));
    return out;
}

} // namespace verstak
