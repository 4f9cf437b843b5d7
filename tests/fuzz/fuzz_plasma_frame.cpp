// Fuzz target: one frame of the plasma cloud (PNG or JPEG bytes) through the decoder and
// the thresholding measurement; the diameters must be finite and within the image.
#include "fuzz_common.h"

#include "plasma/frames.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return fuzz::refusingBadInput([&] {
        using namespace verstak::plasma;
        const GrayImage image = decodeImage(fuzz::text(data, size), "fuzz.png");
        const CloudMeasurement m = measureCloud(image, 0.5);
        const double diagonal = std::hypot(double(image.width), double(image.height)) + 2.0;
        if (!std::isfinite(m.max_px) || !std::isfinite(m.min_px) || m.max_px > diagonal || m.min_px > m.max_px + 1e-9)
            std::abort();
    });
}
