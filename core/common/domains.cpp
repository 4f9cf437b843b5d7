#include "common/domain.h"

#include "cluster/run.h"
#include "column/run.h"
#include "dock/run.h"
#include "ins/run.h"
#include "lamps/run.h"
#include "plasma/run.h"
#include "prs/run.h"
#include "sdre/run.h"

namespace verstak {

const std::vector<Domain>& domains()
{
    static const std::vector<Domain> all = {sdre::domain(), lamps::domain(), dock::domain(), cluster::domain(),
                                               column::domain(), plasma::domain(), prs::domain(), ins::domain()};
    return all;
}

const Domain* findDomain(const std::string& id)
{
    for (const auto& d : domains())
        if (d.id == id)
            return &d;
    return nullptr;
}

const Command* findCommand(const Domain& domain, const std::string& name)
{
    for (const auto& c : domain.commands)
        if (c.name == name)
            return &c;
    return nullptr;
}

} // namespace verstak
