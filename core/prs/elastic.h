// The elastic body model: what it adds to the rigid (Hertz-only) one.
//
// * Axial compliance of the cores: the screw (root diameter, less an optional bore), the
//   nut (between its root diameter and its outer diameter) and every roller (root
//   diameter) are bars of one pitch per segment, with a node at every engaged turn. The
//   screw takes the external load at turn 0; the nut is held at turn 0 (same end) or at
//   the last turn (opposite end).
// * Thread-tooth compliance in series with every Hertz contact: each tooth is a tapered
//   cantilever of its profile's axial thickness, from its root to the contact radius,
//   loaded axially at the contact. Bending (E' = E/(1−ν²), a wide ring) and shear (6/5) by
//   Castigliano's theorem, plus the rotation of its root on the elastic half-plane
//   (O'Donnell's 16.67 M/(π E' w h²)). The ring shares one contact's load over a
//   circumferential width: 2πρ/n for the screw and the nut (n rollers around), πρ for a
//   roller (its two sides).
#pragma once

#include "prs/load.h"

namespace verstak::prs {

/// Axial deflection per newton at the contact radius of one part's tooth.
double toothCompliance(const ToothProfile& profile, double contactRadius, double width, const Material& material);

/// Set model.elastic, the core segment compliances and every law's tooth compliance.
void addElasticCompliance(const Study& study, const ContactSet& contacts, LoadModel& model);

} // namespace verstak::prs
