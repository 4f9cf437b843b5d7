// Analysis of the records of the current channel: spectrum (Welch), band powers,
// spectral features, and the process-state detector that learns each state's signature
// from reference records and classifies every record.
#pragma once

#include "plasma/dsp.h"
#include "plasma/study.h"

#include <string>
#include <vector>

namespace verstak::plasma {

/// Names of the features of a record, in RecordFeatures::values order (after the band
/// powers, which come first as "band_<lo>_<hi>_ma2").
std::vector<std::string> featureNames(const std::vector<Band>& bands);

struct RecordFeatures
{
    double start_s = 0.0, end_s = 0.0;
    double mean_ma = 0.0;        ///< DC
    double rms_ma = 0.0;         ///< AC RMS in the analysis band (from the PSD)
    std::vector<double> bandPower_ma2; ///< ∫PSD over each band
    double peak_hz = 0.0, peakAmplitude_ma = 0.0;
    double centroid_hz = 0.0;
    double flatness = 0.0;       ///< geometric / arithmetic mean of the PSD in band (0…1)
    double mainsFraction = 0.0;  ///< power at the mains harmonics / power in band
    double crest = 0.0;          ///< max |x − mean| / RMS, on the band-limited record
    double kurtosis = 0.0;       ///< excess kurtosis (bursts raise it)
    /// All of the above as one vector, featureNames() order.
    std::vector<double> values() const;
};

/// Spectrum and features of records of one length at the analysis rate.
class RecordAnalyzer
{
public:
    RecordAnalyzer(const Analysis& analysis, double sampleRate, std::size_t recordSamples, double mains_hz);
    /// Analyse one record (current in mA at the analysis rate).
    RecordFeatures analyse(const double* x, std::size_t n, double start_s);
    /// The spectrum of the last analysed record.
    const WelchSpectrum::Result& spectrum() const { return spectrum_; }
    const WelchSpectrum& welch() const { return welch_; }

private:
    Analysis analysis_;
    double fs_;
    double mains_;
    WelchSpectrum welch_;
    WelchSpectrum::Result spectrum_;
};

/// A state's learned signature: mean and spread of the detection features.
struct StateReference
{
    std::string name;
    bool alarm = false;
    std::vector<double> mean;
    std::vector<double> spread;
};

/// The features the detector compares: the shape of the spectrum (log of each band's share
/// of the power, centroid, flatness, mains share, kurtosis) and its level (log of the total
/// band power and of the DC current), scale-free where the raw feature spans decades.
std::vector<double> detectionFeatures(const RecordFeatures& f);

class StateDetector
{
public:
    StateDetector(std::vector<StateReference> references, const Detection& settings);
    struct Decision
    {
        int raw = -1;        ///< nearest state of this record (−1 = unknown)
        double distance = 0; ///< its normalised distance
        int state = -1;      ///< the confirmed state after this record
        bool changed = false;
        int from = -1;
    };
    Decision classify(const RecordFeatures& f);
    const std::vector<StateReference>& references() const { return references_; }
    int current() const { return current_; }

private:
    std::vector<StateReference> references_;
    Detection settings_;
    int current_ = -1;
    int candidate_ = -1;
    int candidateCount_ = 0;
};

/// Learn each state's reference from simulated records of that state alone (another seed
/// than the run's, so the run is not classified against its own samples), at the study's
/// power scale, or swept over powerRanges[state] = {lowest, highest} (the closed loop).
std::vector<StateReference> learnReferences(const Study& study, const std::vector<std::pair<double, double>>& powerRanges = {});

} // namespace verstak::plasma
