// SPDX-License-Identifier: GPL-3.0-or-later
//
// Image scenes for the 3D renderer (SceneRenderer): rendered headless through
// renderSceneToImage(), exactly as the CLI writes 3D figures. The data is generated
// here with a fixed-step integrator so every run produces the same geometry.
#include "image_scenes.h"

#include "SceneRenderer.h"

#include <QtGlobal>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace {

using Point = std::array<double, 3>;

// Lorenz system (σ = 10, ρ = 28, β = 8/3), classic RK4 with a fixed step.
std::vector<Point> lorenzTrajectory(Point state, int steps, double dt)
{
    auto rhs = [](const Point& p) -> Point {
        return {10.0 * (p[1] - p[0]), p[0] * (28.0 - p[2]) - p[1], p[0] * p[1] - 8.0 / 3.0 * p[2]};
    };
    auto axpy = [](const Point& p, double a, const Point& k) -> Point {
        return {p[0] + a * k[0], p[1] + a * k[1], p[2] + a * k[2]};
    };
    std::vector<Point> points;
    points.reserve(static_cast<std::size_t>(steps) + 1);
    points.push_back(state);
    for (int i = 0; i < steps; ++i) {
        const Point k1 = rhs(state);
        const Point k2 = rhs(axpy(state, dt / 2, k1));
        const Point k3 = rhs(axpy(state, dt / 2, k2));
        const Point k4 = rhs(axpy(state, dt, k3));
        for (int c = 0; c < 3; ++c)
            state[c] += dt / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
        points.push_back(state);
    }
    return points;
}

verstak::Scene3D lorenzScene()
{
    verstak::Scene3D scene;
    scene.id = "lorenz";
    scene.title = "Lorenz attractor, ρ = 28";
    scene.axisLabels = {"x", "y", "z"};
    // Two nearby starts: they separate on the attractor, which is the point of the plot.
    scene.polylines.push_back({"trajectory A", lorenzTrajectory({1.0, 1.0, 1.0}, 3000, 0.01), "#1f77b4", 2.0});
    scene.polylines.push_back({"trajectory B", lorenzTrajectory({1.0, 1.0, 1.001}, 3000, 0.01), "#d62728", 2.0});
    const double c = std::sqrt(8.0 / 3.0 * 27.0);
    scene.markers.push_back({"C+", {c, c, 27.0}});
    scene.markers.push_back({"C−", {-c, -c, 27.0}});
    scene.markers.push_back({"start", {1.0, 1.0, 1.0}});
    return scene;
}

verstak::Scene3D helixScene()
{
    verstak::Scene3D scene;
    scene.id = "helix";
    scene.title = "Helix and conical spiral";
    scene.axisLabels = {"x, m", "y, m", "θ, rad"};
    verstak::Polyline3D helix{"helix r = 3", {}, "#2ca02c", 2.5};
    verstak::Polyline3D spiral{"spiral r = 3θ/4π", {}, "#ff7f0e", 2.0};
    const int samples = 800;
    for (int i = 0; i <= samples; ++i) {
        const double theta = 4.0 * std::numbers::pi * i / samples;
        helix.points.push_back({3.0 * std::cos(theta), 3.0 * std::sin(theta), theta});
        const double r = 3.0 * theta / (4.0 * std::numbers::pi);
        spiral.points.push_back({r * std::cos(theta + std::numbers::pi), r * std::sin(theta + std::numbers::pi), theta});
    }
    scene.polylines = {helix, spiral};
    scene.markers.push_back({"θ = 0", {3.0, 0.0, 0.0}});
    scene.markers.push_back({"θ = 4π", {3.0, 0.0, 4.0 * std::numbers::pi}});
    return scene;
}

QImage renderOrWarn(const verstak::Scene3D& scene, QSize size, double devicePixelRatio)
{
    QString error;
    QImage image = renderSceneToImage(scene, size, &error, devicePixelRatio);
    if (image.isNull())
        qWarning("scene %s: %s", scene.id.c_str(), qPrintable(error));
    return image;
}

const ImageSceneRegistrar lorenzRegistrar("vtk_phase3d", [](QSize size, double devicePixelRatio) {
    return renderOrWarn(lorenzScene(), size, devicePixelRatio);
});
const ImageSceneRegistrar helixRegistrar("vtk_helix", [](QSize size, double devicePixelRatio) {
    return renderOrWarn(helixScene(), size, devicePixelRatio);
});

} // namespace
