#include "core/util/json_text.h"

namespace sp::util {

Expected<nlohmann::json> parseJsonText(const std::string& text, const std::string& fileName)
{
    Diagnostic d{Diagnostic::Severity::Error, fileName, 0, 0, {}};
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        locateOffset(text, e.byte > 0 ? e.byte - 1 : 0, d.line, d.column);
        d.message = std::string("invalid JSON: ") + e.what();
    } catch (const nlohmann::json::exception& e) {
        // Well-formed but unreadable, e.g. a number too large (found by fuzzing).
        d.message = std::string("invalid JSON: ") + e.what();
    }
    return makeError(ErrorCode::BadInput, d.format(), {d});
}

} // namespace sp::util
