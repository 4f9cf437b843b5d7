#include "lamps/analysis.h"

#include "common/error.h"
#include "common/output.h"
#include "lamps/illuminants.h"

#include <cmath>

namespace verstak::lamps {

double powerFactorOf(double powerW, double voltageV, double currentA)
{
    return powerW / (voltageV * currentA);
}

LampAnalysis analyzeLamp(const Spectrum& spectrum, const Electrical& electrical, const AnalysisOptions& options)
{
    LampAnalysis a;
    a.spectrum = spectrum;
    a.white = options.white;
    a.notes = spectrum.notes;

    a.xyz = tristimulus(spectrum);
    a.xy = chromaticity(a.xyz);
    a.uv = uv1960(a.xyz);
    a.uvPrime = uvPrime1976(a.xyz);
    a.cct = cctOhno2013(a.uv);
    if (!a.cct)
        a.notes.push_back("no CCT: the chromaticity is not near the Planckian locus between 1000 K and 100000 K");
    else if (std::abs(a.cct->duv) > 0.05)
        a.notes.push_back("|Duv| = " + formatNumber(std::abs(a.cct->duv), 3) +
                          " > 0.05: CCT is not meaningful this far from the Planckian locus (CIE 015:2018 §9.5)");

    try
    {
        a.dominant = dominantWavelength(a.xy, whitePointChromaticity(options.white));
    }
    catch (const NumericError& e)
    {
        a.notes.push_back(std::string("no dominant wavelength: ") + e.what());
    }

    if (a.cct)
    {
        try
        {
            a.cri = colourRenderingIndex(spectrum);
            if (!a.cri->referenceAcceptable)
                a.notes.push_back("CIE 13.3: the chromaticity differs from the reference by DC = " +
                                  formatNumber(a.cri->chromaticityDifference, 3) +
                                  " ≥ 5.4e-3 (§5.3), so Ra is not strictly valid for this lamp");
        }
        catch (const NumericError& e)
        {
            a.notes.push_back(std::string("no CIE 13.3 CRI: ") + e.what());
        }
        try
        {
            a.tm30 = tm30(spectrum);
        }
        catch (const NumericError& e)
        {
            a.notes.push_back(std::string("no TM-30: ") + e.what());
        }
    }
    else
        a.notes.push_back("no CRI and no TM-30: both need a CCT for their reference illuminant");

    a.fluxLm = luminousFlux(spectrum);
    if (!a.fluxLm)
        a.notes.push_back("relative spectrum: luminous flux and efficacy need an absolute spectrum in W/nm");
    if (electrical.powerW && a.fluxLm)
        a.efficacyLmPerW = *a.fluxLm / *electrical.powerW;
    else if (a.fluxLm && !electrical.powerW)
        a.notes.push_back("no efficacy: the measured power P is not given");
    if (electrical.powerW && electrical.voltageV && electrical.currentA)
    {
        a.powerFactor = powerFactorOf(*electrical.powerW, *electrical.voltageV, *electrical.currentA);
        if (*a.powerFactor > 1.0)
        {
            a.warnings.push_back("power factor P/(U·I) = " + formatNumber(*a.powerFactor, 4) +
                                 " exceeds 1: P, U and I cannot all be right");
            a.notes.push_back(a.warnings.back());
        }
    }
    else if (electrical.powerW || electrical.voltageV || electrical.currentA)
        a.notes.push_back("no power factor: it needs all of P, U and I");

    try
    {
        a.photon = photonQuantities(spectrum, electrical.powerW);
        if (!spectrum.isAbsolute())
            a.notes.push_back("relative spectrum: PPF, the band photon fluxes and µmol/J need an absolute spectrum "
                              "(or a measured luminous or radiant flux to scale it); fractions and PPFD/klx are given");
        else if (!electrical.powerW)
            a.notes.push_back("no PPF efficacy: the measured power P is not given");
    }
    catch (const NumericError& e)
    {
        a.notes.push_back(std::string("no photon quantities: ") + e.what());
    }

    if (options.renderColours)
    {
        std::optional<Spectrum> reference;
        if (a.cri)
        {
            reference = criReferenceIlluminant(a.cri->cctK, {360, 830, 1});
            a.colourReference = reference->name() + " (the CIE 13.3 reference of this lamp)";
        }
        else
        {
            reference = illuminantD65({360, 830, 1});
            a.colourReference = "CIE D65 (no CCT-matched reference exists for this lamp)";
        }
        a.colours = renderColours(spectrum, *reference, articleTestColours());
    }
    return a;
}

namespace {

Json optionalNumber(const std::optional<double>& value)
{
    if (!value || !std::isfinite(*value))
        return nullptr;
    return *value;
}

} // namespace

Json analysisJson(const LampAnalysis& a)
{
    Json R = nullptr;
    if (a.cri)
    {
        R = Json::array();
        for (double r : a.cri->R)
            R.push_back(r);
    }
    std::string note;
    for (const auto& n : a.notes)
        note += (note.empty() ? "" : "; ") + n;
    if (a.dominant && a.dominant->complementary)
        note += (note.empty() ? "" : "; ") + std::string("dominant_wavelength_nm is a complementary wavelength (purple side)");
    note += (note.empty() ? "" : "; ") + std::string("CCT/Duv by Ohno 2013; dominant wavelength against ") +
            whitePointName(a.white);
    Json result = {
        {"x", a.xy.x},
        {"y", a.xy.y},
        {"u_prime", a.uvPrime.u},
        {"v_prime", a.uvPrime.v},
        {"cct_K", a.cct ? Json(a.cct->cctK) : Json(nullptr)},
        {"duv", a.cct ? Json(a.cct->duv) : Json(nullptr)},
        {"Ra", a.cri ? Json(a.cri->Ra) : Json(nullptr)},
        {"R", R},
        {"Rf", a.tm30 ? Json(a.tm30->Rf) : Json(nullptr)},
        {"Rg", a.tm30 ? Json(a.tm30->Rg) : Json(nullptr)},
        {"dominant_wavelength_nm", a.dominant ? Json(a.dominant->wavelengthNm) : Json(nullptr)},
        {"purity", a.dominant ? Json(a.dominant->purity) : Json(nullptr)},
        {"flux_lm", optionalNumber(a.fluxLm)},
        {"efficacy_lm_per_W", optionalNumber(a.efficacyLmPerW)},
        {"power_factor", optionalNumber(a.powerFactor)},
        {"note", note},
    };
    const auto& bands = photonBands();
    const PhotonQuantities* q = a.photon ? &*a.photon : nullptr;
    result["ppf_umol_per_s"] = q ? optionalNumber(q->ppfUmolPerS) : Json(nullptr);
    for (std::size_t b = 0; b < bands.size(); ++b)
    {
        result[std::string(bands[b].id) + "_umol_per_s"] = q ? optionalNumber(q->bandUmolPerS[b]) : Json(nullptr);
        result[std::string(bands[b].id) + "_fraction"] = q ? Json(q->bandFraction[b]) : Json(nullptr);
    }
    result["par_fraction"] = q ? Json(q->parFraction) : Json(nullptr);
    result["ppf_efficacy_umol_per_J"] = q ? optionalNumber(q->ppfEfficacyUmolPerJ) : Json(nullptr);
    result["ppfd_per_klx"] = q ? optionalNumber(q->ppfdPerKlx) : Json(nullptr);
    return result;
}

} // namespace verstak::lamps
