// Philox4x64-10 against the Random123 known-answer vectors (kat_vectors, the generator's
// reference implementation), and the AS 241 normal quantile against Φ from std::erfc.
#include "numerics/random.h"

#include <gtest/gtest.h>

#include <cmath>

using verstak::Philox4x64;

TEST(Philox4x64, MatchesTheRandom123KnownAnswers)
{
    struct Case
    {
        Philox4x64::Block counter;
        Philox4x64::Key key;
        Philox4x64::Block expected;
    };
    const Case cases[] = {
        {{0, 0, 0, 0}, {0, 0}, {0x16554d9eca36314cULL, 0xdb20fe9d672d0fdcULL, 0xd7e772cee186176bULL, 0x7e68b68aec7ba23bULL}},
        {{~0ULL, ~0ULL, ~0ULL, ~0ULL},
         {~0ULL, ~0ULL},
         {0x87b092c3013fe90bULL, 0x438c3c67be8d0224ULL, 0x9cc7d7c69cd777b6ULL, 0xa09caebf594f0ba0ULL}},
        {{0x243f6a8885a308d3ULL, 0x13198a2e03707344ULL, 0xa4093822299f31d0ULL, 0x082efa98ec4e6c89ULL},
         {0x452821e638d01377ULL, 0xbe5466cf34e90c6cULL},
         {0xa528f45403e61d95ULL, 0x38c72dbd566e9788ULL, 0xa5a1610e72fd18b5ULL, 0x57bd43b5e52b7fe6ULL}},
    };
    for (const Case& c : cases)
        EXPECT_EQ(Philox4x64(c.key)(c.counter), c.expected);
}

TEST(Philox4x64, UniformsFillTheOpenIntervalsEvenly)
{
    EXPECT_EQ(verstak::symmetricUniform(0), -1.0 + 0x1p-32);
    EXPECT_EQ(verstak::symmetricUniform(~0U), 1.0 - 0x1p-32);
    EXPECT_EQ(verstak::symmetricUniform(0x80000000U), 0x1p-32);
    EXPECT_EQ(verstak::symmetricUniform(0x7fffffffU), -0x1p-32);
    EXPECT_EQ(verstak::openUniform(0), 0x1p-33);
    EXPECT_EQ(verstak::openUniform(~0U), 1.0 - 0x1p-33);
    // Mean and variance of 8·10⁵ draws against 0 and 1/3 (uniform on (−1, 1)): 5 σ bounds.
    const Philox4x64 generator({12345, 6789});
    const int draws = 100'000;
    double sum = 0.0, squares = 0.0;
    for (std::uint64_t n = 0; n < draws; ++n)
        for (const std::uint64_t word : generator({n, 0, 0, 0}))
            for (const std::uint32_t half : {static_cast<std::uint32_t>(word), static_cast<std::uint32_t>(word >> 32)})
            {
                const double u = verstak::symmetricUniform(half);
                sum += u;
                squares += u * u;
            }
    const double count = 8.0 * draws;
    EXPECT_NEAR(sum / count, 0.0, 5.0 * std::sqrt(1.0 / 3.0 / count));
    EXPECT_NEAR(squares / count, 1.0 / 3.0, 5.0 * std::sqrt((1.0 / 5.0 - 1.0 / 9.0) / count));
}

TEST(NormalQuantile, InvertsTheNormalDistributionFunction)
{
    auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
    for (const double p : {1e-300, 1e-20, 1e-10, 1e-5, 0.001, 0.02, 0.075, 0.3, 0.5, 0.7, 0.925, 0.98, 0.999})
    {
        const double z = verstak::normalQuantile(p);
        // Φ'(z) = φ(z), so a relative error ε in z shows as |z| φ(z) ε in p; 4e-16 in z.
        const double density = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
        const double tail = z < 0 ? phi(z) : 1.0 - phi(z);
        const double pTail = z < 0 ? p : 1.0 - p;
        EXPECT_NEAR(tail, pTail, 4e-16 * std::max(std::abs(z), 1.0) * density + 1e-16 * pTail) << "p = " << p;
    }
    EXPECT_NEAR(verstak::normalQuantile(0.975), 1.959963984540054, 1e-15);
    EXPECT_EQ(verstak::normalQuantile(0.5), 0.0);
    EXPECT_EQ(verstak::normalQuantile(0.3), -verstak::normalQuantile(0.7));
    EXPECT_TRUE(std::isinf(verstak::normalQuantile(0.0)));
}
