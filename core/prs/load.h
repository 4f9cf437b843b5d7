// Load distribution over the threads and rollers (the article's steps 1–10).
//
// Sign convention, stated once: a contact is named by the roller flank that carries it,
// facing f = −1 (left, towards −x) or +1 (right, towards +x); the mating screw or nut
// tooth stands on the f side of the roller tooth. The axial gap of roller i, turn j is
//   screw–roller: g = c + f (x_screw − x_roller) + tanα · y_roller
//                   + f (dt_screw − dt_roller) − ½ tanα (dd_screw + dd_roller)
//   nut–roller:   g = c − f (x_roller − x_nut) − tanα · y_roller
//                   + f (dt_nut − dt_roller) − ½ tanα (dd_roller − dd_nut)
// with c the nominal axial clearance of that flank from the contact-point solver, x axial
// displacements (+x), y the roller's radial displacement away from the screw axis, dt the
// axial position error of that thread turn (+x) and dd its pitch-diameter error (+ =
// larger). Where g < 0 the contact carries the axial load F_X = κ (−g)^{3/2} (Hertz,
// κ = K_H n_x^{5/2} from the normal stiffness K_H and the axial share n_x of the normal);
// its radial component is F_X tanα. A screw pushed towards +x loads the roller's left
// flanks against the screw and its right flanks against the nut.
#pragma once

#include "common/progress.h"
#include "prs/contact.h"
#include "prs/hertz.h"

#include <array>
#include <vector>

namespace verstak::prs {

/// The law of one kind of contact (pair and flank) shared by all its turns and rollers.
struct ContactLaw
{
    double clearance = 0;        ///< nominal axial clearance, mm
    double axialNormal = 1;      ///< n_x
    double stiffness = 0;        ///< κ in F_X = κ δ^{3/2}, N/mm^{3/2}
    double toothCompliance = 0;  ///< axial compliance of both teeth in series with Hertz, mm/N
    HertzCoefficients hertz;

    /// Axial force for an axial interference δ (0 for δ ≤ 0) and dF/dδ.
    double force(double approach, double* derivative = nullptr) const;
};

struct LoadModel
{
    int rollers = 0;
    int turns = 0;
    double tanAlpha = 1;
    std::array<ContactLaw, 2> screw, nut; ///< [0] left flank (f = −1), [1] right flank (f = +1)
    bool elastic = false;
    double screwSegment = 0, nutSegment = 0, rollerSegment = 0; ///< axial compliance per pitch, mm/N
    NutSupport nutSupport = NutSupport::SameEnd;
};

/// Build the laws from the study's curvature source (article radii or the solved contacts).
LoadModel makeLoadModel(const Study& study, const ContactSet& contacts);

/// Manufacturing errors per roller i and turn j (index i · turns + j), mm.
struct ThreadErrors
{
    std::vector<double> pitchScrew, pitchRoller, pitchNut;
    std::vector<double> diameterScrew, diameterRoller, diameterNut;
    static ThreadErrors none(int rollers, int turns);
};

/// c + error terms of every contact, per flank: index i · turns + j.
struct GapOffsets
{
    std::array<std::vector<double>, 2> screw, nut;
};
GapOffsets gapOffsets(const LoadModel& model, const ThreadErrors& errors);

/// Screw positions between which it moves without touching: [negative, positive] onset.
struct FreePlay
{
    double negative = 0, positive = 0;
    bool preloaded() const { return negative > positive; }
    double backlash() const { return positive - negative; }
};
FreePlay freePlay(const LoadModel& model, const GapOffsets& offsets);

struct Equilibrium
{
    double force = 0;                       ///< external axial load on the screw, N
    double screwDisplacement = 0;           ///< of the screw's loaded end, mm
    std::vector<double> rollerAxial;        ///< per roller (its turn 0 in the elastic model), mm
    std::vector<double> rollerRadial;       ///< per roller, mm
    std::array<std::vector<double>, 2> screwLoad, nutLoad; ///< F_X per contact, N (index i · turns + j)
    std::vector<double> history;            ///< largest force residual per iteration, N
    int iterations = 0;
    double residual = 0;                    ///< largest force residual of any body at the end, N
    std::vector<double> state;              ///< elastic model: every node's displacement (to continue from)
};

/// Rigid bodies (Hertz only): for a screw position each roller's balance splits into two
/// monotone one-dimensional problems (the flanks loaded by +x and by −x); the screw
/// position is found by bracketing its monotone force. TOMS 748 (Boost) for every root.
Equilibrium solveRigid(const LoadModel& model, const GapOffsets& offsets, double force);

/// Elastic bodies: screw, nut and rollers are axial bar chains with a node per thread turn,
/// tooth compliance in series with every contact; Newton's method with a sparse LU and a
/// backtracking line search, started from `start` (or the rigid solution).
Equilibrium solveElastic(const LoadModel& model, const GapOffsets& offsets, double force,
                         const Equilibrium* start = nullptr);

Equilibrium solveEquilibrium(const LoadModel& model, const GapOffsets& offsets, double force,
                             const Equilibrium* start = nullptr);

/// Normal force, peak pressure and ellipse of one contact carrying axial load `axial`.
HertzContact contactStress(const ContactLaw& law, double axial);

/// The article's steps 9–10 for one load F: X_v at F and at F_X0 = fraction · F.
struct Stiffness
{
    double load = 0;
    double displacement = 0;       ///< X_v at F
    double smallLoadDisplacement = 0; ///< X_v0 at F_X0
    double lostMotion = 0;         ///< X_vK = X_v − X_v0
    double stiffness = 0;          ///< K_X = F / X_vK, N/mm
};
Stiffness stiffnessAt(const LoadModel& model, const GapOffsets& offsets, double load, double fraction,
                      Equilibrium* atLoad = nullptr, Equilibrium* atSmallLoad = nullptr);

} // namespace verstak::prs
