// The blue, green, red and far-red photon bands (core photonBands()) shaded behind the
// Lamps tab's spectrum plots, each labelled at its foot, so the eye reads a lamp's photon
// budget off the spectrum. Drawn as QCustomPlot items on a layer of their own below the
// grid; exports of the plot from the tab include them.
#pragma once

namespace verstak {
class PlotView;
}

/// Replace the plot's band shading (if any) by the four bands; replots.
void shadePhotonBands(verstak::PlotView* plot);
