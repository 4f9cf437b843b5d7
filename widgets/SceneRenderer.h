// SPDX-License-Identifier: GPL-3.0-or-later
//
// Turns a verstak::Scene3D (the Qt-free 3D description a core run produces) into VTK
// props, for the interactive VtkView and for headless PNG export.
//
// The same populateRenderer() serves both, so a 3D figure in the CLI output or in a
// report looks exactly like the scene on screen: polylines as shaded tubes in their own
// colours, labelled marker spheres, cube axes titled with Scene3D::axisLabels, a legend
// with the polyline names and the scene title.
#pragma once

#include "common/output.h"

#include <QImage>
#include <QSize>
#include <QString>

#include <array>
#include <string>
#include <vector>

class vtkProp;
class vtkRenderer;

/// Direction from the focal point towards the camera for the default (isometric) view.
inline constexpr std::array<double, 3> kIsometricViewDirection{1.0, -1.0, 1.0};
/// Scenes are drawn z-up, like phase portraits and trajectories in the literature.
inline constexpr std::array<double, 3> kSceneViewUp{0.0, 0.0, 1.0};

/// The workbench look shared by every 3D view: a light grey-blue vertical gradient.
void applyDefaultSceneBackground(vtkRenderer* renderer);

/// Fit all visible props into the view with the current view direction, leaving a
/// margin at the edges for the title and legend overlays.
void frameCamera(vtkRenderer* renderer);

/// Aim the active camera at the centre of the visible props from `towardsCamera`
/// (need not be normalised) with `viewUp` up, then frameCamera().
void orientCamera(vtkRenderer* renderer, const std::array<double, 3>& towardsCamera,
                  const std::array<double, 3>& viewUp);

/// A prop the user can pick in a populated scene, with the label it stands for (a
/// labelled marker, a scalar point, a glyph).
struct PickableProp
{
    vtkProp* prop = nullptr;
    std::string label;
};

/// Remove every prop from `renderer`, add the props for `scene` and frame the camera
/// isometrically around them. Line widths follow the DPI of the renderer's render
/// window at the time of the call (72 × device pixel ratio), if it has one. Polylines
/// are tubes, markers and scalar points labelled spheres (scalar points coloured by their
/// colour map), ellipsoids translucent surfaces, grids flat coloured cells; each scalar
/// set and grid gets a colour bar along the bottom edge. `pickable`, if given, receives
/// the props that stand for labelled things.
void populateRenderer(vtkRenderer* renderer, const verstak::Scene3D& scene,
                      std::vector<PickableProp>* pickable = nullptr);

/// Render `scene` without a window into an image of size × devicePixelRatio pixels
/// (the returned QImage carries that ratio). Needs an X display with GLX (Xvfb will
/// do). On failure returns a null QImage and, if `error` is given, sets a translated
/// explanation: a missing display must not let VTK abort() the process.
/// Not reentrant: call it from one thread at a time.
QImage renderSceneToImage(const verstak::Scene3D& scene, QSize size, QString* error,
                          double devicePixelRatio = 1.0);
