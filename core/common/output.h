// What a core run hands to the outside world, Qt-free and domain-neutral.
//
// A Figure is built once from a result and is then shown (PlotView), exported
// (PNG/SVG/PDF/CSV) or put into a report by the same code in the GUI and the CLI.
// A Scene3D is the same idea for the VTK views. Tables go to the GUI, the report and CSV.
#pragma once

#include "io/json.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace verstak {

struct Series
{
    std::string name;
    std::vector<double> x;
    std::vector<double> y;
    std::string color;        ///< "#rrggbb"; empty = the palette's next colour
    bool dashed = false;
    bool markers = false;     ///< draw points only (scatter) instead of a line
};

struct Figure
{
    std::string id;           ///< file stem for exports, e.g. "x_t"
    std::string title;
    std::string xLabel;
    std::string yLabel;
    std::vector<Series> series;
    bool equalAspect = false; ///< phase portraits, chromaticity diagrams
    bool logY = false;
};

struct Polyline3D
{
    std::string name;
    std::vector<std::array<double, 3>> points;
    std::string color;        ///< "#rrggbb"
    double width = 2.0;
};

struct Scene3D
{
    std::string id;
    std::string title;
    std::array<std::string, 3> axisLabels{"x", "y", "z"};
    std::vector<Polyline3D> polylines;
    std::vector<std::pair<std::string, std::array<double, 3>>> markers; ///< labelled points
};

struct Table
{
    std::string id;           ///< file stem for CSV export
    std::string title;
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
    bool inReport = true;     ///< false for bulk data tables that only go to CSV
};

/// Everything a run produced: result.json plus the views of it.
struct RunOutput
{
    std::string title;                                            ///< report title
    std::vector<std::pair<std::string, std::string>> parameters;  ///< study parameters for the report
    Json result;                                                  ///< written as result.json
    std::vector<Figure> figures;
    std::vector<Scene3D> scenes;
    std::vector<Table> tables;
};

/// Format a number for tables and reports with `digits` significant digits.
std::string formatNumber(double value, int digits = 6);

} // namespace verstak
