#include "core/gcode/control_flow.h"

#include <string_view>

namespace sp::gcode {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Where a normalised line's statement starts: past a sequence number (N10, N10.5), if any.
std::size_t afterSequenceNumber(const std::string& s)
{
    std::size_t i = 0;
    if (i < s.size() && s[i] == 'N') {
        ++i;
        while (i < s.size() && (isDigit(s[i]) || s[i] == '.'))
            ++i;
    }
    return i;
}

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
    std::size_t i = afterSequenceNumber(s);
    if (i >= s.size() || s[i] != 'O')
        return false;
    const std::size_t oAt = i++;
    std::size_t labelEnd = i;
    if (i < s.size() && s[i] == '<') {
        labelEnd = s.find('>', i);
        if (labelEnd == std::string::npos)
            return false;
        ++labelEnd;
    } else if (i < s.size() && s[i] == '[') {
        // `o[#1] call`: the number is an expression, evaluated when the call runs (calls only).
        int depth = 0;
        for (labelEnd = i; labelEnd < s.size(); ++labelEnd) {
            depth += s[labelEnd] == '[' ? 1 : s[labelEnd] == ']' ? -1 : 0;
            if (depth == 0)
                break;
        }
        if (labelEnd >= s.size() || s.compare(labelEnd + 1, 4, "CALL") != 0)
            return false;
        out.kind = OKind::Call;
        out.label = s.substr(i, labelEnd + 1 - i);
        out.argsAt = static_cast<std::uint32_t>(labelEnd + 5);
        out.column = line.columnAt(oAt);
        return true;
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

namespace {

// A whole number written plainly at s[i…] (digits, an optional point and zeros after it):
// its value and `i` moved past it; false where it is none.
bool wholeNumber(const std::string& s, std::size_t& i, long& out)
{
    const std::size_t from = i;
    long v = 0;
    while (i < s.size() && isDigit(s[i]) && v < 100000000)
        v = v * 10 + (s[i++] - '0');
    if (i == from)
        return false;
    if (i < s.size() && s[i] == '.')
        for (++i; i < s.size() && s[i] == '0'; ++i) {
        }
    out = v;
    return i >= s.size() || !isDigit(s[i]);
}

} // namespace

bool parseSubprogramStatement(const NormalizedLine& line, OStatement& out, std::string& problem)
{
    const std::string& s = line.chars;
    std::size_t i = afterSequenceNumber(s);
    const std::size_t at = i;
    out.column = line.columnAt(at);
    if (s.compare(at, 1, "O") == 0) {
        ++i;
        long n = 0;
        if (!wholeNumber(s, i, n) || i != s.size())
            return false;
        out.kind = OKind::ProgramNumber;
        out.label = std::to_string(n);
        return true;
    }
    if (s.compare(at, 3, "M99") == 0 && (at + 3 == s.size() || !isDigit(s[at + 3]))) {
        out.kind = OKind::M99;
        if (at + 3 != s.size())
            problem = "M99 takes no other words on its line";
        return true;
    }
    if (s.compare(at, 3, "M98") != 0 || (at + 3 < s.size() && isDigit(s[at + 3])))
        return false;
    out.kind = OKind::M98;
    bool hasP = false;
    for (i = at + 3; i < s.size() && problem.empty();) {
        const char letter = s[i++];
        long v = 0;
        if ((letter != 'P' && letter != 'L') || !wholeNumber(s, i, v))
            problem = "M98 takes P (the subprogram) and L (the repeats), each a whole number, and no other words";
        else if (letter == 'P')
            out.label = std::to_string(v), hasP = true;
        else
            out.repeats = v;
    }
    if (problem.empty() && !hasP)
        problem = "Found 'm98' code with no P-word";
    return true;
}

namespace {

// Pairs the statements of a ControlStructure: each opening statement with its closing one,
// the branches of an if chain with its end, break and continue with their loop.
class FlowMatcher {
public:
    explicit FlowMatcher(ControlStructure& cs) : m_cs(cs), m_st(cs.statements) {}

    void run()
    {
        for (std::int32_t k = 0; k < static_cast<std::int32_t>(m_st.size()); ++k)
            statement(k);
        if (!m_open.empty())
            fail(m_open.back(), name(m_open.back()) + " is not closed");
    }

private:
    OStatement& at(std::int32_t k) { return m_st[static_cast<std::size_t>(k)]; }
    void fail(std::int32_t k, std::string message)
    {
        if (m_cs.problem.empty()) {
            m_cs.problem = std::move(message);
            m_cs.problemAt = k;
        }
    }
    std::string name(std::int32_t k) { return "o" + at(k).label; }
    // The innermost open statement of `kinds` with the same label, or −1.
    std::int32_t findOpen(const std::string& label, std::initializer_list<OKind> kinds)
    {
        for (std::size_t d = m_open.size(); d-- > 0;) {
            const OStatement& o = at(m_open[d]);
            for (OKind kind : kinds)
                if (o.kind == kind && o.label == label)
                    return m_open[d];
        }
        return -1;
    }

    void statement(std::int32_t k)
    {
        OStatement& s = at(k);
        switch (s.kind) {
        case OKind::Sub:
            if (m_cs.subs.count(s.label))
                fail(k, "subroutine " + name(k) + " is defined twice");
            m_cs.subs[s.label] = k;
            m_open.push_back(k);
            break;
        case OKind::If: case OKind::Do: case OKind::Repeat: m_open.push_back(k); break;
        case OKind::While: {
            // After an open `do` of the same label this closes the do loop.
            const std::int32_t d = findOpen(s.label, {OKind::Do});
            if (d >= 0 && m_open.back() == d) {
                s.kind = OKind::DoWhile;
                s.partner = d;
                at(d).partner = k;
                m_open.pop_back();
            } else {
                m_open.push_back(k);
            }
            break;
        }
        case OKind::ElseIf: case OKind::Else: branch(k); break;
        case OKind::EndIf: case OKind::EndWhile: case OKind::EndRepeat: case OKind::EndSub: close(k); break;
        case OKind::Break: case OKind::Continue:
            s.partner = findOpen(s.label, {OKind::While, OKind::Do, OKind::Repeat});
            if (s.partner < 0)
                fail(k, name(k) + (s.kind == OKind::Break ? " break" : " continue") + " outside its loop");
            break;
        case OKind::Call: case OKind::Return: case OKind::DoWhile: break;
        case OKind::ProgramNumber: case OKind::M98: case OKind::M99: break;
        }
    }

    // `elseif` or `else`: the next branch of the open if chain.
    void branch(std::int32_t k)
    {
        const OStatement& s = at(k);
        const std::int32_t o = m_open.empty() ? -1 : m_open.back();
        const OStatement* top = o >= 0 ? &at(o) : nullptr;
        if (top == nullptr || top->label != s.label || (top->kind != OKind::If && top->kind != OKind::ElseIf)) {
            fail(k, name(k) + (s.kind == OKind::Else ? " else" : " elseif") + " without its if");
            return;
        }
        at(o).partner = k;
        m_open.back() = k;
    }

    // `endif`, `endwhile`, `endrepeat`, `endsub`: closes the innermost open statement.
    void close(std::int32_t k)
    {
        OStatement& s = at(k);
        const OKind want = s.kind == OKind::EndWhile    ? OKind::While
                           : s.kind == OKind::EndRepeat ? OKind::Repeat
                           : s.kind == OKind::EndSub    ? OKind::Sub
                                                        : OKind::If;
        const std::int32_t o = m_open.empty() ? -1 : m_open.back();
        const OStatement* top = o >= 0 ? &at(o) : nullptr;
        const bool ok = top != nullptr && top->label == s.label &&
                        (top->kind == want ||
                         (want == OKind::If && (top->kind == OKind::ElseIf || top->kind == OKind::Else)));
        if (!ok) {
            fail(k, name(k) + " closes nothing open (an unmatched or misnested label)");
            return;
        }
        m_open.pop_back();
        at(o).partner = k;
        if (want != OKind::If) {
            s.partner = o;
            return;
        }
        // Every branch of the chain learns its end.
        for (std::int32_t b = k - 1; b >= 0; --b) {
            OStatement& c = at(b);
            if (c.label == s.label && (c.kind == OKind::If || c.kind == OKind::ElseIf || c.kind == OKind::Else) &&
                c.end < 0) {
                c.end = k;
                if (c.kind == OKind::If)
                    break;
            }
        }
    }

    ControlStructure& m_cs;
    std::vector<OStatement>& m_st;
    std::vector<std::int32_t> m_open; // if/elseif/else chains, loops and subs not yet closed
};

} // namespace

void matchControlFlow(ControlStructure& cs)
{
    FlowMatcher(cs).run();
}

} // namespace sp::gcode
