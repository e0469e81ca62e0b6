// The reader line by line: each line normalised and parsed, its block kept with its text, and
// the run over the program with its progress, errors and end.
#include "core/gcode/reader_private.h"

#include <cstring>

namespace sp::gcode::detail {

// One source line read and executed as one block (appended to the program).
void Reader::readLine(std::uint64_t offset, std::uint32_t length)
{
    const std::string& text = m_program.text;
    Block block;
    m_compBlock = false;
    block.textOffset = offset;
    block.textLength = length;
    block.line = m_line;
    const std::string_view line(text.data() + offset, length);
    m_normalized.normalize(line);
    if (m_normalized.hasComment)
        block.flags |= kHasComment;
    if (m_normalized.unclosedCommentColumn != 0) {
        error(m_normalized.unclosedCommentColumn, "comment '(' is not closed on this line");
    } else if (m_normalized.chars.empty()) {
        block.kind = m_normalized.hasComment ? BlockKind::Comment : BlockKind::Empty;
    } else if (m_normalized.chars == "%") {
        // A program that opens with % ends at the next one (RS274/NGC, LinuxCNC).
        block.kind = BlockKind::Other;
        if (m_contentSeen)
            m_programEnd = m_programEnd || m_openedWithPercent;
        else
            m_openedWithPercent = true;
    } else {
        std::size_t start = 0;
        if (m_normalized.chars[0] == '/') {
            block.flags |= kBlockDelete;
            start = 1;
        }
        const bool firmware = isFirmwareMCode(m_normalized.chars, start);
        if (isPolyBlock(m_normalized, start)) {
            if (!polyBlock(block, start))
                m_params.discardPending();
        } else if (!m_parser.parse(m_normalized, start, m_words, firmware)) {
            error(m_parser.errorColumn(), m_parser.errorMessage());
            m_params.discardPending();
        } else {
            if (m_words.programNumber || (firmware && m_words.gCount == 0))
                block.kind = BlockKind::Other; // its words are the M code's parameters
            else if (!executeLine(block))
                m_params.discardPending();
            else if (m_words.has('E'))
                noteExtrusion(block);
            if (m_comp.afterOff && block.motion >= 0) {
                m_comp.afterOff = false;
                m_compBlock = true;
            }
            if (m_compBlock && m_errors.empty()) {
                bool stops = false;
                for (int m = 0; m < m_words.mCount; ++m)
                    if (const int mc = m_words.mCodes[static_cast<std::size_t>(m)];
                        mc == 0 || mc == 1 || mc == 2 || mc == 30 || mc == 60)
                        stops = true;
                bool machine = false;
                for (int g = 0; g < m_words.gCount; ++g)
                    machine = machine || m_words.gCodes[static_cast<std::size_t>(g)] == G_53;
                m_comp.blocks.push_back(
                    {static_cast<std::uint32_t>(m_program.blocks.size()), evaluatedText(line, true), stops, machine});
            }
            m_params.commit();
            for (int m = 0; m < m_words.mCount; ++m)
                if (const int mc = m_words.mCodes[static_cast<std::size_t>(m)]; mc == 2 || mc == 30 || mc == 99)
                    m_programEnd = true; // M99 outside a subprogram call ends the program too
            for (int g = 0; g < m_words.gCount; ++g) {
                const int code = m_words.gCodes[static_cast<std::size_t>(g)];
                if (code == G_0 || code == G_1 || code == G_2 || code == G_3 || code == G_5_1 || code == G_6_2)
                    block.flags |= kExplicitMotion;
            }
            // In a program with subroutines or loops the export writes the lines that ran, in
            // the order they ran: a line whose words depend on parameters is written with the
            // values it had then (a parameter's value differs from one call or pass to the next).
            if (m_controlFlow && block.kind != BlockKind::Empty && line.find_first_of("#[") != std::string_view::npos)
                m_program.evaluatedBlocks.push_back(
                    {static_cast<std::uint32_t>(m_program.blocks.size()), evaluatedText(line)});
        }
    }
    m_contentSeen = m_contentSeen || block.kind != BlockKind::Empty;
    finishBlock(block);
}

// The lines after the program's end (M2, M30, the closing %) from `pos` on: not read, as
// LinuxCNC reads none of them; kept as blocks of their own, written unchanged.
void Reader::keepUnread(std::size_t pos)
{
    const std::string& text = m_program.text;
    const std::uint32_t endLine = m_line;
    std::size_t kept = 0;
    while (pos < text.size()) {
        const LineSpan l = lineAt(text, pos);
        Block block;
        block.textOffset = pos;
        block.textLength = static_cast<std::uint32_t>(l.length);
        block.line = ++m_line;
        m_normalized.normalize(std::string_view(text).substr(pos, l.length));
        const bool words = !m_normalized.chars.empty();
        block.kind = words ? BlockKind::Other : m_normalized.hasComment ? BlockKind::Comment : BlockKind::Empty;
        // Comments and the % that ends the tape after M2 or M30 are no unread lines.
        kept += words && m_normalized.chars != "%" ? 1 : 0;
        m_program.blocks.push_back(block);
        pos = l.next;
    }
    if (kept > 0) {
        m_line = endLine + 1;
        warning(1, std::to_string(kept) + (kept == 1 ? " line" : " lines") + " after the program's end at line " +
                       std::to_string(endLine) + " not read (LinuxCNC runs none of them): written unchanged");
    }
}

// The words of the line just parsed, with their values, and its comments: what the line does,
// without the parameters and expressions it was written with. `compensated`: without the
// cutter compensation codes, D, and the motion's code, G53 and words, which the export writes
// as the compensated motions (writeCompensatedBlocks()).
std::string Reader::evaluatedText(std::string_view line, bool compensated) const
{
    std::string out;
    auto number = [](double v) { return util::fixedDecimals(v, 6, false); };
    auto code = [&](char letter, int c) {
        out += letter;
        out += std::to_string(c / 10);
        if (c % 10)
            out += "." + std::to_string(c % 10);
        out += ' ';
    };
    if (m_words.has('N'))
        out += "N" + number(m_words.get('N')) + " ";
    const bool arc = m_state.motion == G_2 || m_state.motion == G_3;
    for (int g = 0; g < m_words.gCount; ++g) {
        const int c = m_words.gCodes[static_cast<std::size_t>(g)];
        if (!compensated || !(c == G_0 || c == G_1 || c == G_2 || c == G_3 || c == G_40 || c == G_41 ||
                              c == G_41_1 || c == G_42 || c == G_42_1 || c == G_53))
            code('G', c);
    }
    static const char kOrder[] = "XYZABCUVWIJKRPQLDHETSF";
    for (const char* c = kOrder; *c; ++c)
        if (m_words.has(*c) && !(compensated && (std::strchr("XYZIJKRD", *c) || (*c == 'P' && arc))))
            out += std::string(1, *c) + number(m_words.get(*c)) + " ";
    for (int m = 0; m < m_words.mCount; ++m)
        code('M', m_words.mCodes[static_cast<std::size_t>(m)] * 10);
    // The comments, as written.
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] == '(') {
            const std::size_t e = line.find(')', i);
            if (e == std::string_view::npos)
                break;
            out += std::string(line.substr(i, e - i + 1)) + " ";
            i = e;
        } else if (line[i] == ';') {
            out += std::string(line.substr(i));
            break;
        }
    }
    while (!out.empty() && out.back() == ' ')
        out.pop_back();
    return out;
}

void Reader::finishBlock(Block& block)
{
    if (m_state.inch)
        block.flags |= kInchUnits;
    if (!m_state.absolute)
        block.flags |= kIncremental;
    if (m_state.arcAbsolute)
        block.flags |= kArcCentersAbsolute;
    block.modal.plane = static_cast<std::uint8_t>(m_state.plane);
    block.modal.motion = static_cast<std::uint8_t>(m_state.motion < 0 ? 0 : m_state.motion / 10 + 1);
    block.modal.noCurves = (m_state.cutterComp || m_state.inverseTime || m_state.feedPerRev) ? 1 : 0;
    m_program.blocks.push_back(block);
}

bool Reader::run(const util::ProgressSink* progress, const util::CancelToken* cancel)
{
    const std::string& text = m_program.text;
    const std::size_t n = text.size();
    util::ProgressThrottle throttle(progress, "read");
    // Reserve once from the line count instead of growing (a regrowth copies and doubles the
    // peak memory of the largest arrays). Motions are at most one per line (two for G28 via).
    const std::size_t lineCount =
        static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
    m_files.push_back({m_options.fileName, 0, 0});
    m_fileName = &m_options.fileName;
    if (mayHaveControlFlow(text)) {
        if (!indexLines(0, 0))
            return false;
        m_controlFlow = !m_statements.empty();
    }
    if (!m_controlFlow) {
        // A program without O-word statements: each line once, in order (no line table).
        m_program.blocks.reserve(lineCount);
        m_program.motions.reserve(lineCount);
        std::size_t pos = 0;
        while (pos < n) {
            const LineSpan l = lineAt(text, pos);
            ++m_line;
            if ((m_line & 0x3fffu) == 0) {
                if (cancel != nullptr && cancel->cancelled()) {
                    m_cancelled = true;
                    return false;
                }
                throttle.report(static_cast<double>(pos) / static_cast<double>(n));
            }
            readLine(pos, static_cast<std::uint32_t>(l.length));
            pos = l.next;
            if (m_errors.size() >= m_options.maxErrors)
                return false;
            if (m_programEnd) {
                keepUnread(pos);
                break;
            }
        }
    } else {
        // Subroutines and control flow: the lines run in the order the statements say, each
        // run a block of its own (a loop's body as often as it runs), up to a budget.
        m_program.flattened = true;
        std::int64_t li = 0;
        std::size_t executed = 0;
        while (li >= 0 && static_cast<std::size_t>(li) < m_lines.size()) {
            const std::uint32_t l = static_cast<std::uint32_t>(li);
            const std::size_t file = fileOf(l);
            setLine(l);
            if (++executed > m_options.maxExecutedLines) {
                error(1, "more than " + std::to_string(m_options.maxExecutedLines) +
                             " lines run: an endless loop? (the budget is ReadOptions::maxExecutedLines)");
                return false;
            }
            if ((executed & 0x3fffu) == 0) {
                if (cancel != nullptr && cancel->cancelled()) {
                    m_cancelled = true;
                    return false;
                }
                throttle.report(std::min(0.99, static_cast<double>(l) / static_cast<double>(m_files[0].endLine)));
            }
            if (m_controlAt[l] >= 0) {
                li = runStatement(l, m_controlAt[l]);
            } else {
                readLine(m_lines[l].first, m_lines[l].second);
                li = l + 1;
                if (m_programEnd)
                    break; // M2, M30: LinuxCNC runs nothing after them
            }
            if (m_errors.size() >= m_options.maxErrors)
                return false;
            // Running off the end of the file the flow is in ends the program (in a subroutine
            // file without endsub it leaves the call unfinished: reported below).
            if (li == static_cast<std::int64_t>(m_files[file].endLine))
                break;
        }
        // M2 or M30 inside a call ends the program there (LinuxCNC's too); running off the end
        // of the file inside one does not.
        if (!m_calls.empty() && m_errors.empty() && !m_programEnd) {
            setLine(m_calls.back());
            error(1, "the program ends inside this subroutine call");
        }
    }
    // Reported at the line that opened the curve.
    if (m_nurbs.active) {
        m_line = m_nurbs.startLine;
        error(1, "the program ends inside this G06.2 curve (missing closing knots)");
    }
    if (m_g52.active) {
        m_line = m_g52.startLine;
        error(1, "the program ends inside this G5.2 curve (missing G5.3)");
    }
    if (m_errors.empty())
        writeCompensatedBlocks();
    throttle.report(1.0);
    return m_errors.empty();
}

} // namespace sp::gcode::detail
