// Fuzz target: a --set assignment (the input, e.g. "x0=[2]" or "name=\xff") applied to the
// SDRE article study, which must then validate or be refused, and serialise.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const verstak::Json article = verstak::parseJson(R"({"verstak": 1, "domain": "sdre", "name": "article",
        "plant": {"states": 1, "inputs": 1, "f": ["x1^2"], "A": [["x1"]], "B": [["1"]]},
        "Q": [[3]], "R": [[1]], "x0": [1], "horizon_s": 5, "samples": 501,
        "controllers": ["sdre", "suboptimal", "lqr"], "suboptimal": {"gamma": 1}})", "article.json");
    return fuzz::refusingBadInput([&] {
        verstak::Json study = article;
        verstak::applyOverride(study, fuzz::text(data, size));
        fuzz::mustSerialise(study);
        verstak::findDomain("sdre")->validate(study, "article.json");
    });
}
