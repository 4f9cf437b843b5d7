// What every fuzz target shares: bad input must end in an InputError (or, for a
// numerical method that cannot proceed, a NumericError) — anything else that escapes
// (std::out_of_range, a JSON library exception, std::bad_alloc, an abort) is a bug, and
// libFuzzer and the replay runner report it as a crash.
#pragma once

#include "common/domain.h"
#include "common/error.h"
#include "io/json.h"

#include <cstdint>
#include <string>

namespace fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size)
{
    return std::string(reinterpret_cast<const char*>(data), size);
}

/// Run `body`; the refusals bad input deserves are swallowed, everything else escapes.
template <typename Body>
int refusingBadInput(Body&& body)
{
    try
    {
        body();
    }
    catch (const verstak::InputError&)
    {
    }
    catch (const verstak::NumericError&)
    {
    }
    return 0;
}

/// Whatever was accepted must survive the JSON writer (it throws on text that is not UTF-8).
inline void mustSerialise(const verstak::Json& json)
{
    (void)json.dump();
}

/// A study of `domain`: parse, check the header, validate as the GUI and the CLI do.
inline int study(const std::string& domain, const std::uint8_t* data, std::size_t size)
{
    return refusingBadInput([&] {
        const verstak::Json json = verstak::parseJson(text(data, size), "fuzz.json");
        verstak::checkStudyHeader(json, "fuzz.json", domain);
        mustSerialise(json);
        const verstak::Domain* d = verstak::findDomain(domain);
        if (d && d->validate)
            d->validate(json, "fuzz.json");
    });
}

} // namespace fuzz
