#include "core/export/dialect.h"

#include "core/util/defaults.h"

#include <algorithm>

namespace sp::exporting {

Dialect namedDialect(GcodeDialect id, const char* name, const char* label, const char* help, const char* suffix,
                     const char* curveName)
{
    Dialect d{};
    d.id = id;
    d.name = name;
    d.label = label;
    d.help = help;
    d.suffix = suffix;
    d.curveName = curveName;
    return d;
}

const std::vector<Dialect>& dialects()
{
    static const std::vector<Dialect> all = {fanucDialect(),  linuxCncDialect(),       g01Dialect(),
                                             grblDialect(),   marlinDialect(),         repRapFirmwareDialect(),
                                             klipperDialect(), siemensDialect()};
    return all;
}

const Dialect& dialect(GcodeDialect id)
{
    for (const Dialect& d : dialects())
        if (d.id == id)
            return d;
    return dialects().front();
}

const Dialect* findDialect(std::string_view name)
{
    for (const Dialect& d : dialects())
        if (name == d.name)
            return &d;
    return nullptr;
}

std::string dialectList()
{
    std::string out;
    for (const Dialect& d : dialects()) {
        if (!out.empty())
            out += ", ";
        out += std::string(d.name) + " (" + d.help + ")";
    }
    return out;
}

int dialectDecimals(const Dialect& d, const DialectOptions& o, int precision, bool inch)
{
    if (!d.atIncrement)
        return precision >= 0 ? precision : util::defaultDecimals(inch);
    const int increment = (o.increment == Increment::IsB ? 3 : 4) + (inch ? 1 : 0);
    return precision >= 0 ? std::min(precision, increment) : increment;
}

} // namespace sp::exporting
