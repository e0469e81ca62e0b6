#include "core/util/error.h"

#include <algorithm>

namespace sp::util {

std::string Diagnostic::format() const
{
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        out += ':' + std::to_string(line);
        if (column > 0)
            out += ':' + std::to_string(column);
    }
    out += severity == Severity::Error ? ": error: " : ": warning: ";
    out += message;
    return out;
}

void appendProblems(std::string& all, const std::string& more)
{
    for (std::size_t at = 0; at < more.size();) {
        const std::size_t end = std::min(more.find("; ", at), more.size());
        const std::string one = more.substr(at, end - at);
        if (!one.empty() && ("; " + all + "; ").find("; " + one + "; ") == std::string::npos)
            all += (all.empty() ? "" : "; ") + one;
        at = end + 2;
    }
}

void locateOffset(const std::string& text, std::size_t at, std::uint32_t& line, std::uint32_t& column)
{
    line = 1;
    column = 1;
    for (std::size_t i = 0; i < at && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
}

} // namespace sp::util
