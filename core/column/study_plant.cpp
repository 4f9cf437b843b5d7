// The plant part of the column study: the mixture (components, VLE) and the columns.
#include "column/study_plant.h"

#include "column/study_fields.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace verstak::column {
using namespace fields;

namespace {

ComponentSpec parseComponent(const JsonField& f, VleModel vle)
{
    if (f.json().is_string()) {
        const std::string name = f.string();
        auto known = databankComponent(name);
        if (!known) {
            std::string names;
            for (const std::string& n : databankNames())
                names += (names.empty() ? "" : ", ") + n;
            f.fail("'" + name + "' is not in the built-in databank (" + names +
                   "); give the component as an object with its data");
        }
        if (vle == VleModel::ConstantAlpha)
            f.fail("constant relative volatility needs each component's \"alpha\": give an object");
        return *known;
    }
    ComponentSpec c;
    c.name = identifier(f["name"]);
    if (vle == VleModel::ConstantAlpha) {
        rejectUnknownFields(f, {"name", "alpha", "molar_mass_kg_kmol"});
        c.alpha = positive(f["alpha"]);
        c.molarMass = optionalPositive(f, "molar_mass_kg_kmol", 0.0);
        return c;
    }
    rejectUnknownFields(f, {"name", "molar_mass_kg_kmol", "normal_boiling_point_K", "vapour_pressure",
                            "heat_of_vaporisation"});
    if (!f.has("vapour_pressure") && !f.has("heat_of_vaporisation") && !f.has("molar_mass_kg_kmol")) {
        if (auto known = databankComponent(c.name))
            return *known;
    }
    c.molarMass = positive(f["molar_mass_kg_kmol"]);
    c.normalBoilingPoint = positive(f["normal_boiling_point_K"]);
    const JsonField vp = f["vapour_pressure"];
    rejectUnknownFields(vp, {"equation", "coefficients"});
    c.vapourPressureEq = vp["equation"].integer();
    if (c.vapourPressureEq != 10 && c.vapourPressureEq != 101)
        vp["equation"].fail("use ChemSep equation 10 (exp(A − B/(T + C))) or 101 (exp(A + B/T + C ln T + D T^E))");
    const std::vector<double> a = vp["coefficients"].numbers();
    const std::size_t need = c.vapourPressureEq == 10 ? 3 : 5;
    if (a.size() != need)
        vp["coefficients"].fail("equation " + std::to_string(c.vapourPressureEq) + " has " + std::to_string(need) +
                                " coefficients, found " + std::to_string(a.size()));
    std::copy(a.begin(), a.end(), c.vapourPressure.begin());
    const JsonField hv = f["heat_of_vaporisation"];
    rejectUnknownFields(hv, {"tc_K", "coefficients"});
    c.criticalT = positive(hv["tc_K"]);
    const std::vector<double> h = hv["coefficients"].numbers();
    if (h.size() != 5)
        hv["coefficients"].fail("ChemSep equation 106 has 5 coefficients A…E, found " + std::to_string(h.size()));
    std::copy(h.begin(), h.end(), c.heatOfVaporisation.begin());
    if (!(c.heatOfVaporisation[0] > 0.0))
        hv["coefficients"].fail("A must be positive (J/kmol)");
    const double p = vapourPressure(c, c.normalBoilingPoint);
    if (!(std::isfinite(p) && p > 0.0) || std::abs(std::log(p / 101325.0)) > 0.5)
        f["normal_boiling_point_K"].fail("the vapour-pressure correlation gives " + formatNumber(p) + " Pa there, not "
                                         "about 101.3 kPa: check the coefficients (T in K, Pa)");
    return c;
}

void parseLiquid(const JsonField& f, ColumnSpec& c)
{
    if (!f.has("liquid_dynamics"))
        return;
    const std::string model = f["liquid_dynamics"].string();
    if (model == "francis") {
        c.liquid = LiquidModel::Francis;
    } else if (model == "linear") {
        c.liquid = LiquidModel::Linear;
        c.tauL_s = positive(f["tau_L_s"]);
        c.lambda = f.has("lambda") ? f["lambda"].number() : 0.0;
        if (std::abs(c.lambda) >= 1.0)
            f["lambda"].fail("the vapour effect λ must lie in (−1, 1), got " + formatNumber(c.lambda));
    } else {
        f["liquid_dynamics"].fail("unknown model '" + model + "' (use francis or linear)");
    }
    if (c.liquid == LiquidModel::Francis && (f.has("tau_L_s") || f.has("lambda")))
        f["liquid_dynamics"].fail("tau_L_s and lambda belong to the linear model");
}

void parseLevels(const JsonField& f, ColumnSpec& c)
{
    const std::string model = f.stringOr("level_control", "p");
    if (model == "p")
        c.levelControl = LevelControl::Proportional;
    else if (model == "ideal")
        c.levelControl = LevelControl::Ideal;
    else
        f["level_control"].fail("unknown level control '" + model + "' (use p or ideal)");
    c.drumGain_per_h = optionalPositive(f, "drum_gain_per_h", c.drumGain_per_h);
    c.reboilerGain_per_h = optionalPositive(f, "reboiler_gain_per_h", c.reboilerGain_per_h);
}

void parseFlooding(const JsonField& f, ColumnSpec& c, const std::vector<ComponentSpec>& components, VleModel vle)
{
    auto flooding = f.optional("flooding");
    if (!flooding)
        return;
    rejectUnknownFields(*flooding, {"diameter_m", "capacity_factor_Pa05", "vapour_density_kg_m3"});
    c.diameter_m = positive((*flooding)["diameter_m"]);
    c.capacityFactor_Pa05 = optionalPositive(*flooding, "capacity_factor_Pa05", c.capacityFactor_Pa05);
    c.vapourDensity_kg_m3 = optionalPositive(*flooding, "vapour_density_kg_m3", 0.0);
    const bool masses = std::all_of(components.begin(), components.end(),
                                    [](const ComponentSpec& s) { return s.molarMass > 0.0; });
    if (!masses)
        flooding->fail("the vapour load needs every component's molar_mass_kg_kmol");
    if (vle == VleModel::ConstantAlpha && c.vapourDensity_kg_m3 == 0.0)
        (*flooding)["vapour_density_kg_m3"].fail("constant relative volatility has no temperatures: give the "
                                                 "vapour density");
}

} // namespace

int ColumnSpec::stageCount() const
{
    return packingHeight_m > 0.0 ? static_cast<int>(std::lround(packingHeight_m / hetp_m)) : stages;
}

std::vector<ComponentSpec> parseComponents(const JsonField& root, VleModel vle)
{
    std::vector<ComponentSpec> components;
    if (!root.has("components")) {
        if (vle == VleModel::ConstantAlpha)
            root["components"].fail("constant relative volatility needs the components with their \"alpha\"");
        for (const char* name : {"MEA", "DEA", "TEA"})
            components.push_back(*databankComponent(name));
        return components;
    }
    const JsonField list = root["components"];
    if (list.size() < 2 || list.size() > 20)
        list.fail("expected 2 to 20 components, found " + std::to_string(list.size()));
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
        components.push_back(parseComponent(list[i], vle));
        if (!names.insert(components.back().name).second)
            list[i].fail("component '" + components.back().name + "' is listed twice");
        if (vle == VleModel::ConstantAlpha && i > 0 && !(components[i].alpha < components[i - 1].alpha))
            list[i]["alpha"].fail("components go from the lightest to the heaviest: alpha must fall, " +
                                  formatNumber(components[i].alpha) + " is not below " +
                                  formatNumber(components[i - 1].alpha));
    }
    if (vle == VleModel::Raoult)
        for (std::size_t i = 1; i < components.size(); ++i)
            if (!(saturationTemperature(components[i], 101325.0) > saturationTemperature(components[i - 1], 101325.0)))
                list[i].fail("components go from the lightest to the heaviest: " + components[i].name +
                             " boils below " + components[i - 1].name);
    return components;
}

ColumnSpec parseColumn(const JsonField& f, int index, const std::vector<ComponentSpec>& components, VleModel vle)
{
    rejectUnknownFields(f, {"name", "stages", "packing_height_m", "hetp_m", "feed_stage", "pressure_kPa",
                            "stage_holdup_kmol", "drum_holdup_kmol", "reboiler_holdup_kmol", "heating",
                            "reboiler_ua_kW_K", "steam_header_MPa", "boilup_max_kmol_h", "xd_target", "xw_target",
                            "reflux_ratio", "alpha_min", "alpha_max", "reflux_kmol_h", "boilup_kmol_h",
                            "distillate_max_kmol_h", "reflux_max_kmol_h", "bottoms_max_kmol_h", "liquid_dynamics",
                            "tau_L_s", "lambda", "level_control", "drum_gain_per_h", "reboiler_gain_per_h",
                            "flooding"});
    ColumnSpec c;
    const std::string light = components[static_cast<std::size_t>(index)].name;
    c.name = f.stringOr("name", "Column " + std::to_string(index + 1) + " — " + light + " overhead");
    if (f.has("stages")) {
        if (f.has("packing_height_m") || f.has("hetp_m"))
            f["stages"].fail("give either stages or packing_height_m with hetp_m, not both");
        c.packingHeight_m = 0.0;
        c.hetp_m = 0.0;
        c.stages = f["stages"].integer();
        if (c.stages < 2 || c.stages > 200)
            f["stages"].fail("the model needs 2 to 200 equilibrium stages, found " + std::to_string(c.stages));
    } else {
        c.packingHeight_m = positive(f["packing_height_m"]);
        c.hetp_m = positive(f["hetp_m"]);
        const double stages = std::round(c.packingHeight_m / c.hetp_m);
        if (stages < 2 || stages > 200)
            f["hetp_m"].fail("packing height / HETP gives " + formatNumber(stages) +
                             " equivalent stages; the model needs 2 to 200");
        c.stages = static_cast<int>(stages);
    }
    const int stages = c.stageCount();
    c.feedStage = f["feed_stage"].integer();
    if (c.feedStage < 1 || c.feedStage > stages)
        f["feed_stage"].fail("must be between 1 and the number of stages " + std::to_string(stages));
    if (vle == VleModel::Raoult) {
        c.pressure_kPa = positive(f["pressure_kPa"]);
        if (c.pressure_kPa > 101.325)
            f["pressure_kPa"].fail("the columns run under vacuum; " + formatNumber(c.pressure_kPa) +
                                   " kPa is above atmospheric");
    } else if (f.has("pressure_kPa")) {
        f["pressure_kPa"].fail("constant relative volatility does not depend on the pressure; leave it out");
    }
    c.stageHoldup_kmol = optionalPositive(f, "stage_holdup_kmol", c.stageHoldup_kmol);
    c.drumHoldup_kmol = optionalPositive(f, "drum_holdup_kmol", c.drumHoldup_kmol);
    c.reboilerHoldup_kmol = optionalPositive(f, "reboiler_holdup_kmol", c.reboilerHoldup_kmol);

    const std::string heating = f.stringOr("heating", "steam");
    if (heating == "steam") {
        if (vle != VleModel::Raoult)
            f["heating"].fail("steam heating needs the bottom temperature: use Raoult VLE or heating \"boilup\"");
        if (f.has("boilup_max_kmol_h"))
            f["boilup_max_kmol_h"].fail("belongs to heating \"boilup\"");
        c.heating = Heating::Steam;
        c.reboilerUA_kW_per_K = optionalPositive(f, "reboiler_ua_kW_K", c.reboilerUA_kW_per_K);
        c.steamHeader_MPa = optionalPositive(f, "steam_header_MPa", c.steamHeader_MPa);
        if (c.steamHeader_MPa > 20.0)
            f["steam_header_MPa"].fail("must be below 20 MPa (saturated steam)");
    } else if (heating == "boilup") {
        for (const char* key : {"reboiler_ua_kW_K", "steam_header_MPa"})
            if (f.has(key))
                f[key].fail("belongs to heating \"steam\"");
        c.heating = Heating::Boilup;
        c.boilupMax_kmol_h = positive(f["boilup_max_kmol_h"]);
    } else {
        f["heating"].fail("unknown heating '" + heating + "' (use steam or boilup)");
    }

    c.xdTarget = fraction(f["xd_target"]);
    c.xwTarget = fraction(f["xw_target"]);
    if (c.xdTarget <= c.xwTarget)
        f.fail("impossible targets: xd_target " + formatNumber(c.xdTarget) + " must exceed xw_target " +
               formatNumber(c.xwTarget) + " (the light key goes overhead)");
    c.refluxRatio = optionalPositive(f, "reflux_ratio", c.refluxRatio);
    c.alphaMin = optionalPositive(f, "alpha_min", c.alphaMin);
    c.alphaMax = optionalPositive(f, "alpha_max", c.alphaMax);
    if (f.has("reflux_kmol_h") || f.has("boilup_kmol_h")) {
        c.designReflux_kmol_h = positive(f["reflux_kmol_h"]);
        c.designBoilup_kmol_h = positive(f["boilup_kmol_h"]);
        if (!(c.designBoilup_kmol_h > c.designReflux_kmol_h))
            f["boilup_kmol_h"].fail("the boil-up must exceed the reflux (D = V − L), got V " +
                                    formatNumber(c.designBoilup_kmol_h) + ", L " + formatNumber(c.designReflux_kmol_h));
        if (f.has("reflux_ratio"))
            f["reflux_ratio"].fail("the design flows reflux_kmol_h, boilup_kmol_h fix the reflux ratio; leave it out");
        c.refluxRatio = c.designReflux_kmol_h / (c.designBoilup_kmol_h - c.designReflux_kmol_h);
        if (!f.has("alpha_min"))
            c.alphaMin = std::min(c.alphaMin, 0.5 * c.refluxRatio);
        if (!f.has("alpha_max"))
            c.alphaMax = std::max(c.alphaMax, 2.0 * c.refluxRatio);
    }
    if (!(c.alphaMin < c.alphaMax) || c.refluxRatio < c.alphaMin || c.refluxRatio > c.alphaMax)
        f[f.has("reflux_ratio") ? "reflux_ratio" : "alpha_min"].fail(
            "needs alpha_min < alpha_max and the reflux ratio " + formatNumber(c.refluxRatio) + " between them");
    c.distillateMax_kmol_h = optionalPositive(f, "distillate_max_kmol_h", c.distillateMax_kmol_h);
    c.refluxMax_kmol_h = optionalPositive(f, "reflux_max_kmol_h", c.refluxMax_kmol_h);
    c.bottomsMax_kmol_h = optionalPositive(f, "bottoms_max_kmol_h", c.bottomsMax_kmol_h);
    parseLiquid(f, c);
    parseLevels(f, c);
    parseFlooding(f, c, components, vle);
    return c;
}

Json componentJson(const ComponentSpec& c, VleModel vle)
{
    if (vle == VleModel::ConstantAlpha) {
        Json j = {{"name", c.name}, {"alpha", c.alpha}};
        if (c.molarMass > 0.0)
            j["molar_mass_kg_kmol"] = c.molarMass;
        return j;
    }
    if (c.fromDatabank)
        return c.name;
    const std::size_t vpCount = c.vapourPressureEq == 10 ? 3 : 5;
    return {{"name", c.name},
            {"molar_mass_kg_kmol", c.molarMass},
            {"normal_boiling_point_K", c.normalBoilingPoint},
            {"vapour_pressure",
             {{"equation", c.vapourPressureEq},
              {"coefficients", std::vector<double>(c.vapourPressure.begin(), c.vapourPressure.begin() +
                                                                                 static_cast<long>(vpCount))}}},
            {"heat_of_vaporisation",
             {{"tc_K", c.criticalT},
              {"coefficients", std::vector<double>(c.heatOfVaporisation.begin(), c.heatOfVaporisation.end())}}}};
}

Json columnJson(const ColumnSpec& c, VleModel vle)
{
    Json j = {{"name", c.name}};
    if (c.packingHeight_m > 0.0) {
        j["packing_height_m"] = c.packingHeight_m;
        j["hetp_m"] = c.hetp_m;
    } else {
        j["stages"] = c.stages;
    }
    j["feed_stage"] = c.feedStage;
    if (vle == VleModel::Raoult)
        j["pressure_kPa"] = c.pressure_kPa;
    j["stage_holdup_kmol"] = c.stageHoldup_kmol;
    j["drum_holdup_kmol"] = c.drumHoldup_kmol;
    j["reboiler_holdup_kmol"] = c.reboilerHoldup_kmol;
    if (c.heating == Heating::Steam) {
        j["heating"] = "steam";
        j["reboiler_ua_kW_K"] = c.reboilerUA_kW_per_K;
        j["steam_header_MPa"] = c.steamHeader_MPa;
    } else {
        j["heating"] = "boilup";
        j["boilup_max_kmol_h"] = c.boilupMax_kmol_h;
    }
    j["xd_target"] = c.xdTarget;
    j["xw_target"] = c.xwTarget;
    if (c.designReflux_kmol_h > 0.0) {
        j["reflux_kmol_h"] = c.designReflux_kmol_h;
        j["boilup_kmol_h"] = c.designBoilup_kmol_h;
    } else {
        j["reflux_ratio"] = c.refluxRatio;
    }
    j["alpha_min"] = c.alphaMin;
    j["alpha_max"] = c.alphaMax;
    j["distillate_max_kmol_h"] = c.distillateMax_kmol_h;
    j["reflux_max_kmol_h"] = c.refluxMax_kmol_h;
    j["bottoms_max_kmol_h"] = c.bottomsMax_kmol_h;
    if (c.liquid == LiquidModel::Linear) {
        j["liquid_dynamics"] = "linear";
        j["tau_L_s"] = c.tauL_s;
        j["lambda"] = c.lambda;
    } else {
        j["liquid_dynamics"] = "francis";
    }
    j["level_control"] = c.levelControl == LevelControl::Ideal ? "ideal" : "p";
    j["drum_gain_per_h"] = c.drumGain_per_h;
    j["reboiler_gain_per_h"] = c.reboilerGain_per_h;
    if (c.diameter_m > 0.0) {
        Json flooding = {{"diameter_m", c.diameter_m}, {"capacity_factor_Pa05", c.capacityFactor_Pa05}};
        if (c.vapourDensity_kg_m3 > 0.0)
            flooding["vapour_density_kg_m3"] = c.vapourDensity_kg_m3;
        j["flooding"] = flooding;
    }
    return j;
}

} // namespace verstak::column
