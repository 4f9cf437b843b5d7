// The pieces of a Dock RunOutput (result.json, tables, figures, the 3D scene), built
// from a run's Result by output*.cpp; makeRunOutput() puts them together.
#pragma once

#include "common/output.h"
#include "dock/run.h"

#include <numbers>
#include <string>

namespace verstak::dock::output {

inline constexpr double kDegree = std::numbers::pi / 180.0;
inline constexpr double kArcSecond = kDegree / 3600.0;
inline constexpr double kEllipsoidScale95 = 2.7954834829151074; // √χ²₃(0.95): the 95 % ellipsoid in 1σ units
/// What tables and reports show where a point has no measurement.
inline constexpr const char* kNotMeasured = "not measured";

Json vec(const Vec3& v, double scale = 1.0);
Json mat(const Mat3& m, double scale = 1.0);
/// Metres as millimetres with `digits` significant digits.
std::string mm(double metres, int digits = 4);
/// A coordinate in metres with 0.1 mm kept whatever its size (grid eastings of 150 000 m).
std::string metres(double value);
/// "x, y, z" with metres().
std::string metresTriple(const Vec3& v);

std::string observationKindId(ObservationKind kind);
/// "horizontal angle of P3 from T2 (line 7)", "the given x of station T1".
std::string observationName(const Study& study, const AdjustedObservation& o);

/// The study as a run saw it: base frames from the result.
Study effectiveStudy(const Study& study, const Result& result);

Json resultJson(const Study& study, const Result& result);
std::vector<Table> tables(const Study& study, const Result& result);
std::vector<Figure> figures(const Study& study, const Result& result);
/// The 3D scene is drawn about this origin when the coordinates are grid-sized (single-
/// precision graphics would lose the millimetres): a round point near the stations.
Vec3 sceneOrigin(const Study& study);
Scene3D scene(const Study& study, const Result& result);

} // namespace verstak::dock::output
