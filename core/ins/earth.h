// The Earth as the INS sees it: WGS-84 ellipsoid, Earth rate, normal gravity, the radii
// of curvature and the Schuler frequency. Values from NIMA TR8350.2 (WGS-84) and the
// Somigliana normal-gravity formula with the free-air correction.
#pragma once

#include <cmath>
#include <numbers>

namespace verstak::ins {

inline constexpr double kEarthRate = 7.292115e-5;          ///< rad/s, WGS-84 ω_ie
inline constexpr double kSemiMajor = 6378137.0;            ///< m, WGS-84 a
inline constexpr double kFlattening = 1.0 / 298.257223563; ///< WGS-84 f
inline constexpr double kEccentricity2 = kFlattening * (2.0 - kFlattening);
inline constexpr double kGravityEquator = 9.7803253359;    ///< m/s², Somigliana γ_e
inline constexpr double kSomiglianaK = 0.00193185265241;   ///< Somigliana k
inline constexpr double kMeanRadius = 6371000.0;           ///< m, the error models' R
inline constexpr double kStandardGravity = 9.80665;        ///< m/s², 1 g (sensor units)
inline constexpr double kDegree = std::numbers::pi / 180.0;

/// Normal gravity at geodetic latitude `lat` (rad) and height `h` (m): Somigliana on the
/// ellipsoid, then the free-air gradient (−3.086e-6 s⁻² per metre, first order).
inline double normalGravity(double lat, double h = 0.0)
{
    const double s2 = std::sin(lat) * std::sin(lat);
    const double g0 = kGravityEquator * (1.0 + kSomiglianaK * s2) / std::sqrt(1.0 - kEccentricity2 * s2);
    return g0 - 3.086e-6 * h;
}

/// Meridian radius of curvature R_N (north–south), m.
inline double meridianRadius(double lat)
{
    const double s2 = std::sin(lat) * std::sin(lat);
    return kSemiMajor * (1.0 - kEccentricity2) / std::pow(1.0 - kEccentricity2 * s2, 1.5);
}

/// Prime-vertical radius of curvature R_E (east–west), m.
inline double transverseRadius(double lat)
{
    const double s2 = std::sin(lat) * std::sin(lat);
    return kSemiMajor / std::sqrt(1.0 - kEccentricity2 * s2);
}

/// Schuler angular frequency sqrt(g / R), rad/s; its period 2π/ω_s is 84.4 min.
inline double schulerFrequency(double g = kStandardGravity, double R = kMeanRadius)
{
    return std::sqrt(g / R);
}

} // namespace verstak::ins
