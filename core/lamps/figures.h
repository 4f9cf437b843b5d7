// Figures and tables of lamp analyses, built once and shown, exported or reported by the
// same code in the GUI and the CLI. No figure ever carries a non-finite value: the
// builders throw NumericError naming the figure and series instead.
#pragma once

#include "common/output.h"
#include "lamps/analysis.h"

#include <vector>

namespace verstak::lamps {

/// "spectrum": each lamp normalised to its peak, with the CIE 1931 x̄ ȳ z̄ (scaled by
/// 1/max z̄ so that all lie in [0, 1]) dashed behind them. Each lamp's legend entry
/// carries its band photon shares ("· B 19 % G 50 % R 29 % FR 2 %"); the tab shades the
/// bands behind the spectrum figures (photonBands()).
Figure spectrumFigure(const std::vector<const LampAnalysis*>& lamps);

/// True when at least one lamp has an absolute spectrum (W/nm), so the two figures below
/// have something to show.
bool anyAbsolute(const std::vector<const LampAnalysis*>& lamps);
/// "spectrum_absolute": spectral radiant flux Φe,λ in W/nm of the absolute lamps.
Figure absoluteSpectrumFigure(const std::vector<const LampAnalysis*>& lamps);
/// "photon_spectrum": spectral photon flux in µmol s⁻¹ nm⁻¹ of the absolute lamps.
Figure photonSpectrumFigure(const std::vector<const LampAnalysis*>& lamps);

/// "photosynthetic": PPF, the band shares, µmol/J, PPFD per klx, next to the luminous flux,
/// efficacy and Ra (the band fluxes in µmol/s are in result.json and the summary).
Table photonTable(const std::vector<const LampAnalysis*>& lamps);

/// "cri_bars": R1…R14 as bars (one outline polyline per lamp, grouped side by side) with
/// the values as markers on top.
Figure criBarsFigure(const std::vector<const LampAnalysis*>& lamps);

/// "chromaticity": CIE 1931 (x, y) with the spectral locus closed by the purple line, the
/// Planckian locus 1000–20000 K, isotemperature lines (Duv ±0.05) at 2000…20000 K, the
/// white point, each lamp and its dominant-wavelength line; equal aspect.
Figure chromaticityFigure(const std::vector<const LampAnalysis*>& lamps);

/// "tm30_cvg" (or `id`): TM-30 colour vector graphic, the reference unit circle and each
/// lamp's test polygon of the 16 hue bins.
Figure colourVectorFigure(const std::vector<const LampAnalysis*>& lamps, const std::string& id = "tm30_cvg");

Table summaryTable(const LampAnalysis& lamp);                        ///< "summary"
Table rValuesTable(const std::vector<const LampAnalysis*>& lamps);   ///< "r_values"
Table tm30BinsTable(const LampAnalysis& lamp, const std::string& id = "tm30_bins");
Table testColoursTable(const std::vector<const LampAnalysis*>& lamps); ///< "test_colours"
Table spectrumDataTable(const LampAnalysis& lamp, const std::string& id = "spectrum_data"); ///< CSV only

/// Throws NumericError naming the figure and series if any value is not finite.
void requireFinite(const Figure& figure);

/// Display name of a lamp analysis (its spectrum's name, or "lamp").
std::string lampLabel(const LampAnalysis& lamp);

} // namespace verstak::lamps
