// Fuzz target: the temperature and cloud-diameter CSV importers of the Plasma trials and,
// if accepted, the channel statistics the trial analysis computes from them.
#include "fuzz_common.h"

#include "plasma/trials.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace verstak::plasma;
    const std::string text = fuzz::text(data, size);
    fuzz::refusingBadInput([&] {
        const TemperatureSeries t = parseTemperatureCsv(text, "fuzz.csv");
        for (double v : t.temperature_c)
            if (!std::isfinite(v))
                std::abort();
        try {
            (void)heatingRate(t.t_s, t.temperature_c);
        } catch (const std::invalid_argument&) { // too short or not heating: the trial's InputError
        }
    });
    return fuzz::refusingBadInput([&] {
        const DiameterSeries d = parseDiameterCsv(text, "fuzz.csv");
        try {
            const Pulsations p = pulsationStatistics(d.max_mm, d.framesPerSecond());
            if (!std::isfinite(p.range) || !std::isfinite(p.diameterMode))
                std::abort();
        } catch (const std::invalid_argument&) { // less than one second of frames
        }
    });
}
