#include "cluster/report.h"

#include "common/output.h"

namespace verstak::cluster {

std::string portText(const Study& study, const PortRef& ref)
{
    return study.clusters[static_cast<std::size_t>(ref.cluster)].id + ":" + std::to_string(ref.port);
}

Json portJson(const Study& study, const PortRef& ref)
{
    return {{"cluster", study.clusters[static_cast<std::size_t>(ref.cluster)].id}, {"port", ref.port}};
}

Json orderJson(const Study& study, const LaunchOrder& order)
{
    Json list = Json::array();
    for (const int r : order)
        list.push_back(study.recipes[static_cast<std::size_t>(r)].type);
    return list;
}

std::string orderText(const Study& study, const LaunchOrder& order)
{
    std::string text;
    for (const int r : order)
        text += (text.empty() ? "" : " ") + study.recipes[static_cast<std::size_t>(r)].type;
    return text;
}

std::string routeWithRings(const Study& study, const Layout& layout, const Recipe& recipe)
{
    std::string text;
    for (const auto& op : recipe.route)
        text += (text.empty() ? "" : "-") + study.modules[static_cast<std::size_t>(op.module)] + "(" +
                study.clusters[static_cast<std::size_t>(layout.modulePorts[static_cast<std::size_t>(op.module)].cluster)].id +
                ")";
    return text;
}

Json assignmentJson(const Study& study, const Layout& layout)
{
    Json assignment = Json::object();
    for (std::size_t m = 0; m < study.modules.size(); ++m)
        assignment[study.modules[m]] = portJson(study, layout.modulePorts[m]);
    return assignment;
}

Json ganttJson(const std::vector<GanttEvent>& events)
{
    Json list = Json::array();
    for (const auto& e : events)
    {
        Json item = {{"resource", e.resource}, {"wafer", e.wafer}, {"type", e.type}, {"kind", e.kind},
                     {"action", e.action},     {"start", e.start}, {"end", e.end}};
        if (e.port >= 0)
            item["port"] = e.port;
        list.push_back(std::move(item));
    }
    return list;
}

std::vector<std::string> resourceNames(const Study& study)
{
    std::vector<std::string> names;
    for (const auto& m : study.modules)
        names.push_back("module " + m);
    for (const auto& l : study.links)
        names.push_back("link " + l.id);
    for (const auto& c : study.clusters)
        for (int a = 0; a < c.robot.arms; ++a)
            names.push_back("robot " + c.id + " arm " + (a == 0 ? "A" : "B"));
    return names;
}

std::map<std::string, Usage> usageOf(const std::vector<GanttEvent>& events)
{
    std::map<std::string, Usage> usage;
    for (const auto& e : events)
        (e.kind == "wait" ? usage[e.resource].waiting : usage[e.resource].busy) += e.end - e.start;
    return usage;
}

std::string percent(double part, double whole)
{
    return whole > 0.0 ? formatNumber(100.0 * part / whole, 4) : "0";
}

Json timeBaseJson(const TimeBase& base)
{
    return {{"tick_s", "1/" + std::to_string(base.ticksPerSecond())},
            {"ticks_per_second", base.ticksPerSecond()},
            {"exact", base.exact()},
            {"rounded", base.notes()}};
}

double gapPercent(double time, double bound)
{
    return bound > 0.0 ? 100.0 * (time - bound) / bound : 0.0;
}

} // namespace verstak::cluster
