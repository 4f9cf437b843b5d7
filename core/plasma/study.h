// The Plasma study: how the discharge current is acquired (simulator, replay of a
// recording), how records are cut and analysed, the simulated process states and their
// schedule, and where the recording goes.
//
// Units: current in mA (the signal is the voltage over the 10 kΩ shunt; the ADC converts
// it with its full scale and bits), frequencies in Hz, times in s.
#pragma once

#include "io/json.h"

#include <string>
#include <vector>

namespace verstak::plasma {

/// One sinusoidal component of a state's signature.
struct Harmonic
{
    double frequency_hz = 0.0;
    double amplitude_ma = 0.0; ///< peak
};

/// A process state as the simulator produces it (its spectral signature).
struct StateSignature
{
    std::string name;
    double dc_ma = 0.0;              ///< mean current
    std::vector<Harmonic> harmonics; ///< discharge oscillations
    double white_ma = 0.0;           ///< broadband noise, RMS over the ADC's band
    double pink_ma = 0.0;            ///< 1/f noise, RMS
    double burst_rate_hz = 0.0;      ///< micro-arc bursts per second (Poisson)
    double burst_ma = 0.0;           ///< burst peak
    double burst_frequency_hz = 3000.0; ///< ringing frequency of a burst
    double burst_decay_s = 0.002;    ///< e-folding time of a burst
    bool alarm = false;              ///< entering this state is a process alarm (not only an event)
};

/// A leg of the simulated run: a state held for a duration (the transition into it takes
/// transition_s, parameters blended linearly).
struct ScheduleStep
{
    std::string state;
    double duration_s = 0.0;
};

struct Acquisition
{
    std::string source = "simulator";  ///< "simulator" or "replay"
    double sample_rate_hz = 1e6;
    int adc_bits = 16;
    double full_scale_v = 10.0;        ///< ADC input range ±full_scale_v
    double shunt_ohm = 10000.0;        ///< sensing resistor (article: MLT 10 kΩ)
    double duration_s = 20.0;          ///< simulated run length (replay: 0 = whole file)
    std::string replay_file;           ///< replay: recording path (relative to the study)
    unsigned seed = 1;
    double mains_hz = 50.0;
    std::vector<double> mains_ma = {0.02, 0.006, 0.004}; ///< pickup at 50 Hz, 100 Hz, 150 Hz...
    double transition_s = 0.3;
};

struct Records
{
    double length_s = 1.0;  ///< article: 1.0–1.5 s
    double period_s = 1.0;  ///< article: 1.0–2.0 s
};

struct Band
{
    double low_hz = 0.0;
    double high_hz = 0.0;
};

struct Analysis
{
    double low_hz = 1.0;        ///< analysis band (article: 1–10 000 Hz)
    double high_hz = 10000.0;
    double segment_s = 0.25;    ///< Welch segment (resolution ≈ 1/segment_s)
    double overlap = 0.5;
    std::string window = "hann"; ///< hann, hamming, blackman, flattop, rectangular
    std::vector<Band> bands;     ///< band powers
};

struct Detection
{
    double reference_s = 4.0;   ///< simulated seconds per state to learn its signature
    int confirm_records = 1;    ///< a new state must be seen in this many records in a row
    double reject_distance = 6.0; ///< farther than this from every state: "unknown"
};

struct Study
{
    std::string name;
    std::string description;
    Acquisition acquisition;
    Records records;
    Analysis analysis;
    std::vector<StateSignature> states;
    std::vector<ScheduleStep> schedule;
    Detection detection;
    bool record = false;        ///< write the HDF5 recording (CLI: into --out)
};

/// Parse and validate; errors name `source` and the field.
Study parseStudy(const Json& json, const std::string& source);
/// The default analysis bands (decades of the 1–10 000 Hz band, split at 50 Hz mains).
std::vector<Band> defaultBands(double low_hz, double high_hz);
Json toJson(const Study& study);

} // namespace verstak::plasma
