// JSON text → Json with errors that say where: "<file>:<line>:<col>: <field>: <what>".
//
// nlohmann's DOM parser reports a number out of range (1e400, 10⁵ digits) as an
// out_of_range exception without a position, and echoes whole tokens in its messages.
// This SAX builder keeps the path of the value being read, so every failure — syntax,
// range, nesting depth — names the line, column and field, with the token cut short.
#include "io/json.h"

#include "common/text.h"
#include "io/files.h"

#include <utility>
#include <vector>

namespace verstak {

namespace {

struct Failure
{
    std::size_t byte = 0;  ///< offset of the problem in the text
    std::string field;     ///< path of the value being read ("" at the top level)
    std::string what;
    bool syntax = false;   ///< not JSON at all (as opposed to a number out of range, too deep)
};

class DomBuilder
{
public:
    explicit DomBuilder(Json& root) : root_(root) {}

    bool null() { return add(Json(nullptr)); }
    bool boolean(bool v) { return add(Json(v)); }
    bool number_integer(Json::number_integer_t v) { return add(Json(v)); }
    bool number_unsigned(Json::number_unsigned_t v) { return add(Json(v)); }
    bool number_float(Json::number_float_t v, const std::string&) { return add(Json(v)); }
    bool string(std::string& v) { return add(Json(std::move(v))); }
    bool binary(Json::binary_t& v) { return add(Json::binary(std::move(v))); }
    bool start_object(std::size_t) { return open(Json::object()); }
    bool key(std::string& k)
    {
        frames_.back().key = std::move(k);
        return true;
    }
    bool end_object()
    {
        frames_.pop_back();
        return true;
    }
    bool start_array(std::size_t) { return open(Json::array()); }
    bool end_array()
    {
        frames_.pop_back();
        return true;
    }
    template <class Exception>
    bool parse_error(std::size_t position, const std::string& token, const Exception& error)
    {
        failure_.field = currentPath();
        failure_.byte = position;
        std::string what = error.what();
        if (error.id == 406) // number overflow: point at the number, not after it
        {
            failure_.byte = position >= token.size() ? position - token.size() : 0;
            failure_.what = "number out of range: " + clipForMessage(token, 40);
            return false;
        }
        failure_.syntax = true;
        // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error
        // while parsing value - invalid literal; last read: '<token>'": keep from "syntax
        // error", cut the echoed token.
        const auto start = what.find("syntax error");
        if (start != std::string::npos)
            what = what.substr(start);
        const std::string lastRead = "; last read: '";
        if (const auto at = what.find(lastRead); at != std::string::npos)
        {
            const std::string echoed = what.substr(at + lastRead.size());
            what = what.substr(0, at) + lastRead + clipForMessage(echoed.substr(0, echoed.empty() ? 0 : echoed.size() - 1), 40) + "'";
        }
        failure_.what = "invalid JSON: " + clipForMessage(what, 200);
        return false;
    }

    const Failure& failure() const { return failure_; }

private:
    struct Frame
    {
        Json* container;
        std::string key; ///< the member being read (objects)
    };

    std::string currentPath() const
    {
        std::string path;
        for (std::size_t i = 0; i < frames_.size(); ++i)
        {
            const Frame& frame = frames_[i];
            if (frame.container->is_object())
            {
                if (!frame.key.empty())
                    path += (path.empty() ? "" : ".") + clipForMessage(frame.key, 40);
            }
            else // the innermost array reads its next element, the others hold an open one
            {
                const std::size_t size = frame.container->size();
                path += "[" + std::to_string(i + 1 == frames_.size() ? size : size - 1) + "]";
            }
        }
        // A path 200 levels deep is cut like any echoed value.
        return path.size() > 120 ? path.substr(0, 60) + "…" + path.substr(path.size() - 40) : path;
    }

    Json* place(Json&& value)
    {
        if (frames_.empty())
        {
            root_ = std::move(value);
            return &root_;
        }
        Frame& top = frames_.back();
        if (top.container->is_array())
        {
            top.container->push_back(std::move(value));
            return &top.container->back();
        }
        Json& slot = (*top.container)[top.key];
        slot = std::move(value);
        return &slot;
    }

    bool add(Json&& value)
    {
        place(std::move(value));
        return true;
    }

    bool open(Json&& container)
    {
        if (frames_.size() >= kMaxJsonDepth)
        {
            failure_.field = currentPath();
            failure_.what = "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
            failure_.byte = std::string::npos; // located by the caller
            return false;
        }
        frames_.push_back({place(std::move(container)), {}});
        return true;
    }

    Json& root_;
    std::vector<Frame> frames_;
    Failure failure_;
};

/// Offset of the bracket that opens level kMaxJsonDepth + 1 (outside strings).
std::size_t tooDeepOffset(const std::string& text)
{
    std::size_t depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        const char c = text[i];
        if (inString)
        {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
        }
        else if (c == '"')
            inString = true;
        else if (c == '[' || c == '{')
        {
            if (++depth > kMaxJsonDepth)
                return i;
        }
        else if (c == ']' || c == '}')
            depth = depth > 0 ? depth - 1 : 0;
    }
    return text.size();
}

InputError located(const std::string& text, const std::string& source, Failure failure)
{
    if (failure.byte == std::string::npos)
        failure.byte = tooDeepOffset(text);
    // nlohmann counts the offending character as read: step back onto it.
    const std::size_t end = std::min(failure.syntax && failure.byte > 0 ? failure.byte - 1 : failure.byte, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < end; ++i)
    {
        if (text[i] == '\n')
        {
            line = line + 1;
            column = 1;
        }
        else
            ++column;
    }
    const std::string where = source + ":" + std::to_string(line) + ":" + std::to_string(column);
    return InputError(failure.field.empty() ? where : where + ": " + failure.field, failure.what);
}

/// Parse; on failure returns false with `failure` set.
bool parseInto(const std::string& text, Json& out, Failure& failure)
{
    DomBuilder builder(out);
    const bool ok = Json::sax_parse(text, &builder);
    if (!ok)
        failure = builder.failure();
    return ok;
}

} // namespace

Json parseJson(const std::string& text, const std::string& source)
{
    Json out;
    Failure failure;
    if (!parseInto(text, out, failure))
        throw located(text, source, failure);
    return out;
}

std::optional<Json> parseJsonValue(const std::string& text, const std::string& source)
{
    Json out;
    Failure failure;
    if (parseInto(text, out, failure))
        return out;
    if (failure.syntax)
        return std::nullopt;
    throw located(text, source, failure);
}

Json loadJsonFile(const std::string& path)
{
    return parseJson(readInputFile(path, kMaxStudyBytes, "study"), toValidUtf8(path));
}

std::string describeForMessage(const Json& value)
{
    return clipForMessage(value.dump(-1, ' ', false, Json::error_handler_t::replace));
}

} // namespace verstak
