#include "dock/plausibility.h"

#include "common/output.h"
#include "dock/analysis.h"
#include "dock/sightings.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace verstak::dock {

namespace {

constexpr double kArcSecond = std::numbers::pi / 180.0 / 3600.0;
/// Per-point checks are tried for at most this many points (each try re-intersects a point).
constexpr std::size_t kMaxPointsDiagnosed = 12;

struct PointCheck
{
    std::size_t point = 0;
    bool measured = false;
    double ratio = 0.0;      ///< RMS angle residual / σ(δT)
    double miss = 0.0;       ///< m
    double deviation = 0.0;  ///< m, from the drawing position
    double limit = 0.0;      ///< m, the implausible deviation
    bool implausible() const
    {
        return measured && (!(ratio <= kImplausibleResidualRatio) || !(deviation <= limit));
    }
};

/// The context the rows are read in: orientations and base frames measured from them.
struct Context
{
    const Study* study = nullptr;
    std::vector<std::optional<double>> orientations;
    std::vector<Similarity> frames;
    double sigma = 0.0; ///< σ of one angle from δT, rad
};

Context contextOf(const Study& study)
{
    Context c;
    c.study = &study;
    c.orientations = circleOrientations(study);
    std::vector<std::string> ignored;
    c.frames = study.baseFrames;
    for (const auto& tie : measuredTies(study, measuredTargets(study, c.orientations), ignored))
        c.frames[static_cast<std::size_t>(tie.base)] = tie.transform;
    c.sigma = std::sqrt(ErrorSource{"", study.errors.angle, study.errors.angleDistribution}.variance());
    return c;
}

/// The used sightings of characteristic point i, as its rows in `study` say.
std::vector<Sighting> sightingsOf(const Context& c, std::size_t i)
{
    const Study& study = *c.study;
    std::vector<Sighting> list;
    for (std::size_t r = 0; r < study.measured.size(); ++r)
    {
        const MeasuredAngle& row = study.measured[r];
        if (row.point != study.points[i].name)
            continue;
        const std::size_t k = findStationIndex(study, row.station);
        const auto& subset = study.points[i].stations;
        if (std::find(subset.begin(), subset.end(), k) != subset.end())
            list.push_back({k, r, orientedAngles(row, c.orientations[k])});
    }
    return list;
}

PointCheck checkPoint(const Context& c, std::size_t i, const std::vector<Sighting>& sightings)
{
    const Study& study = *c.study;
    PointCheck check;
    check.point = i;
    if (sightings.size() < 2)
        return check;
    check.measured = true;
    const Vec3 nominal = toDock(study.pose, study.points[i].drawing);
    std::vector<Vec3> stations;
    for (const auto& s : sightings)
        stations.push_back(stationInDock(study, s.station));
    Vec3 stationVariance = Vec3::Zero();
    if (study.approach == Approach::Network)
        for (int a = 0; a < 3; ++a)
            stationVariance(a) = ErrorSource{"", study.errors.station(a), study.errors.stationDistribution}.variance();
    const Mat3 expected = intersectionCovariance(stations, nominal, c.sigma * c.sigma, stationVariance);
    check.limit = std::max(kImplausibleDeviation, 50.0 * std::sqrt(std::max(0.0, expected.trace())));
    const auto solution = minimumDistancePoint(study, sightings, RayWeighting::Equal);
    if (!solution)
    {
        check.ratio = std::numeric_limits<double>::infinity();
        check.deviation = std::numeric_limits<double>::infinity();
        return check;
    }
    check.miss = solution->miss;
    const double refraction = study.solution.refraction.coefficient();
    double squares = 0.0;
    for (const auto& s : sightings)
    {
        const Vec3 d = solution->point - study.stations[s.station].position;
        const double rho = std::hypot(d.x(), d.y());
        const double dA = wrapAngle(std::atan2(d.y(), d.x()) - s.angles.azimuth);
        const double dPhi = std::atan2(d.z() - refraction * rho * rho, rho) - s.angles.elevation;
        squares += dA * dA + dPhi * dPhi;
    }
    const double rms = std::sqrt(squares / (2.0 * static_cast<double>(sightings.size())));
    check.ratio = c.sigma > 0.0 ? rms / c.sigma : 0.0;
    const auto base = static_cast<std::size_t>(study.points[i].base);
    const Vec3 dock = base == 0 ? solution->point : c.frames[base].apply(solution->point);
    check.deviation = (dock - nominal).norm();
    return check;
}

struct Verdict
{
    std::vector<PointCheck> points;
    int implausible = 0;
    double badness = 0.0; ///< Σ log of how far beyond the limits: ranks variants with equal counts
};

Verdict judge(const Study& study)
{
    const Context c = contextOf(study);
    Verdict v;
    for (std::size_t i = 0; i < study.points.size(); ++i)
    {
        const PointCheck check = checkPoint(c, i, sightingsOf(c, i));
        if (check.implausible())
        {
            ++v.implausible;
            v.badness += std::log(std::max(1.0, check.ratio / kImplausibleResidualRatio)) +
                         std::log(std::max(1.0, check.deviation / check.limit));
        }
        v.points.push_back(check);
    }
    return v;
}

std::string describe(const Study& study, const PointCheck& check)
{
    std::string text;
    if (!(check.ratio <= kImplausibleResidualRatio))
        text = "its lines of sight miss each other by " + formatNumber(check.miss, 3) + " m, residuals " +
               formatNumber(check.ratio, 3) + "× what δT = " + formatNumber(study.errors.angle / kArcSecond, 3) +
               "″ predicts";
    if (!(check.deviation <= check.limit))
        text += (text.empty() ? "" : "; ") + std::string("it lands ") + formatNumber(check.deviation, 4) +
                " m from its drawing position";
    return text;
}

/// A variant of the whole file: every row read another way. False if a row cannot be read so.
using Reading = std::function<bool(MeasuredAngle&)>;

bool toggleHorizontal(MeasuredAngle& row)
{
    if (row.horizontalKind == HorizontalKind::Circle)
        return false;
    row.horizontalKind = row.horizontalKind == HorizontalKind::Azimuth ? HorizontalKind::SurveyAzimuth
                                                                        : HorizontalKind::Azimuth;
    row.angles.azimuth = toAzimuth(row.horizontal, row.horizontalKind);
    return true;
}

bool toggleVertical(MeasuredAngle& row)
{
    row.verticalKind = row.verticalKind == VerticalKind::Elevation ? VerticalKind::Zenith : VerticalKind::Elevation;
    const double pi = std::numbers::pi;
    if (row.verticalKind == VerticalKind::Zenith ? (row.vertical < 0.0 || row.vertical > pi)
                                                 : std::abs(row.vertical) > pi / 2.0)
        return false;
    row.angles.elevation = toElevation(row.vertical, row.verticalKind);
    return true;
}

bool rescale(MeasuredAngle& row, double factor)
{
    row.horizontal *= factor;
    row.vertical *= factor;
    row.angles = {toAzimuth(row.horizontal, row.horizontalKind), toElevation(row.vertical, row.verticalKind)};
    if (row.horizontalKind == HorizontalKind::Circle)
        row.angles.azimuth = row.horizontal;
    return true;
}

struct Variant
{
    std::string cause;
    Reading reading;
};

std::vector<Variant> fileVariants(const Study& study)
{
    const AngleFormat& f = study.measuredFormat;
    const bool survey = std::any_of(study.measured.begin(), study.measured.end(), [](const MeasuredAngle& r) {
        return r.horizontalKind == HorizontalKind::SurveyAzimuth;
    });
    const bool zenith = std::any_of(study.measured.begin(), study.measured.end(), [](const MeasuredAngle& r) {
        return r.verticalKind == VerticalKind::Zenith;
    });
    const std::string horizontal =
        survey ? "the horizontal angles look like the workbench's A (from +x towards +y, counter-clockwise), not "
                 "surveying azimuths: import them as A"
               : "the horizontal angles look like surveying azimuths (from north = +y, clockwise): import them as "
                 "azimuth (A = 90° − α)";
    const std::string vertical = zenith ? "the vertical angles look like elevations above the horizon, not zenith "
                                          "angles: import them as phi"
                                        : "the vertical angles look like zenith angles: import them as zenith "
                                          "(φ = 90° − z)";
    const bool gon = f.horizontalUnit == AngleUnit::Gon;
    std::vector<Variant> variants = {
        {horizontal, toggleHorizontal},
        {vertical, toggleVertical},
        {horizontal + "; and " + vertical, [](MeasuredAngle& r) { return toggleHorizontal(r) && toggleVertical(r); }},
        {gon ? "the angles look like degrees read as gon: import them with the unit deg"
             : "the angles look like gon read as degrees: import them with the unit gon",
         [gon](MeasuredAngle& r) { return rescale(r, gon ? 10.0 / 9.0 : 0.9); }},
    };
    return variants;
}

std::string lineOf(const Study& study, std::size_t row)
{
    return "line " + std::to_string(study.measured[row].line);
}

/// The usual mistakes in the rows of one point; the first that makes it plausible. Each
/// try edits `study` (a working copy) and puts it back.
std::string pointCause(Study& study, std::size_t i)
{
    const Context c = contextOf(study);
    const std::vector<Sighting> own = sightingsOf(c, i);
    auto plausible = [&](std::size_t point) { return !checkPoint(c, point, sightingsOf(c, point)).implausible(); };
    auto& rows = study.measured;
    // The station names of two of its rows swapped.
    for (std::size_t a = 0; a < own.size(); ++a)
        for (std::size_t b = a + 1; b < own.size(); ++b)
        {
            std::swap(rows[own[a].row].station, rows[own[b].row].station);
            const bool fits = plausible(i);
            std::swap(rows[own[a].row].station, rows[own[b].row].station);
            if (fits)
                return lineOf(study, own[a].row) + " and " + lineOf(study, own[b].row) +
                       ": the station names look swapped (" + rows[own[a].row].station + " ↔ " +
                       rows[own[b].row].station + ")";
        }
    // Its row from a station swapped with another point's row from that station.
    for (const auto& s : own)
        for (std::size_t r = 0; r < rows.size(); ++r)
        {
            const std::size_t q = findPointIndex(study, rows[r].point);
            if (r == s.row || q == kNone || q == i || rows[r].station != rows[s.row].station)
                continue;
            std::swap(rows[s.row].point, rows[r].point);
            const bool fits = plausible(i) && plausible(q);
            std::swap(rows[s.row].point, rows[r].point);
            if (fits)
                return lineOf(study, s.row) + " and " + lineOf(study, r) + " look swapped: the angles of " +
                       study.points[i].name + " and " + rows[r].point + " from " + rows[r].station;
        }
    // A row read at another station of its base.
    for (const auto& s : own)
        for (std::size_t k = 0; k < study.stations.size(); ++k)
        {
            if (study.stations[k].base != study.points[i].base ||
                std::any_of(own.begin(), own.end(), [&](const Sighting& o) { return o.station == k; }))
                continue;
            const std::string read = rows[s.row].station;
            rows[s.row].station = study.stations[k].name;
            study.points[i].stations.push_back(k);
            const bool fits = plausible(i);
            study.points[i].stations.pop_back();
            rows[s.row].station = read;
            if (fits)
                return lineOf(study, s.row) + ": the angles fit station " + study.stations[k].name + ", not " + read;
        }
    return {};
}

} // namespace

std::vector<PlausibilityIssue> checkPlausibility(const Study& study)
{
    std::vector<PlausibilityIssue> issues;
    if (study.measured.empty())
        return issues;
    const Verdict original = judge(study);
    if (original.implausible == 0)
        return issues;

    // A mistake in how the whole file was read explains most points at once.
    Study best = study;
    Verdict bestVerdict = original;
    std::string fileCause;
    for (const Variant& variant : fileVariants(study))
    {
        Study candidate = study;
        if (!std::all_of(candidate.measured.begin(), candidate.measured.end(), variant.reading))
            continue;
        const Verdict verdict = judge(candidate);
        if (verdict.implausible < bestVerdict.implausible ||
            (verdict.implausible == bestVerdict.implausible && verdict.implausible < original.implausible &&
             verdict.badness < bestVerdict.badness))
        {
            best = std::move(candidate);
            bestVerdict = verdict;
            fileCause = variant.cause;
        }
    }
    // Only a clear improvement counts: at most half the implausible points left.
    if (!fileCause.empty() && 2 * bestVerdict.implausible > original.implausible)
    {
        best = study;
        bestVerdict = original;
        fileCause.clear();
    }
    std::vector<std::string> names;
    for (const auto& check : original.points)
        if (check.implausible())
            names.push_back(study.points[check.point].name);
    if (!fileCause.empty())
    {
        std::string list;
        for (const auto& name : names)
            list += (list.empty() ? "" : ", ") + name;
        const PointCheck& worst = *std::max_element(original.points.begin(), original.points.end(),
                                                    [](const PointCheck& a, const PointCheck& b) {
                                                        return a.implausible() < b.implausible() ||
                                                               (a.implausible() == b.implausible() && a.ratio < b.ratio);
                                                    });
        issues.push_back({"", std::to_string(original.implausible) + " of " + std::to_string(study.points.size()) +
                                  " points are implausible (" + list + "); e.g. " + study.points[worst.point].name +
                                  ": " + describe(study, worst),
                          fileCause});
    }
    std::size_t diagnosed = 0;
    for (const auto& check : bestVerdict.points)
    {
        if (!check.implausible())
            continue;
        std::string cause;
        if (diagnosed++ < kMaxPointsDiagnosed)
            cause = pointCause(best, check.point);
        issues.push_back({study.points[check.point].name, describe(study, check), cause});
    }
    return issues;
}

} // namespace verstak::dock
