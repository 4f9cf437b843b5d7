// SPDX-License-Identifier: GPL-3.0-or-later
//
// PlotView scenes for the image-baseline tests. The data are closed-form (no randomness),
// and PlotView uses pixel-sized DejaVu Sans fonts, so a rendering depends only on the size
// and the device pixel ratio.
#include "image_scenes.h"

#include "PlotView.h"

#include <cmath>

namespace {

using verstak::Figure;
using verstak::Series;

// A named series (aggregate init with designators would trip -Wmissing-field-initializers).
Series makeSeries(std::string name, std::vector<double> x = {}, std::vector<double> y = {})
{
    Series series;
    series.name = std::move(name);
    series.x = std::move(x);
    series.y = std::move(y);
    return series;
}

QImage render(const Figure& figure, QSize size, double devicePixelRatio, int hiddenSeries = -1)
{
    verstak::PlotView view;
    view.setFigure(figure);
    if (hiddenSeries >= 0)
        view.setSeriesVisible(hiddenSeries, false);
    return view.renderImage(size, devicePixelRatio);
}

// Damped oscillator x(t) = e^{-0.25 t} cos(2t) and its velocity: a legend, a dashed series.
Figure twoSeries()
{
    Figure figure;
    figure.id = "two_series";
    figure.title = "Damped oscillator";
    figure.xLabel = "t [s]";
    figure.yLabel = "state";
    Series position = makeSeries("x(t)");
    Series velocity = makeSeries("v(t)");
    velocity.dashed = true;
    for (int i = 0; i <= 600; ++i) {
        const double t = 12.0 * i / 600;
        const double decay = std::exp(-0.25 * t);
        position.x.push_back(t);
        position.y.push_back(decay * std::cos(2 * t));
        velocity.x.push_back(t);
        velocity.y.push_back(decay * (-0.25 * std::cos(2 * t) - 2 * std::sin(2 * t)));
    }
    figure.series = {position, velocity};
    return figure;
}

// The same oscillator as a phase portrait: a spiral drawn in order (x not monotonic),
// equal aspect, and the start point as a marker.
Figure phasePortrait()
{
    Figure figure;
    figure.id = "phase_portrait";
    figure.title = "Phase portrait";
    figure.xLabel = "position x";
    figure.yLabel = "velocity v / 2";
    figure.equalAspect = true;
    Series trajectory = makeSeries("trajectory");
    for (int i = 0; i <= 1500; ++i) {
        const double t = 15.0 * i / 1500;
        const double decay = std::exp(-0.2 * t);
        trajectory.x.push_back(decay * std::cos(2 * t));
        trajectory.y.push_back(decay * (-0.1 * std::cos(2 * t) - std::sin(2 * t)));
    }
    Series start = makeSeries("start", {trajectory.x.front()}, {trajectory.y.front()});
    start.color = "#d62728";
    start.markers = true;
    figure.series = {trajectory, start};
    return figure;
}

// Convergence of two iterations on a logarithmic y axis: line + markers.
Figure logY()
{
    Figure figure;
    figure.id = "convergence";
    figure.title = "Residual convergence";
    figure.xLabel = "iteration";
    figure.yLabel = "residual";
    figure.logY = true;
    Series newton = makeSeries("Newton");
    Series newtonPoints; // unnamed: no legend entry
    newtonPoints.color = "#1f77b4";
    newtonPoints.markers = true;
    Series fixedPoint = makeSeries("fixed point");
    fixedPoint.dashed = true;
    double residual = 0.3; // quadratic convergence: r ← 3 r²
    for (int k = 0; k <= 8; ++k) {
        newton.x.push_back(k);
        newton.y.push_back(residual);
        residual = std::max(3.0 * residual * residual, 1e-15);
    }
    newtonPoints.x = newton.x;
    newtonPoints.y = newton.y;
    for (int k = 0; k <= 30; ++k) { // linear convergence
        fixedPoint.x.push_back(k);
        fixedPoint.y.push_back(0.8 * std::pow(0.4, k));
    }
    figure.series = {newton, newtonPoints, fixedPoint};
    return figure;
}

// Scattered measurements with a fitted line; a third series is hidden (grey legend entry).
Figure markersWithHiddenSeries()
{
    Figure figure;
    figure.id = "fit";
    figure.title = "Measured vs. model";
    figure.xLabel = "load [kN]";
    figure.yLabel = "deflection [mm]";
    Series measured = makeSeries("measured");
    measured.markers = true;
    Series model = makeSeries("linear model");
    Series quadratic = makeSeries("quadratic model");
    quadratic.dashed = true;
    for (int i = 0; i < 40; ++i) {
        const double load = 0.5 + i * 0.25;
        measured.x.push_back(load);
        measured.y.push_back(1.8 * load + 0.6 * std::sin(1.7 * i) + 0.02 * load * load);
    }
    for (double load : {0.0, 11.0}) {
        model.x.push_back(load);
        model.y.push_back(1.85 * load);
    }
    for (int i = 0; i <= 50; ++i) {
        const double load = 11.0 * i / 50;
        quadratic.x.push_back(load);
        quadratic.y.push_back(1.8 * load + 0.02 * load * load);
    }
    figure.series = {measured, model, quadratic};
    return figure;
}

const ImageSceneRegistrar twoSeriesScene("plot_two_series",
                                         [](QSize size, double dpr) { return render(twoSeries(), size, dpr); });
const ImageSceneRegistrar phasePortraitScene("plot_phase_portrait",
                                             [](QSize size, double dpr) { return render(phasePortrait(), size, dpr); });
const ImageSceneRegistrar logYScene("plot_log_y", [](QSize size, double dpr) { return render(logY(), size, dpr); });
const ImageSceneRegistrar markersScene("plot_markers_hidden_series", [](QSize size, double dpr) {
    return render(markersWithHiddenSeries(), size, dpr, 2);
});

} // namespace
