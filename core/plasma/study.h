// The Plasma study: how the discharge current is acquired (simulator, replay of a
// recording), how records are cut and analysed, the simulated process states and their
// schedule, and where the recording goes.
//
// Units: current in mA (the signal is the voltage over the 10 kΩ shunt; the ADC converts
// it with its full scale and bits), frequencies in Hz, times in s.
#pragma once

#include "io/json.h"

#include <limits>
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
    // The process around the discharge in this state (the temperature and optical channels
    // the simulator produces; process.h). At power scale p:
    double heat_gain_c = 0.0;        ///< steady-state temperature rise of the holder at p = 1, °C
    double cloud_mm = 0.0;           ///< most probable maximum cloud diameter at p = 1
    double cloud_ratio = 0.7;        ///< minimum / maximum diameter
    double pulsation_mm = 0.0;       ///< standard deviation of the diameter's random pulsation
    double pulsation_hz = 2.0;       ///< its bandwidth (AR(1) corner)
    double hardening = 1.0;          ///< share of the power that hardens the surface (0 = none)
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
    std::string source = "simulator";  ///< "simulator", "replay" or "none" (imported series only)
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
    int threads = 1;                   ///< 2: the source on a producer thread of its own (prefetch.h)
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

/// The density increment of the surface layer a run gains (a modelling choice: the article
/// measures Δρ_Σ and finds it inversely related to V_heat and T_max, without a formula):
///   Δρ_Σ = k · (1 − exp(−E / dose)) / (1 + V_heat / rate_scale + (T_max − T_ambient) / temperature_scale)
/// where E = ∫ p · hardening(state) dt is the hardening dose in seconds at power scale 1.
struct Hardness
{
    double k = 0.4;
    double dose_s = 15.0;
    double rate_scale_c_s = 4.0;
    double temperature_scale_c = 400.0;
};

/// The plant around the discharge for the simulated temperature and optical channels:
/// the holder heats as a first-order lag towards ambient + Σ w_state · heat_gain_c · p, the
/// thermocouple lags it (first order) and is read at `temperature_rate_hz` with the ADC's
/// resolution (article: ADAM-4018, 1 Hz, 0.1 °C); the camera films the cloud at
/// `frames_per_s` (article: 25 Hz).
struct Process
{
    double ambient_c = 20.0;
    double thermal_tau_s = 30.0;
    double sensor_lag_s = 1.5;
    double temperature_rate_hz = 1.0;
    double temperature_resolution_c = 0.1;
    double temperature_noise_c = 0.03;
    double frames_per_s = 25.0;
    double diameter_noise_mm = 0.05;
    double power_scale = 1.0;        ///< the operator's power setting for a simulated run
    Hardness hardness;
};

/// Where an imported series comes from: a file (relative to the study) or inline CSV text.
struct SeriesSource
{
    std::string file;
    std::string csv;
    bool empty() const { return file.empty() && csv.empty(); }
};

/// Cloud diameters measured from an image sequence (PNG/JPEG frames of the glowing cloud).
struct FrameSequence
{
    std::string folder;              ///< relative to the study; frames in name order
    double mm_per_px = 0.25;
    double threshold = 0.5;          ///< between background (0) and peak (1) brightness
};

/// One hardening experiment: its temperature series, its cloud diameters (a series or
/// frames) and the measured density increment Δρ_Σ (from microhardness; NaN = not measured).
struct Trial
{
    std::string name;
    SeriesSource temperature;
    SeriesSource diameters;
    FrameSequence frames;            ///< used when frames.folder is set
    double density_increment = std::numeric_limits<double>::quiet_NaN();
};

/// The supervisory loop in simulation (supervisor.h): a PI controller on the power supply
/// holds the heating rate at a target while the state detector watches; an alarm state
/// cuts the power and lowers its ceiling, a state below the stable discharge raises its floor.
struct Supervisor
{
    std::vector<double> target_rates_c_s = {0.5, 1.0, 2.0, 3.0, 4.0};
    double duration_s = 60.0;
    double sample_rate_hz = 50000.0; ///< the simulated current's rate in the loop runs
    double rate_window_s = 6.0;      ///< heating rate estimated over this window of the thermocouple
    double kp = 0.05;                ///< power scale per °C/s of rate error
    double ki = 0.01;                ///< power scale per °C/s per s
    /// Feed-forward from the nominal plant: p_ff = (T − T_ambient + thermal_tau_s · target) / model_gain_c,
    /// the power that holds the target on a plant of that heat gain (0 = no feed-forward).
    double model_gain_c = 0.0;
    double power_min = 0.2, power_max = 2.5;
    double power_start = 0.6;        ///< the first power without a plant model (with one: its feed-forward)
    std::string base_state;          ///< the stable discharge ("" = the schedule's second state)
    std::string low_state;           ///< entered below low_power ("" = none)
    double low_power = 0.0;
    std::string high_state;          ///< entered above high_power (an alarm state, typically)
    double high_power = 1e9;
    double high_onset_s = 2.0;       ///< the high state starts after this long above high_power
    double backoff = 0.85;           ///< on an alarm: power and ceiling × backoff
    struct Disturbance
    {
        double at_s = 0.0;
        double heat_factor = 1.0;    ///< the plasma/surface heats this much more from now on
        double high_power_factor = 1.0; ///< the alarm state's threshold moves by this factor
    };
    std::vector<Disturbance> disturbances;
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
    bool hasProcess = false;    ///< "process" given: the simulator also makes temperature and diameters
    Process process;
    std::vector<Trial> trials;
    bool hasSupervisor = false;
    Supervisor supervisor;
};

/// Parse and validate; errors name `source` and the field.
Study parseStudy(const Json& json, const std::string& source);
/// The default analysis bands (decades of the 1–10 000 Hz band, split at 50 Hz mains).
std::vector<Band> defaultBands(double low_hz, double high_hz);
Json toJson(const Study& study);

} // namespace verstak::plasma
