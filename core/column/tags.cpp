#include "column/tags.h"

namespace verstak::column {

std::vector<ColumnFeatures> columnFeatures(const Study& study)
{
    std::vector<ColumnFeatures> features;
    for (std::size_t c = 0; c < study.columns.size(); ++c) {
        const ColumnSpec& spec = study.columns[c];
        ColumnFeatures f;
        f.steam = spec.heating == Heating::Steam;
        f.pressure = f.temperatures = study.vle == VleModel::Raoult;
        f.flooding = spec.diameter_m > 0.0;
        f.last = c + 1 == study.columns.size();
        f.lightKey = c < study.components.size() ? study.components[c].name : "";
        f.heavyProduct = c + 1 < study.components.size() ? study.components[c + 1].name : "";
        features.push_back(f);
    }
    return features;
}

std::string tagName(const std::string& prefix, int column, int number)
{
    return prefix + "-" + std::to_string(column + 1) + (number < 10 ? "0" : "") + std::to_string(number);
}

std::vector<LoopDefinition> loopCatalogue(const Study& study)
{
    std::vector<LoopDefinition> loops;
    const std::vector<ColumnFeatures> features = columnFeatures(study);
    for (int c = 0; c < static_cast<int>(features.size()); ++c) {
        const ColumnFeatures& f = features[static_cast<std::size_t>(c)];
        const std::string stage = "stage " + std::to_string(c + 1);
        if (f.steam)
            loops.push_back({LoopRole::SteamPressure, c, tagName("PC", c, 1), "P1 reboiler steam pressure, " + stage,
                             tagName("PT", c, 1), true, true});
        else
            loops.push_back({LoopRole::SteamPressure, c, tagName("FC", c, 9), "P1 boil-up (heat input), " + stage,
                             tagName("FT", c, 9), true, true});
        if (f.pressure)
            loops.push_back({LoopRole::ColumnPressure, c, tagName("PC", c, 2), "column top pressure (local), " + stage,
                             tagName("PT", c, 2), true, true});
        loops.push_back({LoopRole::Reflux, c, tagName("FC", c, 3), "P3 reflux flow, " + stage, tagName("FT", c, 3),
                         true, true});
        loops.push_back({LoopRole::Distillate, c, tagName("FC", c, 4), "P6 distillate flow, " + stage,
                         tagName("FT", c, 4), true, true});
        loops.push_back({LoopRole::Xd, c, tagName("XC", c, 5), "P5 distillate composition Xd, " + stage,
                         tagName("AT", c, 5), true, true});
        loops.push_back({LoopRole::Fuzzy, c, tagName("XY", c, 4), "P4 fuzzy deviation regulator (Xd, Xw → ΔD), " + stage,
                         tagName("AT", c, 6), true, false});
        loops.push_back({LoopRole::Xw, c, tagName("AC", c, 6),
                         std::string(f.steam ? "bottoms composition Xw → steam pressure, " : "bottoms composition Xw → "
                                                                                               "boil-up, ") + stage,
                         tagName("AT", c, 6), false, true});
        loops.push_back({LoopRole::BottomsLevel, c, tagName("LC", c, 1), "reboiler level (local), " + stage,
                         tagName("LT", c, 1), true, true});
        loops.push_back({LoopRole::DrumLevel, c, tagName("LC", c, 3), "reflux drum level (local), " + stage,
                         tagName("LT", c, 3), true, true});
    }
    return loops;
}

std::vector<TagInfo> tagCatalogue(const Study& study)
{
    std::vector<TagInfo> tags;
    auto add = [&](std::string tag, std::string description, std::string unit) {
        tags.push_back({std::move(tag), std::move(description), std::move(unit), kNoLimit, kNoLimit});
    };
    const std::vector<ColumnFeatures> features = columnFeatures(study);
    for (int c = 0; c < static_cast<int>(features.size()); ++c) {
        const ColumnFeatures& f = features[static_cast<std::size_t>(c)];
        const std::string& lk = f.lightKey;
        const std::string stage = " (stage " + std::to_string(c + 1) + ")";
        add(tagName("FT", c, 1), "feed flow" + stage, "kmol/h");
        add(tagName("AT", c, 1), "feed " + lk + " fraction" + stage, "mol/mol");
        if (f.steam)
            add(tagName("PT", c, 1), "reboiler jacket steam pressure" + stage, "MPa");
        if (f.pressure)
            add(tagName("PT", c, 2), "column top pressure" + stage, "kPa");
        add(tagName("FT", c, 3), "reflux flow" + stage, "kmol/h");
        add(tagName("FT", c, 4), "distillate flow" + stage, "kmol/h");
        add(tagName("AT", c, 5), "distillate " + lk + " fraction Xd" + stage, "mol/mol");
        add(tagName("AT", c, 6), "bottoms " + lk + " fraction Xw" + stage, "mol/mol");
        add(tagName("FT", c, 7), "bottoms flow" + stage, "kmol/h");
        if (f.steam)
            add(tagName("FT", c, 8), "heating steam flow" + stage, "t/h");
        else
            add(tagName("FT", c, 9), "boil-up flow" + stage, "kmol/h");
        add(tagName("LT", c, 1), "reboiler level" + stage, "%");
        add(tagName("LT", c, 3), "reflux drum level" + stage, "%");
        if (f.temperatures) {
            add(tagName("TT", c, 1), "bottom temperature" + stage, "K");
            add(tagName("TT", c, 2), "top temperature" + stage, "K");
        }
        add(tagName("FI", c, 9), "boil-up G (true)" + stage, "kmol/h");
        add(tagName("XI", c, 5), "distillate " + lk + " fraction Xd (true)" + stage, "mol/mol");
        add(tagName("XI", c, 6), "bottoms " + lk + " fraction Xw (true)" + stage, "mol/mol");
        if (f.last)
            add(tagName("XI", c, 7), "bottoms " + f.heavyProduct + " fraction (true, " + f.heavyProduct +
                                         " product purity)", "mol/mol");
        if (f.steam)
            add(tagName("JI", c, 1), "reboiler duty (true)" + stage, "kW");
        add(tagName("LI", c, 1), "reboiler level (true)" + stage, "%");
        add(tagName("LI", c, 3), "reflux drum level (true)" + stage, "%");
        add(tagName("FI", c, 11), "reboiler sump overflow" + stage, "kmol/h");
        add(tagName("FI", c, 13), "reflux drum overflow" + stage, "kmol/h");
        add(tagName("LSLL", c, 1), "reboiler empty: heating tripped (1)" + stage, "");
        if (f.flooding)
            add(tagName("FF", c, 10), "vapour load, % of the packing's flooding capacity" + stage, "%");
        add(tagName("FY", c, 4), "M4 distillate flow by (1)" + stage, "kmol/h");
        add(tagName("FY", c, 3), "M1 reflux flow α·D" + stage, "kmol/h");
        add(tagName("FY", c, 9), "M2 boil-up (α+1)·D + level trim" + stage, "kmol/h");
        if (f.steam)
            add(tagName("PY", c, 1), "M3 steam pressure for the boil-up" + stage, "MPa");
    }
    for (const LoopDefinition& loop : loopCatalogue(study)) {
        std::string spUnit, opUnit;
        for (const TagInfo& t : tags)
            if (t.tag == loop.pvTag)
                spUnit = t.unit;
        const bool steam = features[static_cast<std::size_t>(loop.column)].steam;
        switch (loop.role) {
        case LoopRole::Xd: opUnit = "α or kmol/h"; break;
        case LoopRole::Fuzzy: opUnit = "kmol/h"; break;
        case LoopRole::Xw: opUnit = steam ? "MPa" : "kmol/h"; break;
        case LoopRole::DrumLevel: opUnit = "kmol/h"; break;
        default: opUnit = "%"; break;
        }
        add(loop.tag + ".SP", "set-point of " + loop.description, spUnit);
        add(loop.tag + ".OP", "output of " + loop.description, opUnit);
    }
    return tags;
}

} // namespace verstak::column
