// 3D view of a PRS: the thread surfaces of screw, rollers and nut as helicoid meshes, the
// loaded contact points (small markers) with their normals and the outlines of the
// (magnified) contact ellipses, and the flanks coloured by their axial clearance to the
// mating flank, readable through the outlines.
#pragma once

#include "common/output.h"
#include "prs/analysis.h"

namespace verstak::prs {

/// Mesh ids in Scene3D::meshes order: screw, rollers 1…n, nut.
inline constexpr const char* kSceneId = "threads_3d";

struct SceneOptions
{
    int turnsShown = 0;            ///< engaged turns drawn (0 = all)
    double ellipseScale = 5.0;     ///< contact ellipses drawn this many times their size
    double markerScale = 0.4;      ///< contact markers this size of the default (ScalarPoints3D::markerScale)
    double clearanceCap = 0.1;     ///< mm: flank points farther from their mate are not coloured
    bool cutNut = true;            ///< cut the nut open towards the default camera
};

/// The nut's section that opens it towards the isometric camera (keeps n·(p − o) > 0).
SectionPlane3D nutOpeningSection();
/// The plane of the axes of screw and roller 1 (z = 0), keeping z < 0.
SectionPlane3D axesPlaneSection();

Scene3D threadScene(const Analysis& analysis, const SceneOptions& options = {});

} // namespace verstak::prs
