#include "common/text.h"

#include "common/error.h"

#include <cstdint>
#include <cstdio>

namespace verstak {

namespace {

/// Length of the valid UTF-8 sequence at text[i], or 0 if the bytes there are not one.
std::size_t sequenceLength(std::string_view text, std::size_t i)
{
    const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[k]); };
    const std::uint8_t b0 = byte(i);
    if (b0 < 0x80)
        return 1;
    std::size_t length = 0;
    std::uint8_t low = 0x80, high = 0xBF; // allowed range of the second byte
    if (b0 >= 0xC2 && b0 <= 0xDF)
        length = 2;
    else if (b0 >= 0xE0 && b0 <= 0xEF)
    {
        length = 3;
        if (b0 == 0xE0)
            low = 0xA0; // overlong
        else if (b0 == 0xED)
            high = 0x9F; // surrogates U+D800..U+DFFF
    }
    else if (b0 >= 0xF0 && b0 <= 0xF4)
    {
        length = 4;
        if (b0 == 0xF0)
            low = 0x90; // overlong
        else if (b0 == 0xF4)
            high = 0x8F; // above U+10FFFF
    }
    else
        return 0;
    if (i + length > text.size())
        return 0;
    if (byte(i + 1) < low || byte(i + 1) > high)
        return 0;
    for (std::size_t k = 2; k < length; ++k)
        if (byte(i + k) < 0x80 || byte(i + k) > 0xBF)
            return 0;
    return length;
}

constexpr std::string_view kReplacement = "\xEF\xBF\xBD"; // U+FFFD

} // namespace

std::size_t firstInvalidUtf8(std::string_view text)
{
    std::size_t i = 0;
    while (i < text.size())
    {
        const std::size_t n = sequenceLength(text, i);
        if (n == 0)
            return i;
        i += n;
    }
    return text.size();
}

bool isValidUtf8(std::string_view text)
{
    return firstInvalidUtf8(text) == text.size();
}

void requireUtf8(std::string_view text, const std::string& where)
{
    const std::size_t bad = firstInvalidUtf8(text);
    if (bad == text.size())
        return;
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(static_cast<std::uint8_t>(text[bad])));
    throw InputError(where, "not UTF-8 text (byte " + std::to_string(bad + 1) + " is " + hex +
                                "); save it as UTF-8: '" + clipForMessage(text) + "'");
}

std::string clipForMessage(std::string_view text, std::size_t max)
{
    std::string out;
    std::size_t characters = 0;
    std::size_t i = 0;
    while (i < text.size() && characters < max)
    {
        const std::size_t n = sequenceLength(text, i);
        const auto c = static_cast<std::uint8_t>(text[i]);
        if (n == 0)
        {
            out += kReplacement;
            i += 1;
        }
        else if (n == 1 && (c < 0x20 || c == 0x7F))
        {
            if (c == '\n')
                out += "\\n";
            else if (c == '\t')
                out += "\\t";
            else if (c == '\r')
                out += "\\r";
            else
            {
                char escaped[8];
                std::snprintf(escaped, sizeof escaped, "\\x%02X", static_cast<unsigned>(c));
                out += escaped;
            }
            i += 1;
        }
        else
        {
            out.append(text.substr(i, n));
            i += n;
        }
        ++characters;
    }
    if (i < text.size())
        out += "… (" + std::to_string(text.size()) + " bytes)";
    return out;
}

std::string clipQuotedValues(std::string_view message, std::size_t max)
{
    constexpr std::string_view opensAfter = " ([{:=,";
    constexpr std::string_view closesBefore = " )]},.;:";
    std::string out;
    std::size_t i = 0;
    while (i < message.size())
    {
        const char c = message[i];
        const bool quote = c == '\'' || c == '"';
        if (quote && (i == 0 || opensAfter.find(message[i - 1]) != std::string_view::npos))
        {
            // The closing quote: the same character followed by a separator or the end.
            std::size_t close = i + 1;
            while (close < message.size() &&
                   !(message[close] == c &&
                     (close + 1 == message.size() || closesBefore.find(message[close + 1]) != std::string_view::npos)))
                ++close;
            const std::string_view value = message.substr(i + 1, close - i - 1);
            out += c;
            out += value.size() > max ? clipForMessage(value, max) : std::string(value);
            if (close < message.size())
                out += c;
            i = close + 1;
            continue;
        }
        out += c;
        ++i;
    }
    constexpr std::size_t kMaxMessage = 1000;
    if (out.size() > kMaxMessage)
    {
        std::size_t cut = kMaxMessage;
        while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0) == 0x80)
            --cut; // not inside a UTF-8 sequence
        out = out.substr(0, cut) + "… (" + std::to_string(out.size()) + " bytes)";
    }
    return toValidUtf8(out); // a file name given as bytes, for one
}

std::string toValidUtf8(std::string_view text)
{
    std::string out;
    out.reserve(text.size());
    std::size_t i = 0;
    while (i < text.size())
    {
        const std::size_t n = sequenceLength(text, i);
        if (n == 0)
        {
            out += kReplacement;
            ++i;
        }
        else
        {
            out.append(text.substr(i, n));
            i += n;
        }
    }
    return out;
}

std::string latin1ToUtf8(std::string_view text)
{
    std::string out;
    out.reserve(text.size());
    for (const char ch : text)
    {
        const auto c = static_cast<std::uint8_t>(ch);
        if (c < 0x80)
            out += ch;
        else
        {
            out += static_cast<char>(0xC0 | (c >> 6));
            out += static_cast<char>(0x80 | (c & 0x3F));
        }
    }
    return out;
}

} // namespace verstak
