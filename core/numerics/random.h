// Counter-based random numbers for Monte Carlo work that splits over threads and
// processes: Philox4x64-10 (Salmon, Moraes, Dror, Shaw, "Parallel random numbers: as easy
// as 1, 2, 3", SC'11; the Random123 known-answer vectors are in tests/core/test_random.cpp).
//
// A Philox output is a pure function of (key, counter): there is no state to seed, share
// or jump ahead, so any split of the work over threads, batches or MPI ranks draws exactly
// the same numbers. The conversions below turn 32 fixed bits into one variate, so the
// n-th variate of a stream never depends on how many of the others were used.
#pragma once

#include <array>
#include <cstdint>

namespace verstak {

class Philox4x64
{
public:
    using Block = std::array<std::uint64_t, 4>;
    using Key = std::array<std::uint64_t, 2>;

    explicit constexpr Philox4x64(Key key)
    {
        // The key schedule once per generator: round r uses key + r·(Weyl constants).
        for (int round = 0; round < 10; ++round)
        {
            schedule_[round] = key;
            key[0] += kWeyl0;
            key[1] += kWeyl1;
        }
    }

    /// The ten-round bijection of the counter under the key.
    constexpr Block operator()(Block counter) const
    {
        for (const Key& key : schedule_)
        {
            const Product first = multiply(kMultiplier0, counter[0]);
            const Product second = multiply(kMultiplier1, counter[2]);
            counter = {second.high ^ counter[1] ^ key[0], second.low, first.high ^ counter[3] ^ key[1], first.low};
        }
        return counter;
    }

private:
    struct Product
    {
        std::uint64_t high, low;
    };
    static constexpr Product multiply(std::uint64_t a, std::uint64_t b)
    {
        __extension__ using Wide = unsigned __int128;
        const Wide product = static_cast<Wide>(a) * b;
        return {static_cast<std::uint64_t>(product >> 64), static_cast<std::uint64_t>(product)};
    }
    static constexpr std::uint64_t kMultiplier0 = 0xD2E7470EE14C6C93ULL;
    static constexpr std::uint64_t kMultiplier1 = 0xCA5A826395121157ULL;
    static constexpr std::uint64_t kWeyl0 = 0x9E3779B97F4A7C15ULL; // golden ratio
    static constexpr std::uint64_t kWeyl1 = 0xBB67AE8584CAA73BULL; // sqrt(3) − 1
    std::array<Key, 10> schedule_{};
};

// A variate takes 32 bits (half a Philox word): 2⁻³² resolution, like the 32-bit
// generators JCGM 101 §C.3 recommends, at half the cost of 64 bits per variate.

/// Uniform on the open interval (−1, 1), symmetric about 0: (k + ½)·2⁻³¹ − 1.
inline double symmetricUniform(std::uint32_t bits)
{
    // (k − 2³¹ + ½)·2⁻³¹ with k − 2³¹ as a signed 32-bit integer: exact, and a conversion
    // SSE2 vectorises.
    return (static_cast<double>(static_cast<std::int32_t>(bits ^ 0x80000000U)) + 0.5) * 0x1p-31;
}

/// Uniform on the open interval (0, 1): (k + ½)·2⁻³², from 2⁻³³ to 1 − 2⁻³³.
inline double openUniform(std::uint32_t bits)
{
    return (static_cast<double>(bits) + 0.5) * 0x1p-32;
}

/// Standard normal quantile Φ⁻¹(p), 0 < p < 1, by Wichura's algorithm AS 241 (PPND16,
/// Applied Statistics 37 (1988) 477–484), relative accuracy about 1e-16. Outside (0, 1)
/// it returns ∓infinity.
double normalQuantile(double p);

} // namespace verstak
