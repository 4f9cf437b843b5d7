#include "plasma/trials.h"

#include "common/error.h"
#include "plasma/dsp.h"
#include "plasma/frames.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace verstak::plasma {
namespace {

/// Welch amplitude spectrum of a diameter series (the optical signal, article Fig. 4).
void opticalSpectrum(const std::vector<double>& d, double fps, std::vector<double>& f, std::vector<double>& a)
{
    std::size_t segment = 8;
    while (segment * 2 <= d.size() && double(segment) < 8.0 * fps)
        segment *= 2;
    if (d.size() < 16)
        return;
    WelchSpectrum welch(segment, 0.5, WindowKind::Hann, fps);
    WelchSpectrum::Result r;
    welch.analyse(d.data(), d.size(), r);
    for (std::size_t k = 1; k < r.frequency_hz.size(); ++k) {
        f.push_back(r.frequency_hz[k]);
        a.push_back(std::max(r.amplitude[k], 1e-9));
    }
}

} // namespace

TrialResult analyseSeries(const std::string& name, const std::string& origin, std::optional<TemperatureSeries> temperature,
                          std::optional<DiameterSeries> diameters, double density, bool modelled)
{
    TrialResult r;
    r.name = name;
    r.origin = origin;
    r.densityIncrement = density;
    r.modelledDensity = modelled;
    if (temperature) {
        r.heating = heatingRate(temperature->t_s, temperature->temperature_c);
        r.temperature = std::move(temperature);
    }
    if (diameters) {
        r.framesPerSecond = diameters->framesPerSecond();
        r.maxStats = pulsationStatistics(diameters->max_mm, r.framesPerSecond);
        if (!diameters->min_mm.empty())
            r.minStats = pulsationStatistics(diameters->min_mm, r.framesPerSecond);
        opticalSpectrum(diameters->max_mm, r.framesPerSecond, r.opticalFrequency_hz, r.opticalAmplitude_mm);
        r.diameters = std::move(diameters);
    }
    return r;
}

TrialResult analyseSimulated(const std::string& name, const std::string& origin, const ProcessModel& model, const Hardness& hardness)
{
    try {
        TrialResult r = analyseSeries(name, origin, model.temperature(), model.diameters(), std::nan(""), true);
        r.densityIncrement = densityIncrement(hardness, model.dose(), r.heating->rate_c_s, r.heating->tmax_c, model.ambient());
        return r;
    } catch (const std::invalid_argument& e) {
        throw InputError(name, std::string("the simulated temperature and optical channels cannot be analysed: ") + e.what());
    }
}

TrialResult analyseTrial(const Trial& trial, std::size_t index, const Study& study, const std::string& studyPath, Progress& progress)
{
    const std::string field = "trials[" + std::to_string(index) + "]";
    std::optional<TemperatureSeries> temperature;
    std::optional<DiameterSeries> diameters;
    std::string where;
    if (!trial.temperature.empty()) {
        const std::string text = loadSeriesText(trial.temperature, studyPath, field + ".temperature", where);
        temperature = parseTemperatureCsv(text, where);
    }
    std::string note;
    if (!trial.diameters.empty()) {
        const std::string text = loadSeriesText(trial.diameters, studyPath, field + ".diameters", where);
        diameters = parseDiameterCsv(text, where);
    } else if (!trial.frames.folder.empty()) {
        const double fps = study.hasProcess ? study.process.frames_per_s : Process().frames_per_s;
        diameters = measureFrames(resolveStudyPath(trial.frames.folder, studyPath), trial.frames.mm_per_px, trial.frames.threshold,
                                  fps, progress, &note);
    }
    try {
        TrialResult r = analyseSeries(trial.name, trial.frames.folder.empty() ? "imported" : "frames", std::move(temperature),
                                      std::move(diameters), trial.density_increment, false);
        r.frameNote = note;
        return r;
    } catch (const std::invalid_argument& e) {
        // The series parsed but cannot be analysed (too short, does not heat).
        throw InputError(field + " (" + trial.name + ")", e.what());
    }
}

LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y)
{
    LineFit fit;
    std::vector<double> xs, ys;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
        if (std::isfinite(x[i]) && std::isfinite(y[i])) {
            xs.push_back(x[i]);
            ys.push_back(y[i]);
        }
    fit.points = xs.size();
    if (xs.size() < 2)
        return fit;
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        mx += xs[i] / double(xs.size());
        my += ys[i] / double(xs.size());
    }
    double sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        sxx += (xs[i] - mx) * (xs[i] - mx);
        sxy += (xs[i] - mx) * (ys[i] - my);
        syy += (ys[i] - my) * (ys[i] - my);
    }
    if (!(sxx > 0))
        return fit;
    fit.slope = sxy / sxx;
    fit.intercept = my - fit.slope * mx;
    fit.r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 1.0;
    fit.valid = true;
    return fit;
}

Comparison compareTrials(const std::vector<TrialResult>& trials)
{
    Comparison c;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const TrialResult& t : trials) {
        c.names.push_back(t.name);
        c.rate.push_back(t.heating ? t.heating->rate_c_s : nan);
        c.tmax.push_back(t.heating ? t.heating->tmax_c : nan);
        c.density.push_back(t.densityIncrement);
        c.mode.push_back(t.maxStats ? t.maxStats->diameterMode : nan);
        c.range.push_back(t.maxStats ? t.maxStats->range : nan);
    }
    c.densityOnRate = fitLine(c.rate, c.density);
    c.densityOnTmax = fitLine(c.tmax, c.density);
    c.modeOnRate = fitLine(c.rate, c.mode);
    c.modeOnTmax = fitLine(c.tmax, c.mode);
    c.rangeOnRate = fitLine(c.rate, c.range);
    c.rangeOnTmax = fitLine(c.tmax, c.range);
    std::vector<double> v, T, rho;
    for (std::size_t i = 0; i < trials.size(); ++i)
        if (std::isfinite(c.rate[i]) && std::isfinite(c.tmax[i]) && std::isfinite(c.density[i])) {
            v.push_back(c.rate[i]);
            T.push_back(c.tmax[i]);
            rho.push_back(c.density[i]);
        }
    if (rho.size() < 4)
        c.regressionNote = "the regression of Δρ_Σ on V_heat and T_max needs at least 4 trials with both (found " +
                           std::to_string(rho.size()) + ")";
    else
        try {
            c.densityRegression = linearRegression({v, T}, rho);
        } catch (const std::invalid_argument& e) {
            c.regressionNote = e.what();
        }
    return c;
}

} // namespace verstak::plasma
