// LinuxCNC's tool table format: one tool per line, words of a letter and a number in any order,
// `;` starting the comment (tool_parse.cc reads the same).
#include "core/gcode/tool_table.h"

#include "core/util/file_io.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace sp::gcode {

namespace {

struct LineReader {
    const std::string& text;
    const std::string& fileName;
    std::uint32_t line = 0;
    std::vector<util::Diagnostic> errors;

    void error(std::size_t column, std::string message)
    {
        errors.push_back({util::Diagnostic::Severity::Error, fileName, line,
                          static_cast<std::uint32_t>(column + 1), std::move(message)});
    }
    // One tool's line (its text before any `;`): T and D, the other words checked and skipped.
    void parse(const std::string& body, double unitMm, ToolTable& table)
    {
        int tool = -1;
        double diameter = 0.0;
        std::size_t i = 0;
        while (i < body.size()) {
            const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(body[i])));
            if (std::isspace(static_cast<unsigned char>(c))) {
                ++i;
                continue;
            }
            const std::size_t at = i;
            if (!std::strchr("TPDXYZABCUVWIJQ", c) || c == '\0') {
                error(at, std::string("unknown tool table word '") + body[i] + "'");
                return;
            }
            const char* start = body.c_str() + i + 1;
            char* end = nullptr;
            const double v = std::strtod(start, &end);
            if (end == start) {
                error(at, std::string("tool table word ") + c + " without a number");
                return;
            }
            i = static_cast<std::size_t>(end - body.c_str());
            if (!std::isfinite(v) || std::abs(v) > 1e6) {
                error(at, std::string("tool table word ") + c + " beyond ±1000000");
                return;
            }
            if (c == 'T') {
                if (v < 0.0 || v != std::floor(v)) {
                    error(at, "tool number T must be a whole number from 0");
                    return;
                }
                tool = static_cast<int>(v);
            } else if (c == 'D') {
                diameter = v * unitMm;
            }
        }
        if (tool < 0) {
            if (diameter != 0.0)
                error(0, "tool table line without a tool number T");
            return;
        }
        table.diameters[tool] = diameter;
    }
};

} // namespace

util::Expected<ToolTable> parseToolTable(const std::string& text, const std::string& fileName, double unitMm)
{
    ToolTable table;
    LineReader reader{text, fileName, 0, {}};
    std::size_t pos = 0;
    while (pos <= text.size() && reader.errors.size() < 20) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos)
            end = text.size();
        ++reader.line;
        std::string body = text.substr(pos, end - pos);
        if (const std::size_t semi = body.find(';'); semi != std::string::npos)
            body.resize(semi);
        if (!body.empty() && body.back() == '\r')
            body.pop_back();
        reader.parse(body, unitMm, table);
        if (end == text.size())
            break;
        pos = end + 1;
    }
    if (!reader.errors.empty())
        return util::makeError(util::ErrorCode::BadInput, reader.errors.front().format(), reader.errors);
    return table;
}

util::Expected<ToolTable> readToolTable(const std::string& path, double unitMm)
{
    auto text = util::readFile(path);
    if (!text)
        return text.takeError();
    return parseToolTable(*text, path, unitMm);
}

} // namespace sp::gcode
