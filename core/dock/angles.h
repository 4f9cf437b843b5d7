// Field conventions of measured angles and their CSV import.
//
// Horizontal angles come as the workbench's azimuth A (from the +x axis towards +y,
// counter-clockwise seen from above), as a surveying azimuth α (from north = +y,
// clockwise: A = 90° − α) or as raw horizontal-circle readings Hz (clockwise, zero
// anywhere: A = ω − Hz with ω the station's orientation unknown, solved from a backsight
// to a known point). Vertical angles come as the elevation φ above the horizon or as the
// zenith angle z (φ = 90° − z). Units: decimal degrees, degrees-minutes-seconds
// (43°49'53.63" or 43 49 53.63, recognised by their form) or gon (400 to the circle).
#pragma once

#include "dock/geometry.h"

#include <string>
#include <vector>

namespace verstak::dock {

enum class HorizontalKind
{
    Azimuth,       ///< A: from +x towards +y
    SurveyAzimuth, ///< α: from north (+y) clockwise
    Circle,        ///< Hz: raw circle reading, clockwise, orientation unknown
};

enum class VerticalKind
{
    Elevation, ///< φ: up from the horizon
    Zenith,    ///< z: down from the zenith
};

enum class AngleUnit
{
    Degree, ///< decimal degrees, or DMS written as such
    Gon,
};

/// How the angle columns of a file are to be read when it has no header (a header names
/// each column's quantity and unit: "hz_gon", "zenith_dms", "A_deg", …).
struct AngleFormat
{
    HorizontalKind horizontal = HorizontalKind::Azimuth;
    VerticalKind vertical = VerticalKind::Elevation;
    AngleUnit horizontalUnit = AngleUnit::Degree;
    AngleUnit verticalUnit = AngleUnit::Degree;
};

/// One measured-angle record as read: point (characteristic, common, or for a backsight a
/// station or common point), station, the horizontal and vertical value in radians of the
/// quantity they were given as, and the line for messages.
struct MeasuredAngle
{
    std::string point;
    std::string station;
    double horizontal = 0.0;
    double vertical = 0.0;
    HorizontalKind horizontalKind = HorizontalKind::Azimuth;
    VerticalKind verticalKind = VerticalKind::Elevation;
    int line = 0;
    /// The workbench's A and φ (rad). For circle readings A is known only once the
    /// station is oriented (orientedAngles()); here it is the reading itself.
    SightAngles angles;
};

/// Convert the horizontal value of a reading given its kind to the workbench's azimuth A;
/// `orientation` is ω for circle readings (ignored otherwise).
double toAzimuth(double value, HorizontalKind kind, double orientation = 0.0);
double toElevation(double value, VerticalKind kind);
/// The other way: the value of the workbench's A as `kind` (surveying azimuth and circle
/// reading in [0, 2π)).
double fromAzimuth(double azimuth, HorizontalKind kind, double orientation = 0.0);
/// Wrap an angle into (−π, π].
double wrapAngle(double angle);

/// More rows than any block needs (points × stations); bounds the memory of a wrong file.
inline constexpr std::size_t kMaxMeasuredAngles = 100000;

/// Parse one angle cell into radians: decimal (a decimal comma if `decimalComma`), or
/// D M S / D°M'S" when the unit is degrees. Throws InputError("<where>", …) naming
/// `column` and the value.
double parseAngle(const std::string& text, AngleUnit unit, bool decimalComma, const std::string& where,
                  const std::string& column);

/// Degrees-minutes-seconds text of an angle in radians, e.g. "43°49′53.63″".
std::string formatDms(double radians, int secondDecimals = 2);

std::string horizontalKindId(HorizontalKind kind);
std::string verticalKindId(VerticalKind kind);
std::string unitId(AngleUnit unit);

/// Read measured angles: rows "point, station, horizontal, vertical" separated by ',', ';'
/// or tab (the first row decides; with ';' or tab a decimal comma is accepted), '#'
/// comments and blank lines skipped, a UTF-8 BOM ignored. An optional header row names
/// the columns in any order: point, station, one horizontal column (A, azimuth or hz) and
/// one vertical (phi, elevation, zenith or v), each with an optional unit suffix _deg,
/// _dms or _gon (A_deg, hz_gon, zenith_dms). Without a header the columns are in that
/// order and read as `format` says. InputError names "<source>:<line>" and the column.
std::vector<MeasuredAngle> parseMeasuredAnglesCsv(const std::string& text, const std::string& source,
                                                  const AngleFormat& format = {});

} // namespace verstak::dock
