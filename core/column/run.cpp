#include "column/run.h"

#include "column/openloop.h"
#include "column/tags.h"
#include "common/error.h"
#include "common/limits.h"

#include <chrono>
#include <cmath>

namespace verstak::column {
namespace {

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json violationJson(const Violation& v)
{
    return {{"tag", v.tag},
            {"side", v.side},
            {"start_s", v.start_s},
            {"end_s", number(v.end_s)},
            {"peak", v.peak},
            {"limit", v.limit}};
}

Json accountingJson(const Accounting& a, const Study& study)
{
    Json componentClosure = Json::object();
    for (std::size_t i = 0; i < a.componentClosure.size(); ++i)
        componentClosure[study.components[i].name] = a.componentClosure[i];
    Json products = Json::array();
    for (const ProductAccount& p : a.products)
        products.push_back({{"product", p.product},
                            {"purity_tag", p.purityTag},
                            {"produced_t", p.produced_t},
                            {"purity_mean", number(p.purityMean)},
                            {"purity_end", number(p.purityNow)},
                            {"produced_kmol", p.produced_kmol},
                            {"steam_t", p.steam_t},
                            {"steam_t_per_t", number(p.steamPerTonne)},
                            {"boilup_kmol_per_kmol", number(p.boilupPerKmol)},
                            {"time_out_of_spec_s", p.timeOutOfSpec_s}});
    return {{"time_s", a.time_s},
            {"products", products},
            {"steam_t", a.steam_t},
            {"boilup_kmol", a.boilup_kmol},
            {"time_out_of_spec_s", a.timeOutOfSpec_s},
            {"balance",
             {{"feed_kmol", a.feed_kmol},
              {"products_kmol", a.products_kmol},
              {"overflow_kmol", a.overflow_kmol},
              {"holdup_change_kmol", a.holdupChange_kmol},
              {"closure", a.balanceClosure},
              {"component_closure", componentClosure}}}};
}

std::size_t tagPosition(const std::vector<TagInfo>& tags, const std::string& tag)
{
    for (std::size_t i = 0; i < tags.size(); ++i)
        if (tags[i].tag == tag)
            return i;
    throw InputError(tag, "no such tag");
}

const char* schemeColour(Scheme s) { return s == Scheme::Combined ? "#1f77b4" : "#d62728"; }

/// One figure of a tag under both schemes, with its regulation band as dashed lines.
Figure tagFigure(const RunResult& r, const std::string& id, const std::string& title, const std::string& tag,
                 double scale = 1.0, const std::string& unit = {})
{
    const std::size_t k = tagPosition(r.tags, tag);
    const TagInfo& info = r.tags[k];
    Figure f;
    f.id = id;
    f.title = title;
    f.xLabel = "time, h";
    f.yLabel = info.description + ", " + (unit.empty() ? info.unit : unit);
    for (const SchemeRun& run : r.runs) {
        Series s;
        s.name = schemeLabel(run.scheme);
        s.color = schemeColour(run.scheme);
        for (std::size_t i = 0; i < run.t_s.size(); ++i) {
            s.x.push_back(run.t_s[i] / 3600.0);
            s.y.push_back(run.series[k][i] * scale);
        }
        f.series.push_back(std::move(s));
    }
    if (!r.runs.empty() && !r.runs[0].t_s.empty())
        for (double limit : {info.low_limit, info.high_limit})
            if (std::isfinite(limit)) {
                Series band;
                band.name = std::string(limit == info.low_limit ? "low" : "high") + " limit";
                band.color = "#555555";
                band.dashed = true;
                band.x = {r.runs[0].t_s.front() / 3600.0, r.runs[0].t_s.back() / 3600.0};
                band.y = {limit * scale, limit * scale};
                f.series.push_back(std::move(band));
            }
    return f;
}

Figure twoTagFigure(const RunResult& r, const std::string& id, const std::string& title, const std::string& yLabel,
                    const std::vector<std::string>& tagList)
{
    Figure f;
    f.id = id;
    f.title = title;
    f.xLabel = "time, h";
    f.yLabel = yLabel;
    for (const SchemeRun& run : r.runs)
        for (std::size_t n = 0; n < tagList.size(); ++n) {
            const std::size_t k = tagPosition(r.tags, tagList[n]);
            Series s;
            s.name = tagList[n] + " " + schemeLabel(run.scheme);
            s.color = schemeColour(run.scheme);
            s.dashed = n > 0;
            for (std::size_t i = 0; i < run.t_s.size(); ++i) {
                s.x.push_back(run.t_s[i] / 3600.0);
                s.y.push_back(run.series[k][i]);
            }
            f.series.push_back(std::move(s));
        }
    return f;
}

/// `tagList` of one scheme's run (the first solid, the rest dashed) with the regulation band
/// of `bandTag`: one panel of the side-by-side comparison, id "<scheme>_<what>".
Figure schemeFigure(const RunResult& r, const SchemeRun& run, const std::string& what, const std::string& title,
                    const std::string& yLabel, const std::vector<std::string>& tagList, const std::string& bandTag = {})
{
    Figure f;
    f.id = schemeId(run.scheme) + "_" + what;
    f.title = schemeLabel(run.scheme) + ": " + title;
    f.xLabel = "time, h";
    f.yLabel = yLabel;
    for (std::size_t n = 0; n < tagList.size(); ++n) {
        const std::size_t k = tagPosition(r.tags, tagList[n]);
        Series s;
        s.name = tagList[n];
        s.color = schemeColour(run.scheme);
        s.dashed = n > 0;
        for (std::size_t i = 0; i < run.t_s.size(); ++i) {
            s.x.push_back(run.t_s[i] / 3600.0);
            s.y.push_back(run.series[k][i]);
        }
        f.series.push_back(std::move(s));
    }
    if (!bandTag.empty() && !run.t_s.empty()) {
        const TagInfo& info = r.tags[tagPosition(r.tags, bandTag)];
        for (double limit : {info.low_limit, info.high_limit})
            if (std::isfinite(limit)) {
                Series band;
                band.name = std::string(limit == info.low_limit ? "low" : "high") + " limit";
                band.color = "#555555";
                band.dashed = true;
                band.x = {run.t_s.front() / 3600.0, run.t_s.back() / 3600.0};
                band.y = {limit, limit};
                f.series.push_back(std::move(band));
            }
    }
    return f;
}

std::string hours(double seconds) { return formatNumber(seconds / 3600.0, 4) + " h"; }

} // namespace

std::string feedText(const Study& study)
{
    std::string text = formatNumber(study.scenario.feed_kmol_h) + " kmol/h";
    for (std::size_t i = 0; i < study.components.size() && i < study.scenario.feed.size(); ++i)
        text += (i ? ", " : "; ") + study.components[i].name + " " + formatNumber(study.scenario.feed[i]);
    return text;
}

SchemeRun runScheme(const Study& study, Scheme scheme, Progress& progress, double progressFrom, double progressTo,
                    std::vector<TagInfo>* tags)
{
    const auto start = std::chrono::steady_clock::now();
    Simulation sim(study, scheme);
    if (tags)
        *tags = sim.tags();
    SchemeRun run;
    run.scheme = scheme;
    run.series.assign(sim.tags().size(), {});
    const double duration = study.scenario.duration_s;
    const auto records = static_cast<std::size_t>(std::floor(duration / study.record_s + 1e-9));
    auto record = [&] {
        run.t_s.push_back(sim.time());
        const std::vector<double>& v = sim.values();
        for (std::size_t k = 0; k < v.size(); ++k)
            run.series[k].push_back(v[k]);
    };
    record();
    for (std::size_t n = 1; n <= records; ++n) {
        sim.advance(static_cast<double>(n) * study.record_s - sim.time());
        record();
        progress.report(progressFrom + (progressTo - progressFrom) * sim.time() / duration,
                        schemeLabel(scheme) + ": " + hours(sim.time()) + " of " + hours(duration));
    }
    if (sim.time() < duration - 1e-9) {
        sim.advance(duration - sim.time());
        record();
    }
    run.violations = sim.violations();
    run.accounting = sim.accounting();
    run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return run;
}

RunResult runStudy(const Study& study, Progress& progress)
{
    RunResult result;
    result.runs.push_back(runScheme(study, Scheme::Combined, progress, 0.0, 0.5, &result.tags));
    result.runs.push_back(runScheme(study, Scheme::Feedback, progress, 0.5, 1.0));
    return result;
}

RunOutput makeRunOutput(const Study& study, const RunResult& r)
{
    RunOutput out;
    out.title = "Column: " + study.name;
    out.parameters = {{"study", study.name},
                      {"scenario duration", hours(study.scenario.duration_s)},
                      {"feed", feedText(study)},
                      {"disturbances", std::to_string(study.scenario.disturbances.size())},
                      {"controller sample", formatNumber(study.sample_s) + " s"}};
    for (std::size_t c = 0; c < study.columns.size(); ++c) {
        const ColumnSpec& s = study.columns[c];
        out.parameters.push_back(
            {s.name, std::to_string(s.stageCount()) + " stages, " +
                         (study.vle == VleModel::Raoult ? formatNumber(s.pressure_kPa) + " kPa, " : std::string()) +
                         "Xd ≥ " + formatNumber(s.xdTarget) + ", Xw ≤ " + formatNumber(s.xwTarget) + ", α " +
                         formatNumber(s.refluxRatio)});
    }

    // ---- result.json --------------------------------------------------------------------------
    Json tags = Json::array();
    for (const TagInfo& t : r.tags)
        tags.push_back({{"tag", t.tag}, {"description", t.description}, {"unit", t.unit},
                        {"low_limit", number(t.low_limit)}, {"high_limit", number(t.high_limit)}});
    Json schemes = Json::object();
    for (const SchemeRun& run : r.runs) {
        Json series = Json::object();
        for (std::size_t k = 0; k < r.tags.size(); ++k)
            series[r.tags[k].tag] = run.series[k];
        Json violations = Json::array();
        for (const Violation& v : run.violations)
            violations.push_back(violationJson(v));
        schemes[schemeId(run.scheme)] = {{"label", schemeLabel(run.scheme)},
                                         {"t_s", run.t_s},
                                         {"series", series},
                                         {"violations", violations},
                                         {"accounting", accountingJson(run.accounting, study)},
                                         {"simulated_per_wall_second", run.accounting.time_s / std::max(run.wall_s, 1e-9)}};
    }
    out.result = {{"domain", "column"}, {"study", study.name}, {"record_s", study.record_s}, {"tags", tags},
                  {"schemes", schemes}};

    // ---- figures --------------------------------------------------------------------------------
    // Bands of the analyser tags (the XI tags carry none): redo with the AT band.
    auto withBand = [&](const std::string& id, const std::string& title, const std::string& trueTag,
                        const std::string& bandTag) {
        Figure f = tagFigure(r, id, title, trueTag);
        const Figure band = tagFigure(r, id, title, bandTag);
        f.series.insert(f.series.end(), band.series.begin() + static_cast<long>(r.runs.size()), band.series.end());
        return f;
    };
    const std::vector<ColumnFeatures> features = columnFeatures(study);
    const int columns = static_cast<int>(study.columns.size());
    const bool steam = features[0].steam;
    for (int c = 0; c < columns; ++c) {
        const std::string k = std::to_string(c + 1);
        const std::string& lk = features[static_cast<std::size_t>(c)].lightKey;
        out.figures.push_back(withBand("xd_stage" + k, "Stage " + k + ": " + lk + " in the distillate Xd (true)",
                                       tagName("XI", c, 5), tagName("AT", c, 5)));
        out.figures.push_back(withBand("xw_stage" + k, "Stage " + k + ": " + lk + " in the bottoms Xw (true)",
                                       tagName("XI", c, 6), tagName("AT", c, 6)));
    }
    out.figures.push_back(tagFigure(r, "feed_flow", "Disturbance: feed flow F (transmitted)", "FT-101"));
    out.figures.push_back(twoTagFigure(r, "feed_composition",
                                       "Disturbance: feed " + features[0].lightKey + " fraction Xf (analyser)",
                                       "mol/mol", {"AT-101"}));
    std::vector<std::string> distillates, heating;
    for (int c = 0; c < columns; ++c) {
        distillates.push_back(tagName("FT", c, 4));
        heating.push_back(tagName("FT", c, features[static_cast<std::size_t>(c)].steam ? 8 : 9));
    }
    const bool several = columns > 1;
    out.figures.push_back(twoTagFigure(r, "distillate",
                                       several ? "Distillate flows D (stage 1 solid, stage 2 dashed)" : "Distillate flow D",
                                       "kmol/h", distillates));
    out.figures.push_back(twoTagFigure(r, "steam",
                                       steam ? (several ? "Heating steam (stage 1 solid, stage 2 dashed)" : "Heating steam")
                                             : (several ? "Boil-up (stage 1 solid, stage 2 dashed)" : "Boil-up"),
                                       steam ? "t/h" : "kmol/h", heating));
    // The same quantities once per scheme, for the side-by-side view (after the figures above,
    // whose order the report and the CLI keep).
    for (const SchemeRun& run : r.runs) {
        for (int c = 0; c < columns; ++c) {
            const std::string k = std::to_string(c + 1);
            out.figures.push_back(schemeFigure(r, run, "xd_stage" + k, "Xd stage " + k, "mol/mol",
                                               {tagName("XI", c, 5)}, tagName("AT", c, 5)));
            out.figures.push_back(schemeFigure(r, run, "xw_stage" + k, "Xw stage " + k, "mol/mol",
                                               {tagName("XI", c, 6)}, tagName("AT", c, 6)));
        }
        out.figures.push_back(schemeFigure(r, run, "distillate", several ? "D (2: dashed)" : "D", "kmol/h", distillates));
        out.figures.push_back(schemeFigure(r, run, "steam", steam ? (several ? "steam (2: dashed)" : "steam")
                                                                  : (several ? "boil-up (2: dashed)" : "boil-up"),
                                           steam ? "t/h" : "kmol/h", heating));
    }

    // ---- tables ---------------------------------------------------------------------------------
    Table cmp;
    cmp.id = "comparison";
    cmp.title = "Combined scheme against feedback alone";
    cmp.columns = {"quantity"};
    for (const SchemeRun& run : r.runs)
        cmp.columns.push_back(schemeLabel(run.scheme));
    auto row = [&](const std::string& name, auto get) {
        std::vector<std::string> cells{name};
        for (const SchemeRun& run : r.runs)
            cells.push_back(get(run));
        cmp.rows.push_back(std::move(cells));
    };
    const bool tonnes = makeMixture(study).hasMolarMasses();
    const std::size_t products = r.runs.empty() ? 0 : r.runs[0].accounting.products.size();
    for (std::size_t p = 0; p < products; ++p) {
        const std::string product = r.runs[0].accounting.products[p].product;
        row(product + (tonnes ? " produced, t" : " produced, kmol"),
            [&](const SchemeRun& x) { return formatNumber(x.accounting.products[p].produced_t, 5); });
        row(product + " mean purity, mol/mol",
            [&](const SchemeRun& x) { return formatNumber(x.accounting.products[p].purityMean, 6); });
        if (steam && tonnes)
            row(product + " steam per tonne, t/t",
                [&](const SchemeRun& x) { return formatNumber(x.accounting.products[p].steamPerTonne, 4); });
        row(product + " boil-up per kmol, kmol/kmol",
            [&](const SchemeRun& x) { return formatNumber(x.accounting.products[p].boilupPerKmol, 4); });
        row(product + " time out of spec, h",
            [&](const SchemeRun& x) { return formatNumber(x.accounting.products[p].timeOutOfSpec_s / 3600.0, 4); });
    }
    for (std::size_t c = 0; c < study.columns.size(); ++c) {
        row("stage " + std::to_string(c + 1) + " Xd or Xw out of spec, h",
            [&](const SchemeRun& x) { return formatNumber(x.accounting.timeOutOfSpec_s[c] / 3600.0, 4); });
        if (features[c].steam)
            row("stage " + std::to_string(c + 1) + " steam, t",
                [&](const SchemeRun& x) { return formatNumber(x.accounting.steam_t[c], 5); });
    }
    row("overflow to the slop tank, kmol", [](const SchemeRun& x) { return formatNumber(x.accounting.overflow_kmol, 5); });
    row("regulation violations", [](const SchemeRun& x) { return std::to_string(x.violations.size()); });
    row("material balance closure (relative)",
        [](const SchemeRun& x) { return formatNumber(x.accounting.balanceClosure, 3); });
    out.tables.push_back(cmp);

    Table viol;
    viol.id = "violations";
    viol.title = "Regulation violations";
    viol.columns = {"scheme", "tag", "side", "start, h", "end, h", "duration, min", "peak", "limit"};
    for (const SchemeRun& run : r.runs)
        for (const Violation& v : run.violations) {
            const double end = std::isfinite(v.end_s) ? v.end_s : run.accounting.time_s;
            viol.rows.push_back({schemeLabel(run.scheme), v.tag, v.side, formatNumber(v.start_s / 3600.0, 4),
                                 std::isfinite(v.end_s) ? formatNumber(v.end_s / 3600.0, 4) : "active",
                                 formatNumber((end - v.start_s) / 60.0, 4), formatNumber(v.peak, 6),
                                 formatNumber(v.limit, 6)});
        }
    out.tables.push_back(viol);

    for (const SchemeRun& run : r.runs) {
        Table data;
        data.id = "series_" + schemeId(run.scheme);
        data.title = "Time series, " + schemeLabel(run.scheme);
        data.inReport = false;
        data.columns = {"t_s"};
        for (const TagInfo& t : r.tags)
            data.columns.push_back(t.tag);
        for (std::size_t i = 0; i < run.t_s.size(); ++i) {
            std::vector<std::string> cells{formatNumber(run.t_s[i], 8)};
            for (std::size_t k = 0; k < r.tags.size(); ++k)
                cells.push_back(formatNumber(run.series[k][i], 8));
            data.rows.push_back(std::move(cells));
        }
        out.tables.push_back(std::move(data));
    }
    return out;
}

Domain domain()
{
    Command run;
    run.name = "run";
    run.usage = "STUDY.json";
    run.summary = "closed loop: simulate the column plant (the article's MEA/DEA/TEA pair by default) over the "
                  "scenario with the combined (feed-forward M1–M4 + fuzzy P4) and the plain feedback scheme: every "
                  "tag's time series, regulation violations, purities, steam per tonne, time out of spec, material "
                  "balance closure. Open loop (scenario.kind open_loop): step/pulse/PRBS responses, the gain matrix "
                  "by ± steps and the linearised model's eigenvalues";
    run.run = [](const CommandInput& in, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        // Both schemes step the controllers every sample_s and record every tag every
        // record_s (a series in result.json, the CSV and the figures: ~48 bytes a value).
        const double samples = 2.0 * study.scenario.duration_s / study.sample_s;
        checkWork(samples, kStepLimit / 100.0, "scenario.duration_s", "controller samples (sample_s " +
                  formatNumber(study.sample_s) + " s, both schemes)", in.allowLarge);
        const double values = 2.0 * study.scenario.duration_s / study.record_s * static_cast<double>(tagCatalogue(study).size());
        checkWork(48.0 * values, kMemoryLimitBytes, "record_s", "bytes of memory", in.allowLarge);
        if (study.scenario.kind == ScenarioKind::OpenLoop)
            return makeOpenLoopOutput(study, runOpenLoop(study, progress));
        return makeRunOutput(study, runStudy(study, progress));
    };
    Domain column;
    column.id = "column";
    column.title = "Column — rectification control (ethanolamines, benchmark column A)";
    column.commands = {run};
    column.validate = [](const Json& study, const std::string& source) { parseStudy(study, source); };
    return column;
}

} // namespace verstak::column
