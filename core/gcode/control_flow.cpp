#include "core/gcode/control_flow.h"

#include <string_view>

namespace sp::gcode {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

struct Keyword {
    std::string_view word;
    OKind kind;
};
// Longest first where one is a prefix of another (ENDSUB before END…, ELSEIF before ELSE).
constexpr Keyword kKeywords[] = {
    {"ENDSUB", OKind::EndSub},       {"ENDWHILE", OKind::EndWhile}, {"ENDREPEAT", OKind::EndRepeat},
    {"ENDIF", OKind::EndIf},         {"ELSEIF", OKind::ElseIf},     {"ELSE", OKind::Else},
    {"SUB", OKind::Sub},             {"CALL", OKind::Call},         {"RETURN", OKind::Return},
    {"IF", OKind::If},               {"WHILE", OKind::While},       {"DO", OKind::Do},
    {"REPEAT", OKind::Repeat},       {"BREAK", OKind::Break},       {"CONTINUE", OKind::Continue},
};

} // namespace

bool parseOStatement(const NormalizedLine& line, OStatement& out)
{
    const std::string& s = line.chars;
    std::size_t i = 0;
    if (i < s.size() && s[i] == 'N') { // a sequence number before the O word
        ++i;
        while (i < s.size() && (isDigit(s[i]) || s[i] == '.'))
            ++i;
    }
    if (i >= s.size() || s[i] != 'O')
        return false;
    const std::size_t oAt = i++;
    std::size_t labelEnd = i;
    if (i < s.size() && s[i] == '<') {
        labelEnd = s.find('>', i);
        if (labelEnd == std::string::npos)
            return false;
        ++labelEnd;
    } else {
        while (labelEnd < s.size() && isDigit(s[labelEnd]))
            ++labelEnd;
        if (labelEnd == i)
            return false;
    }
    const std::string_view rest = std::string_view(s).substr(labelEnd);
    for (const Keyword& k : kKeywords)
        if (rest.substr(0, k.word.size()) == k.word) {
            out.kind = k.kind;
            out.label = s.substr(i, labelEnd - i);
            // Names are lower case, as LinuxCNC writes them (and finds their files).
            for (char& c : out.label)
                c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
            // Numbered labels compare as numbers: o100 and o0100 are one label.
            if (out.label[0] != '<') {
                const std::size_t nz = out.label.find_first_not_of('0');
                out.label = nz == std::string::npos ? "0" : out.label.substr(nz);
            }
            out.argsAt = static_cast<std::uint32_t>(labelEnd + k.word.size());
            out.column = line.columnAt(oAt);
            return true;
        }
    return false;
}

void matchControlFlow(ControlStructure& cs)
{
    auto& st = cs.statements;
    std::vector<std::int32_t> open; // If/ElseIf/Else chains, loops and subs not yet closed
    auto fail = [&](std::int32_t at, std::string message) {
        if (cs.problem.empty()) {
            cs.problem = std::move(message);
            cs.problemAt = at;
        }
    };
    auto name = [&](std::int32_t k) { return "o" + st[static_cast<std::size_t>(k)].label; };
    // The innermost open statement of `kinds` with the same label.
    auto findOpen = [&](const std::string& label, std::initializer_list<OKind> kinds) -> std::int32_t {
        for (std::size_t d = open.size(); d-- > 0;) {
            const OStatement& o = st[static_cast<std::size_t>(open[d])];
            for (OKind k : kinds)
                if (o.kind == k && o.label == label)
                    return open[d];
        }
        return -1;
    };
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(st.size()); ++k) {
        OStatement& s = st[static_cast<std::size_t>(k)];
        switch (s.kind) {
        case OKind::Sub:
            if (cs.subs.count(s.label))
                fail(k, "subroutine " + name(k) + " is defined twice");
            cs.subs[s.label] = k;
            open.push_back(k);
            break;
        case OKind::If: case OKind::Do: case OKind::Repeat:
            open.push_back(k);
            break;
        case OKind::While: {
            // After an open `do` of the same label this closes the do loop.
            const std::int32_t d = findOpen(s.label, {OKind::Do});
            if (d >= 0 && open.back() == d) {
                s.kind = OKind::DoWhile;
                s.partner = d;
                st[static_cast<std::size_t>(d)].partner = k;
                open.pop_back();
            } else {
                open.push_back(k);
            }
            break;
        }
        case OKind::ElseIf: case OKind::Else: {
            const std::int32_t o = open.empty() ? -1 : open.back();
            const OStatement* top = o >= 0 ? &st[static_cast<std::size_t>(o)] : nullptr;
            if (top == nullptr || top->label != s.label ||
                (top->kind != OKind::If && top->kind != OKind::ElseIf)) {
                fail(k, name(k) + (s.kind == OKind::Else ? " else" : " elseif") + " without its if");
                break;
            }
            st[static_cast<std::size_t>(o)].partner = k;
            open.back() = k;
            break;
        }
        case OKind::EndIf: case OKind::EndWhile: case OKind::EndRepeat: case OKind::EndSub: {
            const OKind want = s.kind == OKind::EndWhile ? OKind::While
                               : s.kind == OKind::EndRepeat ? OKind::Repeat
                               : s.kind == OKind::EndSub    ? OKind::Sub
                                                            : OKind::If;
            const std::int32_t o = open.empty() ? -1 : open.back();
            const OStatement* top = o >= 0 ? &st[static_cast<std::size_t>(o)] : nullptr;
            const bool ok = top != nullptr && top->label == s.label &&
                            (top->kind == want ||
                             (want == OKind::If && (top->kind == OKind::ElseIf || top->kind == OKind::Else)));
            if (!ok) {
                fail(k, name(k) + " closes nothing open (an unmatched or misnested label)");
                break;
            }
            open.pop_back();
            if (want == OKind::If) {
                // Every branch of the chain learns its end.
                st[static_cast<std::size_t>(o)].partner = k;
                for (std::int32_t b = k - 1; b >= 0; --b) {
                    OStatement& c = st[static_cast<std::size_t>(b)];
                    if (c.label == s.label && (c.kind == OKind::If || c.kind == OKind::ElseIf || c.kind == OKind::Else) &&
                        c.end < 0) {
                        c.end = k;
                        if (c.kind == OKind::If)
                            break;
                    }
                }
            } else {
                st[static_cast<std::size_t>(o)].partner = k;
                s.partner = o;
            }
            break;
        }
        case OKind::Break: case OKind::Continue:
            s.partner = findOpen(s.label, {OKind::While, OKind::Do, OKind::Repeat});
            if (s.partner < 0)
                fail(k, name(k) + (s.kind == OKind::Break ? " break" : " continue") + " outside its loop");
            break;
        case OKind::Call: case OKind::Return: case OKind::DoWhile:
            break;
        }
    }
    if (!open.empty())
        fail(open.back(), name(open.back()) + " is not closed");
}

} // namespace sp::gcode
