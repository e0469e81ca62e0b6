#include "core/util/json_text.h"

#include <set>
#include <string>
#include <vector>

namespace sp::util {

namespace {

// Byte offset of the `index`-th object key (0-based, in document order) of well-formed JSON
// text: a string followed by ':'. npos when there are fewer keys.
std::size_t keyOffset(const std::string& text, std::size_t index)
{
    std::size_t keys = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '"')
            continue;
        const std::size_t open = i;
        for (++i; i < text.size() && text[i] != '"'; ++i)
            if (text[i] == '\\')
                ++i;
        std::size_t j = i + 1;
        while (j < text.size() && (text[j] == ' ' || text[j] == '\t' || text[j] == '\n' || text[j] == '\r'))
            ++j;
        if (j < text.size() && text[j] == ':' && keys++ == index)
            return open;
    }
    return std::string::npos;
}

} // namespace

Expected<nlohmann::json> parseJsonText(const std::string& text, const std::string& fileName)
{
    Diagnostic d{Diagnostic::Severity::Error, fileName, 0, 0, {}};
    // A key given twice in one object would silently keep its last value: refused, at the
    // second. The parser does not say where a key is: the key is located by its place in the
    // order of all keys, counted in the text.
    std::vector<std::set<std::string>> keys;
    std::string duplicate;
    std::size_t keyEvents = 0, duplicateIndex = 0;
    auto watch = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using E = nlohmann::json::parse_event_t;
        if (event == E::object_start)
            keys.emplace_back();
        else if (event == E::object_end && !keys.empty())
            keys.pop_back();
        else if (event == E::key && !keys.empty()) {
            if (!keys.back().insert(parsed.get<std::string>()).second && duplicate.empty()) {
                duplicate = parsed.get<std::string>();
                duplicateIndex = keyEvents;
            }
            ++keyEvents;
        }
        return true;
    };
    try {
        nlohmann::json j = nlohmann::json::parse(text, watch);
        if (duplicate.empty())
            return j;
        const std::size_t at = keyOffset(text, duplicateIndex);
        if (at != std::string::npos)
            locateOffset(text, at, d.line, d.column);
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
