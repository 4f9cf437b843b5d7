// Signal processing of the current channel: the decimator that brings the ADC rate down
// to the analysis band, windows, and the Welch spectrum on FFTW plans made once.
//
// Decimation: the analysis band is 1–10 000 Hz while the ADC runs at ≥ 1 MS/s, so the
// record is low-pass filtered and decimated (cascade of polyphase FIR stages, Kaiser-window
// designs, ≥ 90 dB stop band, factors ≤ 10 each) to a rate ≥ 2.5 × the band's top before
// the FFT. Each stage keeps its delay line across blocks, so a stream decimates the same
// however it is cut into blocks.
#pragma once

#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace verstak::plasma {

/// Coefficients of a windowed-sinc low-pass with cut-off `cutoff` (fraction of the sample
/// rate, < 0.5), `taps` long, Kaiser window with `beta`; unit gain at DC.
std::vector<double> lowPassKaiser(int taps, double cutoff, double beta);

/// Integer decimation in stages. decimation() == 1 passes samples through.
class Decimator
{
public:
    /// From `inputRate` to the lowest rate ≥ `minOutputRate` reachable with stage factors
    /// 2…10, keeping `passband_hz` (≤ 0.4 × output rate) free of aliases.
    Decimator(double inputRate, double minOutputRate, double passband_hz);
    ~Decimator();
    Decimator(Decimator&&) noexcept;
    Decimator& operator=(Decimator&&) noexcept;

    int decimation() const { return total_; }
    double outputRate() const { return inputRate_ / total_; }
    const std::vector<int>& stageFactors() const { return factors_; }
    /// Filter taps of every stage (for the benchmark's work estimate).
    int tapCount() const;
    /// Feed `n` samples (scaled by `scale`); appends the output samples to `out`.
    void process(const std::int32_t* in, std::size_t n, double scale, std::vector<double>& out);
    void process(const double* in, std::size_t n, std::vector<double>& out);
    void reset();

private:
    struct Stage;
    double inputRate_;
    int total_ = 1;
    std::vector<int> factors_;
    std::vector<std::unique_ptr<Stage>> stages_;
    std::vector<double> scratch_[2];
    std::vector<double> converted_;
};

enum class WindowKind { Rectangular, Hann, Hamming, Blackman, FlatTop };
WindowKind windowFromName(const std::string& name);
std::vector<double> makeWindow(WindowKind kind, std::size_t n);

/// Welch power spectral density and window-corrected amplitude spectrum of records of one
/// length, with one FFTW real-to-complex plan made on construction and reused.
class WelchSpectrum
{
public:
    /// `segment` samples per FFT, overlapping by `overlap` (0…0.9), at `sampleRate`.
    WelchSpectrum(std::size_t segment, double overlap, WindowKind window, double sampleRate);
    ~WelchSpectrum();
    WelchSpectrum(const WelchSpectrum&) = delete;
    WelchSpectrum& operator=(const WelchSpectrum&) = delete;

    struct Result
    {
        std::vector<double> frequency_hz; ///< bin centres 0 … fs/2
        std::vector<double> psd;          ///< one-sided PSD, unit²/Hz (mean of segments)
        std::vector<double> amplitude;    ///< one-sided peak amplitude (coherent-gain corrected)
        double mean = 0.0;                ///< the record's mean (removed before the FFT)
        int segments = 0;
    };
    /// Analyse `n` samples (n ≥ segment). The mean is removed first.
    void analyse(const double* x, std::size_t n, Result& out);

    std::size_t segment() const { return n_; }
    std::size_t hop() const { return hop_; }
    double resolution() const { return fs_ / double(n_); }
    /// Equivalent noise bandwidth of the window, in bins.
    double enbwBins() const { return enbw_; }

private:
    std::size_t n_;
    std::size_t hop_;
    double fs_;
    std::vector<double> window_;
    double sumW_ = 0.0;
    double sumW2_ = 0.0;
    double enbw_ = 1.0;
    double* in_ = nullptr;
    std::complex<double>* out_ = nullptr;
    void* plan_ = nullptr;
    std::vector<double> segmentBuffer_;
};

} // namespace verstak::plasma
