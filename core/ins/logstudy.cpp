#include "ins/logstudy.h"

#include "common/error.h"
#include "common/output.h"
#include "common/text.h"
#include "ins/earth.h"

#include <cmath>
#include <filesystem>
#include <set>

namespace verstak::ins {

namespace {

std::string resolve(const JsonField& f, const std::string& source)
{
    const std::string name = f.string();
    if (name.empty())
        f.fail("expected a file name");
    std::filesystem::path path(name);
    if (path.is_relative() && !source.empty())
        path = std::filesystem::path(source).parent_path() / path;
    return path.string();
}

Json array3(const std::vector<std::array<double, 3>>& v, std::size_t i, double factor = 1.0)
{
    Json a = Json::array();
    for (const auto& x : v)
        a.push_back(x[i] * factor);
    return a;
}

const char* const kMeasured[] = {"north_m", "east_m", "down_m", "vn_mps", "ve_mps", "vd_mps"};

Json aidedJson(const LooseRun& run)
{
    const LooseRecord& r = run.record;
    Json j;
    j["time_s"] = r.t;
    j["north_m"] = array3(r.position, 0);
    j["east_m"] = array3(r.position, 1);
    j["down_m"] = array3(r.position, 2);
    j["vn_mps"] = array3(r.velocity, 0);
    j["ve_mps"] = array3(r.velocity, 1);
    j["roll_deg"] = array3(r.attitude, 0, 1.0 / kDegree);
    j["pitch_deg"] = array3(r.attitude, 1, 1.0 / kDegree);
    j["heading_deg"] = array3(r.attitude, 2, 1.0 / kDegree);
    j["sigma_north_m"] = array3(r.sigma, 0);
    j["sigma_east_m"] = array3(r.sigma, 1);
    j["sigma_heading_deg"] = array3(r.sigma, 2, 1.0 / kDegree);
    Json accel = Json::array(), gyro = Json::array();
    for (const auto& b : r.bias)
    {
        accel.push_back({b[0], b[1], b[2]});
        gyro.push_back({b[3] / kDegree, b[4] / kDegree, b[5] / kDegree});
    }
    j["accel_bias_mps2"] = accel;
    j["gyro_bias_dps"] = gyro;
    Json innovations, sigma;
    innovations["time_s"] = r.updateTime;
    for (std::size_t c = 0; c < 6; ++c)
    {
        Json v = Json::array(), s = Json::array();
        for (std::size_t k = 0; k < r.innovation.size(); ++k)
        {
            v.push_back(r.innovation[k][c]);
            s.push_back(r.innovationSigma[k][c]);
        }
        innovations[kMeasured[c]] = v;
        sigma[kMeasured[c]] = s;
    }
    innovations["sigma"] = sigma;
    j["innovations"] = innovations;
    j["nis"] = r.nis;
    j["divergence_events_s"] = r.divergenceEvents;
    j["max_distance_m"] = run.maxAidedDistance;
    j["rms_distance_m"] = run.rmsAidedDistance;
    return j;
}

Json outageJson(const OutageMetrics& m)
{
    Json north = Json::array(), east = Json::array();
    for (const auto& p : m.track)
    {
        north.push_back(p[0]);
        east.push_back(p[1]);
    }
    return {{"start_s", m.outage.start},
            {"end_s", m.outage.end},
            {"epochs", m.epochs},
            {"max_position_m", m.maxPosition},
            {"rms_position_m", m.rmsPosition},
            {"end_position_m", m.endPosition},
            {"max_velocity_mps", m.maxVelocity},
            {"rms_velocity_mps", m.rmsVelocity},
            {"time_s", m.time},
            {"position_error_m", m.positionError},
            {"velocity_error_mps", m.velocityError},
            {"north_m", north},
            {"east_m", east}};
}

} // namespace

LogStudy parseLogStudy(const JsonField& root, const std::string& source)
{
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "log", "alignment", "filter", "adaptive",
                               "estimators", "outages", "output_rate_hz"});
    LogStudy s;
    const JsonField log = root["log"];
    rejectUnknownFields(log, {"imu_file", "imu_format", "gnss_file", "gnss_format"});
    s.imuFile = resolve(log["imu_file"], source);
    s.gnssFile = resolve(log["gnss_file"], source);
    const std::string imuFormat = log.stringOr("imu_format", "rtklib_raw");
    if (imuFormat == "rtklib_raw")
        s.imuFormat = ImuFormat::RawWithTag;
    else if (imuFormat == "rtklib_sf")
        s.imuFormat = ImuFormat::Sf;
    else if (imuFormat == "plain_csv")
        s.imuFormat = ImuFormat::Plain;
    else
        log["imu_format"].fail("expected \"rtklib_raw\" (CSV + .tag), \"rtklib_sf\" or \"plain_csv\", found \"" +
                               clipForMessage(imuFormat) + "\"");
    const std::string gnssFormat = log.stringOr("gnss_format", "rtklib_pos");
    if (gnssFormat == "plain_csv")
        s.gnssFormat = GnssFormat::Plain;
    else if (gnssFormat != "rtklib_pos")
        log["gnss_format"].fail("expected \"rtklib_pos\" or \"plain_csv\", found \"" + clipForMessage(gnssFormat) + "\"");

    if (auto a = root.optional("alignment"))
    {
        rejectUnknownFields(*a, {"static_s", "heading", "heading_deg", "fit_s", "motion_speed_mps"});
        AlignmentSpec& al = s.alignment;
        al.staticSeconds = a->numberInOr("static_s", 0.5, 3600.0, al.staticSeconds);
        const std::string heading = a->stringOr("heading", "gnss_velocity");
        if (heading == "gyrocompass")
            al.heading = HeadingAlignment::Gyrocompass;
        else if (heading == "given")
            al.heading = HeadingAlignment::Given;
        else if (heading != "gnss_velocity")
            (*a)["heading"].fail("expected \"gnss_velocity\", \"given\" or \"gyrocompass\", found \"" +
                                 clipForMessage(heading) + "\"");
        if (al.heading == HeadingAlignment::Given)
            al.givenHeading = (*a)["heading_deg"].numberIn(-360.0, 360.0) * kDegree;
        al.fitSeconds = a->numberInOr("fit_s", 1.0, 600.0, al.fitSeconds);
        al.motionSpeed = a->numberInOr("motion_speed_mps", 0.01, 100.0, al.motionSpeed);
    }
    LooseFilterSpec filter;
    if (auto f = root.optional("filter"))
    {
        rejectUnknownFields(*f, {"accel_vrw_mps_rthr", "gyro_arw_dprh", "accel_bias_sigma_mg", "gyro_bias_sigma_dps",
                                 "heading_sigma_deg", "position_floor_m", "velocity_floor_mps"});
        filter.accelNoise = f->numberInOr("accel_vrw_mps_rthr", 1e-4, 100.0, filter.accelNoise * 60.0) / 60.0;
        filter.gyroNoise = f->numberInOr("gyro_arw_dprh", 1e-4, 1000.0, filter.gyroNoise * 60.0 / kDegree) * kDegree / 60.0;
        filter.accelBiasSigma =
            f->numberInOr("accel_bias_sigma_mg", 1e-3, 1000.0, filter.accelBiasSigma / (1e-3 * kStandardGravity)) *
            1e-3 * kStandardGravity;
        filter.gyroBiasSigma =
            f->numberInOr("gyro_bias_sigma_dps", 1e-6, 100.0, filter.gyroBiasSigma / kDegree) * kDegree;
        filter.headingSigma = f->numberInOr("heading_sigma_deg", 0.01, 90.0, filter.headingSigma / kDegree) * kDegree;
        filter.positionFloor = f->numberInOr("position_floor_m", 1e-3, 1000.0, filter.positionFloor);
        filter.velocityFloor = f->numberInOr("velocity_floor_mps", 1e-4, 100.0, filter.velocityFloor);
    }
    if (auto a = root.optional("adaptive"))
    {
        rejectUnknownFields(*a, {"window", "adapt"});
        filter.adaptiveSpec.window = a->has("window") ? static_cast<int>((*a)["window"].integerIn(0, 100000)) : 20;
        const std::string what = a->stringOr("adapt", "R");
        if (what == "Q")
            filter.adaptiveSpec.adaptR = false;
        else if (what != "R")
            (*a)["adapt"].fail("expected \"R\" or \"Q\" (eq. 17), found \"" + clipForMessage(what) + "\"");
    }
    std::vector<std::string> ids = {"kf", "akf", "nkf", "nakf"};
    if (auto list = root.optional("estimators"))
    {
        ids = list->strings();
        if (ids.empty())
            list->fail("expected at least one estimator");
    }
    std::set<std::string> seen;
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
        LogEstimator e;
        if (!parseEstimatorKind(ids[i], e.kind) || e.kind == EstimatorKind::GmdhNkf)
            root["estimators"][i].fail("\"" + clipForMessage(ids[i]) +
                                       "\": on recorded logs the estimators are kf, akf (open loop), nkf and nakf "
                                       "(closed loop)");
        if (!seen.insert(ids[i]).second)
            root["estimators"][i].fail("\"" + ids[i] + "\" is listed twice");
        e.filter = filter;
        e.filter.feedback = isNonlinear(e.kind);
        e.filter.adaptive = isAdaptive(e.kind);
        s.estimators.push_back(e);
    }
    if (auto o = root.optional("outages"))
    {
        rejectUnknownFields(*o, {"start_s", "lengths_s"});
        s.outageStart = o->numberInOr("start_s", 0.0, 1e6, s.outageStart);
        const JsonField lengths = (*o)["lengths_s"];
        if (lengths.size() > 20)
            lengths.fail("at most 20 outage lengths, found " + std::to_string(lengths.size()));
        for (std::size_t i = 0; i < lengths.size(); ++i)
            s.outageLengths.push_back(lengths[i].numberIn(0.1, 1e6));
    }
    else
        s.outageLengths = {10.0, 30.0, 60.0};
    s.outputRate = root.numberInOr("output_rate_hz", 0.1, 1000.0, s.outputRate);
    return s;
}

int logCaseCount(const LogStudy& study)
{
    return static_cast<int>(study.estimators.size() * (study.outageLengths.size() + 1));
}

Json runLogCases(const LogStudy& study, int first, int count, Progress& progress)
{
    const ImuLog imu = readImuLog(study.imuFile, study.imuFormat);
    const GnssLog gnss = readGnssLog(study.gnssFile, study.gnssFormat);
    const int perEstimator = static_cast<int>(study.outageLengths.size()) + 1;
    Json cases = Json::array();
    for (int c = first; c < first + count; ++c)
    {
        const int e = c / perEstimator, o = c % perEstimator;
        const LogEstimator& est = study.estimators[static_cast<std::size_t>(e)];
        std::vector<Outage> outages;
        if (o > 0)
        {
            const double length = study.outageLengths[static_cast<std::size_t>(o - 1)];
            outages.push_back({study.outageStart, study.outageStart + length});
        }
        const LooseRun run = runLoose(imu, gnss, study.alignment, est.filter, outages, study.outputRate, &progress,
                                      static_cast<double>(c - first) / count, 1.0 / count);
        Json j = {{"case", c}, {"estimator", e}, {"outage", o}};
        if (o == 0)
        {
            j["aided"] = aidedJson(run);
            j["cost"] = {{"mechanisation_ns", run.cost.mechanisationNs},
                         {"prediction_ns", run.cost.predictionNs},
                         {"update_ns", run.cost.updateNs},
                         {"steps", run.cost.steps},
                         {"updates", run.cost.updates}};
        }
        else
            j["outage_run"] = outageJson(run.outages.front());
        if (c == 0)
        {
            Json t = Json::array(), north = Json::array(), east = Json::array();
            const GnssFix& ref = gnss.fixes.front();
            int fixed = 0, floating = 0;
            for (const GnssFix& f : gnss.fixes)
            {
                t.push_back(f.t - run.startTime);
                north.push_back((f.lat - ref.lat) * (meridianRadius(ref.lat) + ref.h));
                east.push_back((f.lon - ref.lon) * (transverseRadius(ref.lat) + ref.h) * std::cos(ref.lat));
                fixed += f.quality == 1;
                floating += f.quality == 2;
            }
            j["gnss_track"] = {{"time_s", t}, {"north_m", north}, {"east_m", east}};
            const double duration = imu.samples.back().t - imu.samples.front().t;
            j["imu"] = {{"file", toValidUtf8(study.imuFile)},
                        {"samples", imu.samples.size()},
                        {"duration_s", duration},
                        {"rate_hz", static_cast<double>(imu.samples.size() - 1) / duration}};
            j["gnss"] = {{"file", toValidUtf8(study.gnssFile)}, {"fixes", gnss.fixes.size()}, {"fixed", fixed}, {"float", floating}};
            j["initial_heading_deg"] = run.initialHeading / kDegree;
        }
        cases.push_back(std::move(j));
    }
    return {{"cases", cases}};
}

Json mergeLogCases(const LogStudy& study, const std::vector<Json>& parts)
{
    std::vector<const Json*> cases;
    for (const auto& part : parts)
        for (const auto& c : part.at("cases"))
            cases.push_back(&c);
    if (static_cast<int>(cases.size()) != logCaseCount(study) || cases.front()->at("case").get<int>() != 0)
        throw NumericError("ins: the parts do not hold every case of the log study in order");
    const Json& first = *cases.front();
    Json result;
    result["domain"] = "ins";
    result["kind"] = "log";
    for (const char* key : {"imu", "gnss", "gnss_track", "initial_heading_deg"})
        result[key] = first.at(key);
    Json outages = Json::array();
    for (double length : study.outageLengths)
        outages.push_back({{"start_s", study.outageStart}, {"end_s", study.outageStart + length}, {"length_s", length}});
    result["outages"] = outages;
    Json estimators = Json::array();
    const std::size_t perEstimator = study.outageLengths.size() + 1;
    for (std::size_t e = 0; e < study.estimators.size(); ++e)
    {
        const LogEstimator& est = study.estimators[e];
        Json j = {{"id", estimatorId(est.kind)},
                  {"label", estimatorLabel(est.kind)},
                  {"loop", est.filter.feedback ? "closed" : "open"},
                  {"adaptive", est.filter.adaptive}};
        const Json& aided = *cases[e * perEstimator];
        j["aided"] = aided.at("aided");
        j["cost"] = aided.at("cost");
        Json runs = Json::array();
        for (std::size_t o = 1; o < perEstimator; ++o)
            runs.push_back(cases[e * perEstimator + o]->at("outage_run"));
        j["outages"] = runs;
        estimators.push_back(std::move(j));
    }
    result["estimators"] = estimators;
    return result;
}

} // namespace verstak::ins
