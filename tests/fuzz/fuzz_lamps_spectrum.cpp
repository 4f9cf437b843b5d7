// Fuzz target: a spectrum file through the importer and, if accepted, the whole analysis
// of "lamps analyze"; its output must hold no NaN and only UTF-8 text.
#include "fuzz_common.h"

#include "lamps/analysis.h"
#include "lamps/import.h"
#include "lamps/run.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::refusingBadInput([&] {
        using namespace verstak::lamps;
        const Spectrum spectrum = parseSpectrumText(fuzz::text(data, size), "fuzz.csv");
        const LampAnalysis analysis = analyzeLamp(spectrum, {});
        const verstak::RunOutput output = makeAnalyzeOutput(analysis, "fuzz.csv");
        if (!verstak::findInvalidOutput(output).empty())
            std::abort();
        fuzz::mustSerialise(output.result);
    });
}
