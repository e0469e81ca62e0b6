#include "core/util/json_text.h"

#include <set>
#include <string>
#include <vector>

namespace sp::util {

Expected<nlohmann::json> parseJsonText(const std::string& text, const std::string& fileName)
{
    Diagnostic d{Diagnostic::Severity::Error, fileName, 0, 0, {}};
    // A key given twice in one object would silently keep its last value: refused, at the
    // second (located by its text: the parser does not say where a key is).
    std::vector<std::set<std::string>> keys;
    std::string duplicate;
    auto watch = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using E = nlohmann::json::parse_event_t;
        if (event == E::object_start)
            keys.emplace_back();
        else if (event == E::object_end && !keys.empty())
            keys.pop_back();
        else if (event == E::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second &&
                 duplicate.empty())
            duplicate = parsed.get<std::string>();
        return true;
    };
    try {
        nlohmann::json j = nlohmann::json::parse(text, watch);
        if (duplicate.empty())
            return j;
        const std::string quoted = "\"" + duplicate + "\"";
        const std::size_t first = text.find(quoted);
        const std::size_t second = first == std::string::npos ? first : text.find(quoted, first + 1);
        if (second != std::string::npos)
            locateOffset(text, second, d.line, d.column);
        d.message = "the key \"" + duplicate + "\" is given twice";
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
