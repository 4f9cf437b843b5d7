#include "plasma/run.h"

#include "common/error.h"
#include "common/limits.h"
#include "plasma/frames.h"
#include "plasma/prefetch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace verstak::plasma {
namespace {

std::string fmt(double v, int precision = 4)
{
    std::ostringstream s;
    s.precision(precision);
    s << v;
    return s.str();
}

Series named(const std::string& name)
{
    Series s;
    s.name = name;
    return s;
}

std::string stateName(const std::vector<std::string>& names, int index)
{
    return index >= 0 && std::size_t(index) < names.size() ? names[std::size_t(index)] : std::string("unknown");
}

RunResult drive(const Study& study, std::unique_ptr<AcquisitionSource> source, std::vector<StateReference> refs,
                const std::string& recordingPath, Progress& progress, std::unique_ptr<ProcessModel>* process)
{
    RunResult r;
    r.study = study;
    r.references = refs;
    std::vector<std::pair<double, std::string>> scripted;
    std::uint64_t total = 0;
    if (auto* sim = dynamic_cast<SimulatorSource*>(source.get())) {
        scripted = sim->scriptedChanges();
        total = sim->totalSamples();
    } else if (auto* replay = dynamic_cast<ReplaySource*>(source.get()))
        total = replay->recording().samples();
    Pipeline pipeline(study, std::move(source), std::move(refs), recordingPath);
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t block = std::size_t(std::clamp(pipeline.info().sample_rate_hz * 0.01, 256.0, 1048576.0));
    std::size_t lastSpectra = 0;
    r.stateSpectra.resize(pipeline.stateNames().size());
    while (!pipeline.finished()) {
        if (pipeline.step(block) == 0)
            break;
        // Keep each state's latest spectrum (the comparison of the states' signatures).
        for (; lastSpectra < pipeline.outcomes().size(); ++lastSpectra) {
            const int s = pipeline.outcomes()[lastSpectra].decision.raw;
            if (s >= 0 && lastSpectra + 1 == pipeline.outcomes().size())
                r.stateSpectra[std::size_t(s)] = {pipeline.lastSpectrum().frequency_hz, pipeline.lastSpectrum().amplitude};
        }
        if (total)
            progress.report(double(pipeline.samples()) / double(total), "acquiring and analysing");
        else
            progress.checkCancelled();
    }
    pipeline.finish();
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (pipeline.process())
        *process = std::make_unique<ProcessModel>(*pipeline.process());
    r.signal = pipeline.info();
    r.analysisRate = pipeline.analysisRate();
    r.decimation = pipeline.decimator().decimation();
    r.stateNames = pipeline.stateNames();
    r.records = pipeline.outcomes();
    r.events = pipeline.events();
    r.scriptedChanges = scripted;
    r.samples = pipeline.samples();
    r.checksum = pipeline.checksum();
    r.dropped = pipeline.droppedSamples();
    if (pipeline.writer()) {
        if (!pipeline.writer()->error().empty())
            throw std::runtime_error(pipeline.writer()->error());
        r.samplesRecorded = pipeline.writer()->samplesWritten();
    }
    r.recordingPath = recordingPath;
    const std::size_t recordSamples = pipeline.recordSamples();
    RecordAnalyzer probe(study.analysis, r.analysisRate, recordSamples, study.acquisition.mains_hz);
    r.segment = probe.welch().segment();
    r.resolution_hz = probe.welch().resolution();
    if (r.records.empty())
        throw InputError("", "the run is shorter than one record (" + fmt(study.records.length_s) + " s): nothing was analysed");
    return r;
}

} // namespace

RunResult runStudy(const Study& given, const std::string& studyPath, const RunOptions& options, Progress& progress)
{
    Study study = given;
    RunResult r;
    if (options.acquisition && study.acquisition.source != "none") {
        std::unique_ptr<AcquisitionSource> source;
        if (study.acquisition.source == "replay") {
            source = std::make_unique<ReplaySource>(resolveStudyPath(study.acquisition.replay_file, studyPath));
            // The states are learnt at the rate (and ADC) of what is replayed.
            const SignalInfo& info = source->info();
            study.acquisition.sample_rate_hz = info.sample_rate_hz;
            study.acquisition.adc_bits = std::clamp(info.adc_bits, 8, 24);
            study.acquisition.full_scale_v = info.volts_per_count * std::ldexp(1.0, study.acquisition.adc_bits - 1);
            study.acquisition.shunt_ohm = info.shunt_ohm;
        } else
            source = std::make_unique<SimulatorSource>(study);
        if (study.acquisition.threads > 1)
            source = std::make_unique<PrefetchSource>(std::move(source));
        checkWork(study.acquisition.duration_s * study.acquisition.sample_rate_hz, kStepLimit, "acquisition.duration_s",
                  "samples to simulate and analyse", options.allowLarge);
        progress.report(0.0, "learning the states' signatures");
        std::vector<StateReference> refs;
        if (!study.states.empty())
            refs = learnReferences(study);
        std::unique_ptr<ProcessModel> process;
        r = drive(study, std::move(source), std::move(refs), options.recordingPath, progress, &process);
        r.acquired = true;
        if (process) {
            r.runChannels = analyseSimulated("this run (simulated)", "simulated run", *process, study.process.hardness);
            if (!options.framesFolder.empty()) {
                progress.report(1.0, "writing the cloud's frames");
                r.framesFolder = options.framesFolder;
                r.framesWritten = writeCloudFrames(process->diameters(), options.framesFolder, kSyntheticCameraMmPerPx, 160, 120,
                                                   study.acquisition.seed, kSyntheticCameraJpegQuality);
            }
        }
    }
    r.study = study;
    if (options.trials && !study.trials.empty()) {
        for (std::size_t i = 0; i < study.trials.size(); ++i) {
            progress.report(double(i) / double(study.trials.size()), "analysing trial " + study.trials[i].name);
            r.trials.push_back(analyseTrial(study.trials[i], i, study, studyPath, progress));
        }
        r.comparison = compareTrials(r.trials);
    }
    if (options.supervisor && study.hasSupervisor) {
        const Supervisor& s = study.supervisor;
        checkWork(double(s.target_rates_c_s.size()) * s.duration_s * s.sample_rate_hz, kStepLimit, "supervisor.duration_s",
                  "samples to simulate in the closed loops", options.allowLarge);
        r.supervisor = runSupervisor(study, progress);
    }
    return r;
}

RunResult analyzeRecording(const std::string& path, Progress& progress)
{
    const Recording file(path);
    Study study;
    const std::string& stored = file.header().studyJson;
    if (!stored.empty()) {
        try {
            study = parseStudy(parseJson(stored, path + ": attribute study"), path + ": attribute study");
        } catch (const InputError& e) {
            throw InputError(path, std::string("the study stored in the recording is not valid: ") + e.what());
        }
    }
    study.acquisition.source = "replay";
    study.acquisition.replay_file = path;
    RunOptions options;
    options.trials = options.supervisor = false;
    return runStudy(study, "", options, progress);
}

namespace {

/// Records, features, states and their detection, timing: what the acquisition gave.
void addAcquisitionOutput(RunOutput& out, const RunResult& r)
{
    const Study& s = r.study;
    out.parameters = {{"source", r.signal.source},
                      {"sample rate", fmt(r.signal.sample_rate_hz, 6) + " S/s"},
                      {"ADC", std::to_string(r.signal.adc_bits) + " bit, " + fmt(r.signal.volts_per_count * 1e6, 4) + " µV/count"},
                      {"shunt", fmt(r.signal.shunt_ohm) + " Ω"},
                      {"records", fmt(s.records.length_s) + " s every " + fmt(s.records.period_s) + " s"},
                      {"analysis", fmt(s.analysis.low_hz) + "–" + fmt(s.analysis.high_hz) + " Hz at " + fmt(r.analysisRate, 6) +
                                       " S/s (÷" + std::to_string(r.decimation) + "), " + s.analysis.window + " window, " +
                                       std::to_string(r.segment) + "-point Welch segments (" + fmt(r.resolution_hz, 3) + " Hz)"}};
    const std::vector<std::string> names = featureNames(s.analysis.bands);
    Json records = Json::array();
    double aMean = 0, aMax = 0, lMean = 0, lMax = 0;
    for (const RecordOutcome& o : r.records) {
        Json features = Json::object();
        const std::vector<double> v = o.features.values();
        for (std::size_t i = 0; i < names.size(); ++i)
            features[names[i]] = v[i];
        records.push_back({{"start_s", o.features.start_s},
                           {"end_s", o.features.end_s},
                           {"state", stateName(r.stateNames, o.decision.state)},
                           {"nearest", stateName(r.stateNames, o.decision.raw)},
                           {"distance", std::isfinite(o.decision.distance) ? o.decision.distance : -1.0},
                           {"scripted", o.scripted},
                           {"analysis_ms", o.analysis_ms},
                           {"latency_ms", o.latency_ms},
                           {"features", features}});
        aMean += o.analysis_ms / double(r.records.size());
        lMean += o.latency_ms / double(r.records.size());
        aMax = std::max(aMax, o.analysis_ms);
        lMax = std::max(lMax, o.latency_ms);
    }
    Json events = Json::array();
    for (const StateEvent& e : r.events)
        events.push_back({{"time_s", e.time_s}, {"from", stateName(r.stateNames, e.from)}, {"to", stateName(r.stateNames, e.to)}, {"alarm", e.alarm}});
    // Each scripted change against the first detected change into that state after it.
    Json detection = Json::array();
    Table detectionTable{"detection", "Scripted state changes and their detection", {"scripted at, s", "state", "detected at, s", "delay, s"}, {}};
    int missed = 0;
    for (const auto& [time, state] : r.scriptedChanges) {
        double found = std::nan("");
        for (const StateEvent& e : r.events)
            if (e.time_s >= time - s.records.period_s && stateName(r.stateNames, e.to) == state) {
                found = e.time_s;
                break;
            }
        missed += std::isnan(found);
        detection.push_back({{"scripted_s", time}, {"state", state}, {"detected_s", std::isnan(found) ? Json() : Json(found)}});
        detectionTable.rows.push_back({fmt(time), state, std::isnan(found) ? "missed" : fmt(found), std::isnan(found) ? "" : fmt(found - time, 3)});
    }
    out.result = {{"source", r.signal.source},
                  {"sample_rate_hz", r.signal.sample_rate_hz},
                  {"analysis_rate_hz", r.analysisRate},
                  {"decimation", r.decimation},
                  {"segment", r.segment},
                  {"resolution_hz", r.resolution_hz},
                  {"samples", r.samples},
                  {"checksum", std::to_string(r.checksum)},
                  {"dropped_samples", r.dropped},
                  {"wall_s", r.wall_s},
                  {"samples_per_s", r.wall_s > 0 ? double(r.samples) / r.wall_s : 0.0},
                  {"analysis_ms_mean", aMean},
                  {"analysis_ms_max", aMax},
                  {"latency_ms_mean", lMean},
                  {"latency_ms_max", lMax},
                  {"states", r.stateNames},
                  {"records", records},
                  {"events", events},
                  {"detection", detection},
                  {"missed_changes", missed}};
    if (!r.recordingPath.empty())
        out.result["recording"] = {{"path", r.recordingPath}, {"samples", r.samplesRecorded}};

    // Figures.
    Figure states{"states", "Process state per record", "time, s", "state index", {}};
    Series detected = named("detected"), truth = named("scripted");
    truth.dashed = true;
    for (const RecordOutcome& o : r.records) {
        detected.x.push_back(o.features.start_s);
        detected.y.push_back(o.decision.state);
        if (!o.scripted.empty()) {
            const auto it = std::find(r.stateNames.begin(), r.stateNames.end(), o.scripted);
            truth.x.push_back(o.features.start_s);
            truth.y.push_back(it == r.stateNames.end() ? -1 : double(it - r.stateNames.begin()));
        }
    }
    detected.markers = true;
    states.series.push_back(detected);
    if (!truth.x.empty())
        states.series.push_back(truth);
    out.figures.push_back(states);

    Figure bands{"band_powers", "Band powers per record", "time, s", "power, mA²", {}};
    bands.logY = true;
    for (std::size_t b = 0; b < s.analysis.bands.size(); ++b) {
        Series line = named(fmt(s.analysis.bands[b].low_hz) + "–" + fmt(s.analysis.bands[b].high_hz) + " Hz");
        for (const RecordOutcome& o : r.records) {
            line.x.push_back(o.features.start_s);
            line.y.push_back(std::max(o.features.bandPower_ma2[b], 1e-14));
        }
        bands.series.push_back(line);
    }
    out.figures.push_back(bands);

    Figure features{"features", "Spectral features per record", "time, s", "value", {}};
    Series centroid = named("centroid, kHz"), rms = named("RMS in band, mA"), flat = named("flatness"), mean = named("mean current, mA");
    for (const RecordOutcome& o : r.records) {
        centroid.x.push_back(o.features.start_s);
        centroid.y.push_back(o.features.centroid_hz / 1000.0);
        rms.x.push_back(o.features.start_s);
        rms.y.push_back(o.features.rms_ma);
        flat.x.push_back(o.features.start_s);
        flat.y.push_back(o.features.flatness);
        mean.x.push_back(o.features.start_s);
        mean.y.push_back(o.features.mean_ma);
    }
    features.series = {centroid, rms, flat, mean};
    out.figures.push_back(features);

    Figure spectra{"state_spectra", "Amplitude spectrum of each state (its last record)", "frequency, Hz", "amplitude, mA", {}};
    spectra.logY = true;
    for (std::size_t st = 0; st < r.stateSpectra.size(); ++st) {
        const auto& [f, a] = r.stateSpectra[st];
        if (f.empty())
            continue;
        Series line = named(r.stateNames[st]);
        for (std::size_t k = 0; k < f.size(); ++k)
            if (f[k] >= s.analysis.low_hz && f[k] <= s.analysis.high_hz) {
                line.x.push_back(f[k]);
                line.y.push_back(std::max(a[k], 1e-9));
            }
        spectra.series.push_back(line);
    }
    if (!spectra.series.empty())
        out.figures.push_back(spectra);

    Figure timing{"timing", "Analysis time and latency per record", "time, s", "ms", {}};
    Series analysis = named("analysis"), latency = named("latency");
    for (const RecordOutcome& o : r.records) {
        analysis.x.push_back(o.features.start_s);
        analysis.y.push_back(o.analysis_ms);
        latency.x.push_back(o.features.start_s);
        latency.y.push_back(o.latency_ms);
    }
    timing.series = {analysis, latency};
    out.figures.push_back(timing);

    Table eventTable{"events", "State changes (alarms)", {"time, s", "from", "to", "alarm"}, {}};
    for (const StateEvent& e : r.events)
        eventTable.rows.push_back({fmt(e.time_s), stateName(r.stateNames, e.from), stateName(r.stateNames, e.to), e.alarm ? "yes" : ""});
    out.tables.push_back(eventTable);
    if (!detectionTable.rows.empty())
        out.tables.push_back(detectionTable);
    Table summary{"summary", "Run summary", {"quantity", "value"}, {}};
    summary.rows = {{"samples", std::to_string(r.samples)},
                    {"records", std::to_string(r.records.size())},
                    {"dropped samples", std::to_string(r.dropped)},
                    {"analysis per record, mean / max", fmt(aMean, 3) + " / " + fmt(aMax, 3) + " ms"},
                    {"latency per record, mean / max", fmt(lMean, 3) + " / " + fmt(lMax, 3) + " ms"},
                    {"throughput", fmt(r.wall_s > 0 ? double(r.samples) / r.wall_s / 1e6 : 0, 4) + " MS/s"}};
    out.tables.push_back(summary);
    Table perRecord{"records", "Features per record", {"start_s", "state", "nearest", "distance"}, {}};
    perRecord.inReport = false;
    for (const std::string& n : names)
        perRecord.columns.push_back(n);
    for (const RecordOutcome& o : r.records) {
        std::vector<std::string> row = {fmt(o.features.start_s, 6), stateName(r.stateNames, o.decision.state),
                                        stateName(r.stateNames, o.decision.raw), fmt(o.decision.distance, 3)};
        for (double v : o.features.values())
            row.push_back(fmt(v, 6));
        perRecord.rows.push_back(row);
    }
    out.tables.push_back(perRecord);
}

} // namespace

RunOutput makeRunOutput(const RunResult& r, const std::string& title)
{
    RunOutput out;
    out.title = title;
    out.result = Json::object();
    if (r.acquired)
        addAcquisitionOutput(out, r);
    addChannelOutput(out, r);
    if (r.supervisor)
        addSupervisorOutput(out, *r.supervisor, r.study);
    return out;
}

Domain domain()
{
    auto optionOf = [](const CommandInput& in, const char* name) {
        const auto it = in.options.find(name);
        return it == in.options.end() ? std::string() : it->second;
    };
    auto titleOf = [](const Study& study) { return "Plasma: " + (study.name.empty() ? std::string("run") : study.name); };
    Command run;
    run.name = "run";
    run.usage = "STUDY.json [--record FILE.h5] [--frames DIR]";
    run.summary = "simulate (or replay) the discharge current and analyse it record by record: Welch spectra, band powers in "
                  "1–10 000 Hz, spectral features, process states and their changes; the simulated temperature and plasma-cloud "
                  "channels, the study's trials compared (Δρ_Σ, M_d, R_pl against V_heat and T_max) and the supervisory loop; "
                  "--record writes the lossless HDF5 recording, --frames the simulated cloud's video frames (PNG)";
    run.options = {"record", "frames"};
    run.run = [optionOf, titleOf](const CommandInput& in, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        RunOptions options;
        options.recordingPath = optionOf(in, "record");
        options.framesFolder = optionOf(in, "frames");
        options.allowLarge = in.allowLarge;
        return makeRunOutput(runStudy(study, in.path, options, progress), titleOf(study));
    };
    Command analyze;
    analyze.name = "analyze";
    analyze.usage = "RECORDING.h5";
    analyze.summary = "reopen an HDF5 recording of the channel and analyse it offline with the study stored in it";
    analyze.inputIsStudy = false;
    analyze.run = [](const CommandInput& in, Progress& progress) {
        const RunResult r = analyzeRecording(in.path, progress);
        RunOutput out = makeRunOutput(r, "Plasma recording: " + std::filesystem::path(in.path).filename().string());
        Recording file(in.path);
        out.result["stored_records"] = file.records().size();
        out.result["stored_events"] = file.events().size();
        out.result["duration_s"] = file.duration_s();
        return out;
    };
    // The commands that run one part of a study: the trials, the supervisory loop.
    auto partCommand = [titleOf](const char* name, std::string summary, bool RunOptions::*part,
                                 void (*require)(const Study&, const std::string& path), const char* titleSuffix) {
        Command c;
        c.name = name;
        c.usage = "STUDY.json";
        c.summary = std::move(summary);
        c.run = [=](const CommandInput& in, Progress& progress) {
            const Study study = parseStudy(in.study, in.path);
            require(study, in.path);
            RunOptions options;
            options.acquisition = options.trials = options.supervisor = false;
            options.*part = true;
            options.allowLarge = in.allowLarge;
            return makeRunOutput(runStudy(study, in.path, options, progress), titleOf(study) + titleSuffix);
        };
        return c;
    };
    const Command channels = partCommand(
        "channels",
        "the temperature and optical channels of the study's trials (CSV series or PNG/JPEG frames of the cloud): "
        "V_heat, T_max, pulsations, R_pl, M_d, distribution laws with goodness of fit, and their comparison",
        &RunOptions::trials,
        [](const Study& s, const std::string& path) { if (s.trials.empty()) throw InputError(path, "trials: the study has no trials to analyse"); },
        " — trials");
    const Command supervise = partCommand(
        "supervise",
        "the supervisory loop in simulation: hold each target heating rate by the power supply while the state "
        "detector watches; the trade-off of heating rate against hardness gained and time in unwanted states",
        &RunOptions::supervisor,
        [](const Study& s, const std::string& path) { if (!s.hasSupervisor) throw InputError(path, "supervisor: the study has no supervisory loop"); },
        " — supervisory loop");
    Domain plasma;
    plasma.id = "plasma";
    plasma.title = "Plasma — monitoring channel of low-temperature plasma hardening";
    plasma.commands = {run, analyze, channels, supervise};
    plasma.validate = [](const Json& study, const std::string& source) { parseStudy(study, source); };
    return plasma;
}

} // namespace verstak::plasma
