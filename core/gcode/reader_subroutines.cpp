// The reader's O-word control flow and subroutines: the program's lines indexed with their
// statements, loops and branches run, subroutines called from the program or from files.
#include "core/gcode/reader_private.h"

#include <iterator>

namespace sp::gcode::detail {

// Whether the text has a line that may be an O-word statement (its first word, after an
// optional N number or block delete, is an O followed by a label that is not alone on the line).
bool Reader::mayHaveControlFlow(std::string_view text)
{
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t i = pos;
        auto skipBlank = [&] {
            while (i < text.size() && (text[i] == ' ' || text[i] == '\t'))
                ++i;
        };
        skipBlank();
        if (i < text.size() && text[i] == '/') {
            ++i;
            skipBlank();
        }
        if (i < text.size() && (text[i] == 'N' || text[i] == 'n')) {
            ++i;
            while (i < text.size() && ((text[i] >= '0' && text[i] <= '9') || text[i] == ' ' || text[i] == '\t'))
                ++i;
        }
        if (i < text.size() && (text[i] == 'O' || text[i] == 'o'))
            return true; // the pre-scan decides (a program number is no statement)
        if (i + 2 < text.size() && (text[i] == 'M' || text[i] == 'm') && text[i + 1] == '9' && text[i + 2] == '8')
            return true; // M98: a Fanuc-style subprogram call

        const std::size_t eol = text.find('\n', pos);
        if (eol == std::string_view::npos)
            break;
        pos = eol + 1;
    }
    return false;
}

// The lines of text [from, end) appended to the line table, as file `file`; their O-word
// statements appended to the control structure, matched. Returns false with an error where the
// structure is broken.
bool Reader::indexLines(std::uint64_t from, std::uint32_t file)
{
    const std::string& text = m_program.text;
    const std::uint32_t firstLine = static_cast<std::uint32_t>(m_lines.size());
    m_files[file].firstLine = firstLine;
    std::uint64_t pos = from;
    while (pos < text.size()) {
        const LineSpan l = lineAt(text, pos);
        m_lines.push_back({pos, static_cast<std::uint32_t>(l.length)});
        pos = l.next;
    }
    m_files[file].endLine = static_cast<std::uint32_t>(m_lines.size());
    m_controlAt.resize(m_lines.size(), -1);
    ControlStructure cs;
    NormalizedLine nl;
    std::vector<OStatement> subprogram;
    bool hasM98 = false;
    std::string firstProblem;
    std::uint32_t problemLine = 0, problemColumn = 1;
    for (std::uint32_t li = firstLine; li < m_lines.size(); ++li) {
        const auto [off, len] = m_lines[li];
        const std::string_view line(text.data() + off, len);
        const std::size_t first = line.find_first_not_of(" \t/");
        if (first == std::string_view::npos)
            continue;
        const char c = line[first];
        if (c != 'O' && c != 'o' && c != 'N' && c != 'n' && c != 'M' && c != 'm')
            continue;
        nl.normalize(line);
        OStatement st;
        std::string problem;
        if (parseOStatement(nl, st)) {
            st.line = li;
            cs.statements.push_back(std::move(st));
        } else if (parseSubprogramStatement(nl, st, problem)) {
            st.line = li;
            hasM98 = hasM98 || st.kind == OKind::M98;
            if (!problem.empty() && firstProblem.empty()) {
                firstProblem = problem;
                problemLine = li;
                problemColumn = st.column;
            }
            subprogram.push_back(std::move(st));
        }
    }
    // Program numbers and M99 are subprogram statements only in a program that calls with
    // M98; in any other (a Fanuc program's own number, an M99 that ends it) they are blocks.
    if (hasM98) {
        if (!firstProblem.empty()) {
            setLine(problemLine);
            error(problemColumn, firstProblem);
            return false;
        }
        std::vector<OStatement> all;
        all.reserve(cs.statements.size() + subprogram.size());
        std::merge(std::make_move_iterator(cs.statements.begin()), std::make_move_iterator(cs.statements.end()),
                   std::make_move_iterator(subprogram.begin()), std::make_move_iterator(subprogram.end()),
                   std::back_inserter(all), [](const OStatement& a, const OStatement& b) { return a.line < b.line; });
        cs.statements = std::move(all);
    }
    matchControlFlow(cs);
    const std::int32_t base = static_cast<std::int32_t>(m_statements.size());
    for (OStatement& st : cs.statements) {
        if (st.partner >= 0)
            st.partner += base;
        if (st.end >= 0)
            st.end += base;
        m_controlAt[st.line] = static_cast<std::int32_t>(m_statements.size());
        m_statements.push_back(std::move(st));
    }
    for (const auto& [label, k] : cs.subs)
        if (!m_subs.count(label))
            m_subs[label] = k + base;
    for (std::int32_t k = base; k < static_cast<std::int32_t>(m_statements.size()); ++k)
        if (m_statements[static_cast<std::size_t>(k)].kind == OKind::ProgramNumber)
            m_programNumbers.emplace(m_statements[static_cast<std::size_t>(k)].label, k);
    if (!cs.problem.empty()) {
        const OStatement& at = m_statements[static_cast<std::size_t>(cs.problemAt + base)];
        setLine(at.line);
        error(at.column, cs.problem);
        return false;
    }
    return true;
}

// Diagnostics from here on name line `li` of the line table (its file, its line number there).
void Reader::setLine(std::uint32_t li)
{
    for (std::size_t f = m_files.size(); f-- > 0;)
        if (li >= m_files[f].firstLine && li < m_files[f].endLine) {
            m_fileName = f == 0 ? &m_options.fileName : &m_files[f].name;
            m_line = li - m_files[f].firstLine + 1;
            return;
        }
}

// Evaluates the bracketed values of a statement from `pos` (call arguments: as many as there
// are; a condition or a count: exactly one).
bool Reader::statementValues(const OStatement& st, std::vector<double>& values, bool one)
{
    std::size_t pos = st.argsAt;
    values.clear();
    while (pos < m_normalized.chars.size()) {
        if (m_normalized.chars[pos] != '[') {
            error(m_normalized.columnAt(pos), "o" + st.label + ": values are written in [ ]");
            return false;
        }
        double v = 0.0;
        if (!m_parser.evaluateAt(m_normalized, pos, v)) {
            error(m_parser.errorColumn(), m_parser.errorMessage());
            return false;
        }
        values.push_back(v);
    }
    if (one && values.size() != 1) {
        error(st.column, "o" + st.label + " needs one value in [ ]");
        return false;
    }
    return true;
}

// Finds subroutine `label` where LinuxCNC would: in the program, else in a file of its name
// next to the program (o<name> call → name.ngc; o123 call → 123.ngc). −1 when there is none.
std::int32_t Reader::findSub(const std::string& label)
{
    if (const auto it = m_subs.find(label); it != m_subs.end())
        return it->second;
    if (m_options.subroutineDir.empty())
        return -1;
    const std::string base = label[0] == '<' ? label.substr(1, label.size() - 2) : label;
    const std::string path = m_options.subroutineDir + "/" + base + ".ngc";
    auto text = util::readFile(path);
    if (!text)
        return -1;
    const std::uint64_t from = m_program.text.size() + 1;
    m_program.text += '\n';
    m_program.text += *text;
    m_files.push_back({path, 0, 0});
    if (!indexLines(from, static_cast<std::uint32_t>(m_files.size() - 1)))
        return -2;
    const auto it = m_subs.find(label);
    return it == m_subs.end() ? -1 : it->second;
}

// Executes the O-word statement on line table entry `li` (a block of its own, which the export
// leaves out); returns the line to run next, or −1 to stop (an error was reported).
// `endsub`, `return` and `call`: into and out of a subroutine.
std::int64_t Reader::subroutineStatement(const OStatement& st, std::uint32_t li)
{
    auto stmt = [&](std::int32_t i) -> const OStatement& { return m_statements[static_cast<std::size_t>(i)]; };
    std::vector<double> v;
    switch (st.kind) {
    case OKind::EndSub: case OKind::Return: {
        if (!m_callRepeats.empty() && m_callRepeats.back() >= 0) {
            error(st.column, "o" + st.label + (st.kind == OKind::Return ? " return" : " endsub") +
                                 " inside an M98 subprogram (it returns with M99)");
            return -1;
        }
        if (m_calls.empty()) {
            error(st.column, "o" + st.label + (st.kind == OKind::Return ? " return" : " endsub") +
                                 " outside a subroutine call");
            return -1;
        }
        if (st.argsAt < m_normalized.chars.size()) { // `return [v]` or `endsub [v]`
            if (!statementValues(st, v, true))
                return -1;
        }
        const std::uint32_t back = m_calls.back();
        m_calls.pop_back();
        m_callRepeats.pop_back();
        m_params.leaveCall();
        m_params.setNamed("_VALUE", v.empty() ? 0.0 : v[0]);
        m_params.setNamed("_VALUE_RETURNED", v.empty() ? 0.0 : 1.0);
        return back + 1;
    }
    case OKind::Call: {
        if (!statementValues(st, v, false))
            return -1;
        if (v.size() > static_cast<std::size_t>(ParameterStore::kSubroutineParameters)) {
            error(st.column, "o" + st.label + " call: more than 30 arguments");
            return -1;
        }
        std::string label = st.label;
        if (label[0] == '[') { // `o[expression] call`: the number the expression has now
            NormalizedLine expression;
            expression.normalize(label);
            double n = 0.0;
            if (!m_parser.evaluate(expression, n) || !(n >= 0.0 && n < 1e9) || n != std::round(n)) {
                error(st.column, "o" + label + " call: the expression must give a whole number from 0 up");
                return -1;
            }
            label = std::to_string(static_cast<long>(n));
        }
        const std::int32_t sub = findSub(label);
        if (sub == -2)
            return -1;
        if (sub < 0) {
            error(st.column, "subroutine o" + label + " is not defined" +
                                 (m_options.subroutineDir.empty() ? std::string() : " (nor found as a file next to the program)"));
            return -1;
        }
        if (m_calls.size() >= kMaxCallDepth) {
            error(st.column, "subroutines nested deeper than " + std::to_string(kMaxCallDepth) + " calls");
            return -1;
        }
        m_params.enterCall(v);
        m_calls.push_back(li);
        m_callRepeats.push_back(-1);
        return stmt(sub).line + 1;
    }
    default: return li + 1;
    }
}

// M98 P… L…: into subprogram P (its O line), L times; M99: back, or into it again while
// repeats are left; M99 outside any call ends the program, as in LinuxCNC. The subprogram's
// parameters are the caller's (no scope of its own).
std::int64_t Reader::subprogramStatement(const OStatement& st, std::uint32_t li)
{
    auto start = [&](const std::string& label) -> std::int64_t {
        const auto it = m_programNumbers.find(label);
        if (it == m_programNumbers.end())
            return -1;
        return static_cast<std::int64_t>(m_statements[static_cast<std::size_t>(it->second)].line) + 1;
    };
    if (st.kind == OKind::ProgramNumber)
        return li + 1; // the flow runs into a subprogram as LinuxCNC's does
    if (st.kind == OKind::M98) {
        if (m_subs.count(st.label)) { // LinuxCNC finds the o-word sub and will not run it so
            error(st.column, "'O.... sub' subroutine must be called with 'O.... call'");
            return -1;
        }
        const std::int64_t first = start(st.label);
        if (first < 0) {
            error(st.column, "M98 P" + st.label + ": the program has no O" + st.label);
            return -1;
        }
        if (m_calls.size() >= kMaxCallDepth) {
            error(st.column, "subprograms nested deeper than " + std::to_string(kMaxCallDepth) + " calls");
            return -1;
        }
        m_calls.push_back(li);
        if (st.repeats <= 0) {
            // L0 runs nothing but leaves its call open, as LinuxCNC 2.9's interpreter does
            // (measured with rs274): the next M99 returns to the line after this M98, so the
            // lines between run twice.
            m_callRepeats.push_back(0);
            return li + 1;
        }
        m_callRepeats.push_back(st.repeats - 1);
        return first;
    }
    if (m_calls.empty()) { // M99 in the main program: its end
        m_programEnd = true;
        return -1;
    }
    if (m_callRepeats.back() < 0) {
        error(st.column, "M99 inside an o-word subroutine call (it returns with endsub or return)");
        return -1;
    }
    const std::uint32_t caller = m_calls.back();
    if (m_callRepeats.back() > 0) {
        --m_callRepeats.back();
        return start(m_statements[static_cast<std::size_t>(m_controlAt[caller])].label);
    }
    m_calls.pop_back();
    m_callRepeats.pop_back();
    return caller + 1;
}

// `repeat`, `endrepeat`, `break` and `continue`, with LinuxCNC's flags for the last two.
std::int64_t Reader::loopStatement(const OStatement& st, std::uint32_t li, std::int32_t k)
{
    auto stmt = [&](std::int32_t i) -> const OStatement& { return m_statements[static_cast<std::size_t>(i)]; };
    std::vector<double> v;
    switch (st.kind) {
    case OKind::Repeat: {
        auto& count = m_repeats[k];
        if (!m_loopBack) {
            if (!statementValues(st, v, true))
                return -1;
            count = static_cast<long>(std::lround(v[0]));
        }
        m_loopBack = false;
        if (count > 0) {
            --count;
            return li + 1;
        }
        return stmt(st.partner).line + 1;
    }
    case OKind::EndRepeat:
        m_loopBack = true;
        return stmt(st.partner).line;
    case OKind::Break: case OKind::Continue: {
        const OStatement& loop = stmt(st.partner);
        if (loop.kind == OKind::Repeat) {
            error(st.column, "o" + st.label + (st.kind == OKind::Break ? " break" : " continue") +
                                 " needs a while or do loop (LinuxCNC has none for repeat)");
            return -1;
        }
        if (st.kind == OKind::Continue) {
            if (loop.kind == OKind::While)
                return loop.line; // its condition again
            m_doingContinue = true; // a do loop: its closing while tests, and the flag stays
            return stmt(loop.partner).line;
        }
        if (loop.kind == OKind::Do)
            return stmt(loop.partner).line + 1; // its closing while, reached by skipping, clears it
        m_doingBreak = true;
        if (m_doingContinue) { // LinuxCNC's endwhile, reached by skipping, loops back instead
            m_doingContinue = false;
            return loop.line;
        }
        return stmt(loop.partner).line + 1;
    }
    default: return li + 1;
    }
}

std::int64_t Reader::runStatement(std::uint32_t li, std::int32_t k)
{
    const OStatement st = m_statements[static_cast<std::size_t>(k)]; // copy: findSub may grow the table
    const auto [off, len] = m_lines[li];
    const std::string_view line(m_program.text.data() + off, len);
    m_normalized.normalize(line);
    Block block;
    block.textOffset = off;
    block.textLength = len;
    block.line = m_line;
    block.kind = BlockKind::Control;
    if (m_normalized.hasComment)
        block.flags |= kHasComment;
    finishBlock(block);
    auto stmt = [&](std::int32_t i) -> const OStatement& { return m_statements[static_cast<std::size_t>(i)]; };
    std::vector<double> v;
    switch (st.kind) {
    case OKind::EndSub: case OKind::Return: case OKind::Call:
        return subroutineStatement(st, li);
    case OKind::ProgramNumber: case OKind::M98: case OKind::M99:
        return subprogramStatement(st, li);
    case OKind::Repeat: case OKind::EndRepeat: case OKind::Break: case OKind::Continue:
        return loopStatement(st, li, k);
    case OKind::Sub:
        // A definition met in the flow is skipped; calls enter below it.
        return stmt(st.partner).line + 1;
    case OKind::If: case OKind::ElseIf: {
        // An elseif reached from the branch before it (not by that branch's false condition):
        // that branch ran.
        if (st.kind == OKind::ElseIf && m_conditionAt != li)
            return stmt(st.end).line + 1;
        m_conditionAt = kNoLine;
        if (!statementValues(st, v, true))
            return -1;
        if (v[0] != 0.0)
            return li + 1;
        const OStatement& next = stmt(st.partner);
        if (next.kind == OKind::ElseIf) {
            m_conditionAt = next.line; // its condition decides
            return next.line;
        }
        return next.line + 1; // into the else branch, or past the endif
    }
    case OKind::Else:
        // Reached from the branch before it: that branch ran.
        return stmt(st.end).line + 1;
    case OKind::EndIf:
        return li + 1;
    case OKind::While: {
        if (!statementValues(st, v, true))
            return -1;
        if (v[0] != 0.0)
            return li + 1;
        m_doingContinue = false; // the endwhile reached by skipping clears it (the test is false again)
        return stmt(st.partner).line + 1;
    }
    case OKind::EndWhile:
        return stmt(st.partner).line;
    case OKind::Do:
        return li + 1;
    case OKind::DoWhile: {
        if (!statementValues(st, v, true))
            return -1;
        if (v[0] != 0.0 && !m_doingBreak)
            return stmt(st.partner).line + 1;
        m_doingBreak = false;
        return li + 1;
    }
    }
    return li + 1;
}

std::size_t Reader::fileOf(std::uint32_t li) const
{
    for (std::size_t f = m_files.size(); f-- > 0;)
        if (li >= m_files[f].firstLine && li < m_files[f].endLine)
            return f;
    return 0;
}

} // namespace sp::gcode::detail
