// bench_lamps: time the full analysis of a 1 nm lamp spectrum — CCT/Duv, CIE 13.3 Ra and
// R1…R14, TM-30 Rf/Rg and the photon quantities (PAR share, PPFD per klx) — for one
// spectrum and for a batch, and run the NumPy peer (tests/bench/lamps_numpy.py) on the
// very same spectra in the same run. The chain without the photon quantities is timed
// too, so their cost shows next to the rest.
//
//   bench_lamps [--python-peer tests/bench/lamps_numpy.py] [--python EXE] [--min-time S]
//               [--batch N]
//
// The spectra are CIE F11 (tri-band) interpolated to 380–780 nm at 1 nm (Sprague, negative
// overshoot set to 0) and N variants of it with the red band scaled 0.5…1.5, written to a
// CSV in a temporary directory for the peer. Both sides print their numbers for the first
// spectrum, so agreement is visible next to speed.
#include "io/json.h"
#include "lamps/colorimetry.h"
#include "lamps/cri.h"
#include "lamps/illuminants.h"
#include "lamps/photon.h"
#include "lamps/tm30.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace verstak::lamps;

namespace {

struct Numbers
{
    double cct = 0, duv = 0, Ra = 0, R9 = 0, Rf = 0, Rg = 0, par = 0, ppfdPerKlx = 0;
};

/// The chain being timed: tristimulus → CCT (Ohno 2013) → CIE 13.3 → TM-30 → photons.
Numbers analyse(const Spectrum& spectrum, bool photons = true)
{
    Numbers n;
    const auto cct = cctOhno2013(uv1960(tristimulus(spectrum)));
    if (!cct)
        throw std::runtime_error("no CCT");
    n.cct = cct->cctK;
    n.duv = cct->duv;
    const CriResult cri = colourRenderingIndex(spectrum);
    n.Ra = cri.Ra;
    n.R9 = cri.R[8];
    const Tm30Result t = tm30(spectrum);
    n.Rf = t.Rf;
    n.Rg = t.Rg;
    if (photons)
    {
        const PhotonQuantities q = photonQuantities(spectrum, std::nullopt);
        n.par = q.parFraction;
        n.ppfdPerKlx = *q.ppfdPerKlx;
    }
    return n;
}

/// Seconds per analysis of `spectrum`, repeated for at least `minTime` s.
double timeSingle(const Spectrum& spectrum, double minTime, bool photons)
{
    using Clock = std::chrono::steady_clock;
    int runs = 0;
    const auto start = Clock::now();
    double elapsed = 0.0;
    while (elapsed < minTime || runs < 3)
    {
        volatile double sink = analyse(spectrum, photons).Rf;
        (void)sink;
        ++runs;
        elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    }
    return elapsed / runs;
}

std::vector<Spectrum> makeSpectra(int batch)
{
    const WavelengthGrid grid{380, 780, 1};
    std::vector<double> base = fluorescent(11).sample(grid, Interpolation::Sprague);
    for (double& v : base)
        v = std::max(v, 0.0);
    std::vector<Spectrum> spectra = {Spectrum::onGrid(grid, base, SpectrumUnit::Relative, "F11 at 1 nm")};
    for (int k = 0; k < batch; ++k)
    {
        const double redScale = 0.5 + static_cast<double>(k) / std::max(1, batch - 1);
        std::vector<double> values = base;
        for (std::size_t i = 0; i < values.size(); ++i)
            if (grid.wavelength(i) >= 590)
                values[i] *= redScale;
        spectra.push_back(Spectrum::onGrid(grid, values));
    }
    return spectra;
}

std::string runPeer(const std::string& python, const std::string& script, const std::string& csv, double minTime)
{
    const std::string tables = std::string(VERSTAK_SOURCE_DIR) + "/resources/colorimetry";
    const std::string command = python + " '" + script + "' '" + tables + "' '" + csv + "' " + std::to_string(minTime) +
                                " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe)
        return {};
    std::string output;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe))
        output += buffer;
    const int status = pclose(pipe);
    if (status != 0)
        std::cerr << std::flush << "bench_lamps: the NumPy peer failed (" << status << "):\n" << output;
    return status == 0 ? output : std::string{};
}

void row(const char* name, const Numbers& n, double seconds, double batchRate)
{
    std::printf("%-22s %9.2f %9.5f %7.2f %7.2f %7.2f %7.2f %12.1f %12.1f\n", name, n.cct, n.duv, n.Ra, n.R9, n.Rf, n.Rg,
                seconds * 1e6, batchRate);
}

} // namespace

int main(int argc, char** argv)
{
    std::string peer = std::string(VERSTAK_SOURCE_DIR) + "/tests/bench/lamps_numpy.py";
    // Debian's python3-numpy (scripts/setup) lives with /usr/bin/python3; a python3 found
    // first on PATH (pyenv, venv) may lack NumPy.
    std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    double minTime = 1.0;
    int batch = 200;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc)
            {
                std::cerr << "bench_lamps: " << arg << " needs a value\n";
                std::exit(64);
            }
            return argv[++i];
        };
        if (arg == "--python-peer")
            peer = value();
        else if (arg == "--python")
            python = value();
        else if (arg == "--min-time")
            minTime = std::stod(value());
        else if (arg == "--batch")
            batch = std::max(1, std::stoi(value()));
        else
        {
            std::cerr << "usage: bench_lamps [--python-peer FILE] [--python EXE] [--min-time S] [--batch N]\n";
            return 64;
        }
    }

    const std::vector<Spectrum> spectra = makeSpectra(batch);
    const Numbers first = analyse(spectra.front()); // also builds the cached tables

    using Clock = std::chrono::steady_clock;
    // Interleaved, so a change of the machine's load hits both variants alike.
    double single = 0.0, withoutPhotons = 0.0;
    for (int round = 0; round < 3; ++round)
    {
        withoutPhotons += timeSingle(spectra.front(), minTime / 3, false) / 3;
        single += timeSingle(spectra.front(), minTime / 3, true) / 3;
    }
    const auto batchStart = Clock::now();
    for (std::size_t k = 1; k < spectra.size(); ++k)
    {
        volatile double sink = analyse(spectra[k]).Rf;
        (void)sink;
    }
    const double batchSeconds = std::chrono::duration<double>(Clock::now() - batchStart).count();

    // The same spectra for the peer (the first column is the single-spectrum case).
    const auto dir = std::filesystem::temp_directory_path() / ("verstak_bench_lamps_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto csv = (dir / "spectra.csv").string();
    {
        std::ofstream out(csv);
        out.precision(17);
        out << "wavelength_nm";
        for (std::size_t k = 0; k < spectra.size(); ++k)
            out << ",s" << k;
        out << "\n";
        for (std::size_t i = 0; i < spectra.front().size(); ++i)
        {
            out << spectra.front().wavelengths()[i];
            for (const auto& s : spectra)
                out << "," << s.values()[i];
            out << "\n";
        }
    }
    const std::string peerOutput = runPeer(python, peer, csv, minTime);
    std::filesystem::remove_all(dir);

    std::printf("# bench_lamps: full analysis of a 1 nm spectrum (380–780 nm, 401 samples): CCT/Duv (Ohno 2013), "
                "CIE 13.3 Ra + R1…R14, TM-30 Rf/Rg (99 CES, CAM02-UCS)\n");
    std::printf("# batch: %d variants of CIE F11 (red band ×0.5…1.5)\n", batch);
    std::printf("%-22s %9s %9s %7s %7s %7s %7s %12s %12s\n", "# implementation", "CCT, K", "Duv", "Ra", "R9", "Rf", "Rg",
                "µs/spectrum", "spectra/s");
    row("Verstak C++", first, single, batch / batchSeconds);
    std::printf("# photon quantities: PAR share %.6f, PPFD %.4f µmol m⁻² s⁻¹ per klx; the chain without them "
                "%.1f µs, so they add %.1f %%\n",
                first.par, first.ppfdPerKlx, withoutPhotons * 1e6, 100.0 * (single / withoutPhotons - 1.0));
    if (!peerOutput.empty())
    {
        try
        {
            const auto j = verstak::Json::parse(peerOutput.substr(peerOutput.find('{')));
            const auto& f = j["first"];
            Numbers n{f["cct_K"], f["duv"], f["Ra"], f["R"][8], f["Rf"], f["Rg"]};
            const std::string name = "NumPy " + j["numpy"].get<std::string>();
            row(name.c_str(), n, j["seconds_per_spectrum"].get<double>(),
                j["batch_spectra"].get<double>() / j["batch_seconds"].get<double>());
            std::printf("# speed-up of C++ over NumPy: %.1f× per spectrum; |ΔRa| = %.2g, |ΔRf| = %.2g, |ΔCCT| = %.2g K, "
                        "|ΔPAR share| = %.2g, |ΔPPFD/klx| = %.2g\n",
                        j["seconds_per_spectrum"].get<double>() / single, std::abs(n.Ra - first.Ra),
                        std::abs(n.Rf - first.Rf), std::abs(n.cct - first.cct),
                        std::abs(f["par_fraction"].get<double>() - first.par),
                        std::abs(f["ppfd_per_klx"].get<double>() - first.ppfdPerKlx));
        }
        catch (const std::exception& e)
        {
            std::cerr << "bench_lamps: cannot read the peer's answer: " << e.what() << "\n" << peerOutput;
            return 1;
        }
    }
    else
        std::printf("# NumPy peer not run (python3 with numpy missing? scripts/setup installs python3-numpy)\n");
    return 0;
}
