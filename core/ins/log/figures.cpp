// Figures and tables of a study on recorded logs: the track with the outages, the error
// growth in each outage per estimator, innovations with ±3√S, the position ±3σ, the NIS
// with its χ² band, and the outage and cost tables.
#include "ins/figures.h"

#include "ins/earth.h"

#include <cmath>

namespace verstak::ins {

namespace {

std::string lengthLabel(double seconds)
{
    return formatNumber(seconds, 4) + " s";
}

} // namespace

RunOutput makeLogRunOutput(const Study& study, const Json& result)
{
    RunOutput out;
    out.title = study.name.empty() ? "INS on a recorded log" : study.name;
    out.result = result;
    const LogStudy& log = *study.log;
    const Json& imu = result.at("imu");
    const Json& gnss = result.at("gnss");
    const Json& estimators = result.at("estimators");
    const Json& outages = result.at("outages");
    std::string lengths;
    for (const auto& o : outages)
        lengths += (lengths.empty() ? "" : ", ") + lengthLabel(o.at("length_s").get<double>());
    out.parameters = {
        {"IMU log", imu.at("file").get<std::string>() + ": " + std::to_string(imu.at("samples").get<int>()) +
                        " samples, " + formatNumber(imu.at("rate_hz").get<double>(), 4) + " Hz, " +
                        formatNumber(imu.at("duration_s").get<double>(), 5) + " s"},
        {"GNSS solution", gnss.at("file").get<std::string>() + ": " + std::to_string(gnss.at("fixes").get<int>()) +
                              " fixes (" + std::to_string(gnss.at("fixed").get<int>()) + " fixed, " +
                              std::to_string(gnss.at("float").get<int>()) + " float)"},
        {"alignment", "levelling over " + formatNumber(log.alignment.staticSeconds) + " s at rest, heading " +
                          formatNumber(result.at("initial_heading_deg").get<double>(), 4) + "° (" +
                          (log.alignment.heading == HeadingAlignment::GnssVelocity ? "fitted to the GNSS velocity"
                           : log.alignment.heading == HeadingAlignment::Given      ? "given"
                                                                                   : "gyrocompassing") +
                          ")"},
        {"GNSS outages", "from " + formatNumber(log.outageStart) + " s, lengths " + lengths},
        {"estimators", "KF/AKF open loop, NKF/NAKF closed loop (errors fed back)"}};

    const Json& track = result.at("gnss_track");
    const std::vector<double> gnssEast = numbers(track.at("east_m")), gnssNorth = numbers(track.at("north_m")),
                              gnssTime = numbers(track.at("time_s"));
    // The track: GNSS, the first closed-loop estimator (else the first) aided, and its
    // free-inertial solution in each outage.
    {
        std::size_t shown = 0;
        for (std::size_t e = estimators.size(); e-- > 0;)
            if (estimators[e].at("loop") == "closed")
                shown = e;
        const Json& est = estimators[shown];
        const std::string label = est.at("label");
        Figure f{"log_track", "Track: GNSS, " + label + " aided, and " + label + " through each outage (dashed)",
                 "east, m", "north, m", {}, true, false};
        f.series.push_back({"GNSS", gnssEast, gnssNorth, "#888888", false, true});
        // The GNSS fixes cut out by the longest outage, under the solutions.
        const double start = outages.empty() ? 0.0 : outages.back().at("start_s").get<double>();
        const double end = outages.empty() ? 0.0 : outages.back().at("end_s").get<double>();
        Series cut{"GNSS cut out (longest outage)", {}, {}, "#d62728", false, false};
        for (std::size_t i = 0; i < gnssTime.size(); ++i)
            if (gnssTime[i] >= start && gnssTime[i] < end)
            {
                cut.x.push_back(gnssEast[i]);
                cut.y.push_back(gnssNorth[i]);
            }
        if (!cut.x.empty())
            f.series.push_back(std::move(cut));
        f.series.push_back({label + " aided", numbers(est.at("aided").at("east_m")),
                            numbers(est.at("aided").at("north_m")), "#1f77b4", false, false});
        for (std::size_t o = 0; o < outages.size(); ++o)
        {
            const Json& run = est.at("outages")[o];
            f.series.push_back({label + ", outage " + lengthLabel(outages[o].at("length_s").get<double>()),
                                numbers(run.at("east_m")), numbers(run.at("north_m")), colour(o + 2), true, false});
        }
        out.figures.push_back(std::move(f));
    }
    // Error growth in each outage.
    for (std::size_t o = 0; o < outages.size(); ++o)
    {
        const double length = outages[o].at("length_s").get<double>();
        Figure f{"log_outage_" + formatNumber(length, 4) + "s",
                 "Horizontal position error against GNSS in the " + lengthLabel(length) + " outage",
                 "t, s", "error, m", {}, false, false};
        for (std::size_t e = 0; e < estimators.size(); ++e)
        {
            const Json& run = estimators[e].at("outages")[o];
            f.series.push_back({estimators[e].at("label").get<std::string>(), numbers(run.at("time_s")),
                                numbers(run.at("position_error_m")), colour(e), false, false});
        }
        out.figures.push_back(std::move(f));
    }
    // Innovations of the north position with ±3√S; position 3σ; NIS with its χ²(6) band.
    Figure sigma{"log_sigma", "Filter 3σ of the north position (aided)", "t, s", "3σ, m", {}, false, true};
    Figure nis{"log_nis", "NIS at each GNSS update with the 95 % band of χ²(6)", "t, s", "NIS", {}, false, true};
    for (std::size_t e = 0; e < estimators.size(); ++e)
    {
        const Json& est = estimators[e];
        const std::string label = est.at("label"), id = est.at("id");
        const Json& inn = est.at("aided").at("innovations");
        const std::vector<double> t = numbers(inn.at("time_s"));
        const std::vector<double> upper = numbers(inn.at("sigma").at("north_m"), 3.0),
                                  lower = numbers(inn.at("sigma").at("north_m"), -3.0);
        Figure g{"log_innovations_" + id, label + ": north position innovation with ±3√S", "t, s", "innovation, m", {},
                 false, false};
        g.series.push_back({"innovation", t, numbers(inn.at("north_m")), colour(e), false, true});
        g.series.push_back({"+3√S", t, upper, "#555555", true, false});
        g.series.push_back({"−3√S", t, lower, "#555555", true, false});
        out.figures.push_back(std::move(g));
        sigma.series.push_back({label, numbers(est.at("aided").at("time_s")),
                                numbers(est.at("aided").at("sigma_north_m"), 3.0), colour(e), false, false});
        nis.series.push_back({label, t, numbers(est.at("aided").at("nis")), colour(e), false, true});
    }
    if (!gnssTime.empty())
        for (double p : {0.025, 0.975})
            nis.series.push_back({p < 0.5 ? "2.5 % of χ²(6)" : "97.5 % of χ²(6)", {gnssTime.front(), gnssTime.back()},
                                  std::vector<double>(2, chiSquareQuantile(6.0, p)), "#000000", true, false});
    out.figures.push_back(std::move(sigma));
    out.figures.push_back(std::move(nis));
    // Heading of every estimator.
    {
        Figure f{"log_heading", "Heading (aided, unwrapped)", "t, s", "heading, °", {}, false, false};
        for (std::size_t e = 0; e < estimators.size(); ++e)
        {
            // Unwrapped, so that a turn through ±180° is not drawn as a jump.
            std::vector<double> heading = numbers(estimators[e].at("aided").at("heading_deg"));
            for (std::size_t i = 1; i < heading.size(); ++i)
                heading[i] -= 360.0 * std::round((heading[i] - heading[i - 1]) / 360.0);
            f.series.push_back({estimators[e].at("label").get<std::string>(), numbers(estimators[e].at("aided").at("time_s")),
                                heading, colour(e), false, false});
        }
        out.figures.push_back(std::move(f));
    }

    Table outageTable{"log_outages", "Position and velocity error against GNSS during the outages",
                      {"estimator", "outage, s", "GNSS fixes", "max position, m", "RMS position, m",
                       "position at the end, m", "max velocity, m/s", "RMS velocity, m/s"},
                      {}, true};
    Table aided{"log_aided", "Aided throughout: distance from the GNSS fix before each update, and the cost",
                {"estimator", "loop", "max distance, m", "RMS distance, m", "divergence events",
                 "ns / mechanisation step", "ns / prediction", "ns / update"},
                {}, true};
    for (const auto& est : estimators)
    {
        const std::string label = est.at("label");
        for (std::size_t o = 0; o < outages.size(); ++o)
        {
            const Json& r = est.at("outages")[o];
            outageTable.rows.push_back({label, formatNumber(outages[o].at("length_s").get<double>(), 4),
                                        std::to_string(r.at("epochs").get<int>()),
                                        formatNumber(r.at("max_position_m").get<double>(), 3),
                                        formatNumber(r.at("rms_position_m").get<double>(), 3),
                                        formatNumber(r.at("end_position_m").get<double>(), 3),
                                        formatNumber(r.at("max_velocity_mps").get<double>(), 3),
                                        formatNumber(r.at("rms_velocity_mps").get<double>(), 3)});
        }
        const Json& a = est.at("aided");
        const Json& c = est.at("cost");
        aided.rows.push_back({label, est.at("loop").get<std::string>() + (est.at("adaptive").get<bool>() ? ", adaptive" : ""),
                              formatNumber(a.at("max_distance_m").get<double>(), 3),
                              formatNumber(a.at("rms_distance_m").get<double>(), 3),
                              std::to_string(a.at("divergence_events_s").size()),
                              formatNumber(c.at("mechanisation_ns").get<double>(), 3),
                              formatNumber(c.at("prediction_ns").get<double>(), 3),
                              formatNumber(c.at("update_ns").get<double>(), 3)});
    }
    out.tables.push_back(std::move(outageTable));
    out.tables.push_back(std::move(aided));
    // Bulk series for CSV: the aided solution of every estimator.
    Table series{"log_series", "Aided solutions", {"t_s"}, {}, false};
    const std::vector<double> time = numbers(estimators.front().at("aided").at("time_s"));
    for (const auto& est : estimators)
        for (const char* key : {"north_m", "east_m", "down_m", "vn_mps", "ve_mps", "heading_deg", "sigma_north_m"})
            series.columns.push_back(est.at("id").get<std::string>() + "_" + key);
    for (std::size_t i = 0; i < time.size(); ++i)
    {
        std::vector<std::string> row = {formatNumber(time[i], 8)};
        for (const auto& est : estimators)
        {
            const Json& a = est.at("aided");
            for (const char* key : {"north_m", "east_m", "down_m", "vn_mps", "ve_mps", "heading_deg", "sigma_north_m"})
                row.push_back(i < a.at(key).size() ? formatNumber(a.at(key)[i].get<double>(), 8) : "");
        }
        series.rows.push_back(std::move(row));
    }
    out.tables.push_back(std::move(series));
    return out;
}

} // namespace verstak::ins
