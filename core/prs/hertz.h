// Hertz point contact of two elastic bodies with exact complete elliptic integrals.
//
// The gap between the undeformed surfaces near the first contact is h = A x² + B y²
// (A ≤ B, half the principal relative curvatures). The contact ellipse's eccentricity e
// (semi-axes a ≥ b, a along x) solves Johnson's (Contact Mechanics, §4.2)
//     B / A = [E(e)/(1−e²) − K(e)] / [K(e) − E(e)] = (K − D) / ((1−e²) D),
// with K, E the complete elliptic integrals of the first and second kind of modulus e
// (std::comp_ellint_1/2) and D = (K − E)/e² (boost::math::ellint_d), which stays
// well-conditioned as e → 0 where K − E cancels. Then for a normal force P:
//     a³ = 3 P D / (2π A E*),  b = a √(1−e²),  p0 = 3P / (2π a b),  δ = A a² K / D.
// In the circular limit (A = B = 1/2R) this is a = (3PR/4E*)^⅓, δ = a²/R.
#pragma once

#include <utility>

namespace verstak::prs {

/// Half the principal relative curvatures (A ≤ B) of two bodies with principal curvatures
/// (k1, k1') and (k2, k2') (convex positive) whose planes of k1 and k2 make the angle φ
/// (Johnson §4.2): A + B = ½(k1 + k1' + k2 + k2'),
/// B − A = ½ √[(k1 − k1')² + (k2 − k2')² + 2 (k1 − k1')(k2 − k2') cos 2φ].
std::pair<double, double> relativeCurvature(double k1, double k1p, double k2, double k2p, double angle);

struct HertzCoefficients
{
    double A = 0, B = 0;       ///< 1/mm
    double reducedModulus = 0; ///< E*, N/mm²
    double eccentricity = 0;   ///< e of the contact ellipse
    double ratio = 1;          ///< k = b/a
    double K = 0, E = 0, D = 0;
    /// At P = 1 N: semi-axes, peak pressure and approach; they scale as P^⅓, P^⅓, P^⅓, P^⅔.
    double a1 = 0, b1 = 0, p01 = 0, approach1 = 0;
    /// P = stiffness · δ^{3/2} (N/mm^{3/2}).
    double stiffness() const;
};

struct HertzContact
{
    double force = 0;          ///< N
    double approach = 0;       ///< mm
    double a = 0, b = 0;       ///< semi-axes, mm
    double p0 = 0;             ///< peak pressure, N/mm² (MPa)
};

/// Throws NumericError unless A > 0, B ≥ A and E* > 0 (a line contact or a conformal
/// one is not a Hertz point contact).
HertzCoefficients hertzCoefficients(double A, double B, double reducedModulus);
HertzContact hertzForForce(const HertzCoefficients& c, double force);
HertzContact hertzForApproach(const HertzCoefficients& c, double approach);

} // namespace verstak::prs
