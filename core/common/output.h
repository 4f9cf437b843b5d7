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

/// Points coloured by a scalar through a colour map, with a colour bar (e.g. measured
/// points by the magnitude of their error). Every point is a sphere that can be picked in
/// the 3D view, which then reports its label.
struct ScalarPoints3D
{
    std::string title;                          ///< colour bar title, e.g. "error, mm"
    std::vector<std::string> labels;           ///< one per point: shown next to it, reported when picked
    std::vector<std::array<double, 3>> points;
    std::vector<double> values;                ///< one per point; non-finite = no value (drawn grey)
    std::string colorMap = "green-red";        ///< "green-red" (small = green), "red-green" or "viridis"
    bool labelsShown = true;                   ///< false: labels only reported when picked (dense sets)
    /// Marker radius relative to the default one: smaller for dense sets that sit on
    /// coloured surfaces, so that the surface's colour stays readable around them.
    double markerScale = 1.0;
};

/// A filled, translucent ellipsoid (e.g. an error ellipsoid): its centre and its three
/// semi-axis vectors, already scaled as they are to be drawn.
struct Ellipsoid3D
{
    std::string name;                          ///< legend entry; empty = none
    std::array<double, 3> center{0, 0, 0};
    std::array<std::array<double, 3>, 3> semiAxes{};
    std::string color;                         ///< "#rrggbb"
    double opacity = 0.45;
};

/// A scalar field on a horizontal rectangular grid at height z (e.g. a heat map on the
/// ground), drawn as one coloured cell per node with its own colour bar.
struct ScalarGrid3D
{
    std::string title;                          ///< colour bar title
    std::vector<double> x, y;                  ///< node coordinates, increasing
    double z = 0.0;
    std::vector<double> values;                ///< row-major [iy][ix]; non-finite = no value (cell not drawn)
    std::string colorMap = "green-red";
    bool logScale = false;                     ///< colours by log10 (values must be positive)
};

/// A labelled symbol standing for an object of the scene, e.g. an instrument on its stand.
struct Glyph3D
{
    std::string label;                         ///< shown next to it, reported when picked
    std::array<double, 3> position{0, 0, 0};   ///< the glyph's working point (an instrument's axis)
    std::string shape = "tripod";              ///< "tripod": an instrument head on three legs below it
    std::string color;                         ///< "#rrggbb"
};

/// A plane that cuts meshes (a section): the part on the side its normal points to is kept.
struct SectionPlane3D
{
    std::array<double, 3> origin{0, 0, 0};
    std::array<double, 3> normal{1, 0, 0};
};

/// A triangle mesh (e.g. a machine part's surface), shaded smoothly, in one colour or
/// coloured per vertex by a scalar through a colour map with its own colour bar; vertices
/// whose value is not finite take the mesh colour. Section planes cut it open.
struct Mesh3D
{
    std::string name;                          ///< legend entry; empty = none
    std::vector<std::array<double, 3>> vertices;
    std::vector<std::array<int, 3>> triangles; ///< vertex indices
    std::string color = "#b4bcc8";             ///< "#rrggbb"
    double opacity = 1.0;
    std::vector<double> values;                ///< empty, or one per vertex
    std::string valueTitle;                    ///< colour bar title; empty = no colour bar
    std::string colorMap = "green-red";
    double valueMin = 0.0, valueMax = 0.0;     ///< colour range; equal = the values' own range
    std::vector<SectionPlane3D> sections;
};

struct Scene3D
{
    std::string id;
    std::string title;
    std::array<std::string, 3> axisLabels{"x", "y", "z"};
    std::vector<Polyline3D> polylines;
    std::vector<std::pair<std::string, std::array<double, 3>>> markers; ///< labelled points
    std::vector<ScalarPoints3D> scalarPoints;
    std::vector<Ellipsoid3D> ellipsoids;
    std::vector<ScalarGrid3D> grids;
    std::vector<Glyph3D> glyphs;
    std::vector<Mesh3D> meshes;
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
    /// Inputs that look wrong but did not stop the run (a power factor above 1): the CLI
    /// prints each as "verstak-cli: warning: …" on stderr.
    std::vector<std::string> warnings;
};

/// The first thing in `output` that must not reach a file with exit 0, described for an
/// error message, or "" if there is none: a NaN or infinity in the result (an explicit
/// null, "not defined", is fine), in a figure's series or a table cell ("nan", "inf"),
/// or text that is not UTF-8. Scenes may hold non-finite values ("no value").
std::string findInvalidOutput(const RunOutput& output);

/// Format a number for tables and reports with `digits` significant digits.
std::string formatNumber(double value, int digits = 6);

} // namespace verstak
