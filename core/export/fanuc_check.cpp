#include "core/export/fanuc_check.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace sp::exporting {

namespace {

// One word of a block: its letter, and its value where it is a plain number.
struct Word {
    char letter = 0;
    bool plain = false; ///< a number as written, not an expression or parameter
    double value = 0.0;
    int decimals = 0; ///< digits after the point as written
};

// The words of a line, comments left out.
std::vector<Word> wordsOf(std::string_view line)
{
    std::vector<Word> out;
    std::size_t i = 0;
    while (i < line.size()) {
        const char c = line[i];
        if (c == '(') {
            const std::size_t e = line.find(')', i);
            i = e == std::string_view::npos ? line.size() : e + 1;
            continue;
        }
        if (c == ';')
            break;
        if (!std::isalpha(static_cast<unsigned char>(c))) {
            ++i;
            continue;
        }
        Word w;
        w.letter = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        ++i;
        while (i < line.size() && line[i] == ' ')
            ++i;
        std::size_t j = i;
        if (j < line.size() && (line[j] == '+' || line[j] == '-'))
            ++j;
        bool point = false;
        while (j < line.size() && (std::isdigit(static_cast<unsigned char>(line[j])) || (line[j] == '.' && !point))) {
            if (line[j] == '.')
                point = true;
            else if (point)
                ++w.decimals;
            ++j;
        }
        w.plain = j > i;
        if (w.plain)
            w.value = std::strtod(std::string(line.substr(i, j - i)).c_str(), nullptr);
        if (j == i) {
            // An expression or parameter: skip to the end of the bracket or the parameter name.
            int depth = 0;
            while (j < line.size()) {
                depth += line[j] == '[' ? 1 : line[j] == ']' ? -1 : 0;
                ++j;
                if (depth == 0 && (j >= line.size() || std::isalpha(static_cast<unsigned char>(line[j]))))
                    break;
            }
        }
        out.push_back(w);
        i = j;
    }
    return out;
}

int axisOf(char letter) { return letter == 'X' ? 0 : letter == 'Y' ? 1 : letter == 'Z' ? 2 : -1; }

class Checker {
public:
    explicit Checker(const FanucCheckOptions& o) : m_opt(o) {}

    void line(std::size_t n, std::string_view text)
    {
        m_line = n;
        const std::vector<Word> words = wordsOf(text);
        if (words.empty())
            return;
        bool hasK = false, hasAxis = false, group1 = false, curveStart = false, other = false;
        for (const Word& w : words) {
            hasK = hasK || w.letter == 'K';
            hasAxis = hasAxis || axisOf(w.letter) >= 0;
            if (w.letter == 'G') {
                const int g = static_cast<int>(std::lround(w.value * 10.0));
                curveStart = curveStart || g == 62;
                group1 = group1 || g == 0 || g == 10 || g == 20 || g == 30;
                other = other || g != 62;
            } else if (w.letter != 'K' && axisOf(w.letter) < 0 && w.letter != 'R' && w.letter != 'F' && w.letter != 'N') {
                other = true;
            }
            checkDecimals(w);
        }
        if (m_inCurve) {
            if ((hasK || hasAxis) && !curveStart && !other) {
                curveBlock(words, hasAxis);
                return;
            }
            find(m_knotOnly == 0 ? "PS1005" : "PS1004", "the curve ends before its " + std::to_string(m_order) +
                                                             " knot-only blocks (" + std::to_string(m_knotOnly) + ")");
            m_inCurve = false;
        }
        if (curveStart) {
            startCurve(words);
            return;
        }
        if (m_nurbsModal && hasAxis && !group1)
            find("PS1002", "a block after the curve moves in G06.2 mode without a knot");
        if (group1)
            m_nurbsModal = false;
        modal(words);
        move(words);
    }

    void finish()
    {
        if (m_inCurve)
            find("PS1004", "the program ends inside a curve");
    }

    FanucCheck result;

private:
    void find(const char* alarm, std::string what) { result.findings.push_back({m_line, alarm, std::move(what)}); }

    void checkDecimals(const Word& w)
    {
        const int most = m_inch ? m_opt.inchDecimals : m_opt.mmDecimals;
        const bool positional = axisOf(w.letter) >= 0 || w.letter == 'I' || w.letter == 'J' || w.letter == 'K' ||
                                w.letter == 'R';
        if (most >= 0 && positional && w.plain && w.decimals > most)
            find("decimals", std::string(1, w.letter) + " has " + std::to_string(w.decimals) + " decimals, the increment " +
                                 std::to_string(most));
    }

    void modal(const std::vector<Word>& words)
    {
        bool g05 = false, g051 = false;
        for (const Word& w : words) {
            if (w.letter != 'G')
                continue;
            const int g = static_cast<int>(std::lround(w.value * 10.0));
            switch (g) {
            case 200: m_inch = true; break;
            case 210: m_inch = false; break;
            case 900: m_absolute = true; break;
            case 910: m_absolute = false; break;
            case 400: m_comp = false; break;
            case 410: case 420: m_comp = true; break;
            case 930: m_feedMode = 93; break;
            case 940: m_feedMode = 94; break;
            case 950: m_feedMode = 95; break;
            case 121: m_polar = true; break;
            case 131: m_polar = false; break;
            case 50: g05 = true; break;
            case 51: g051 = true; break;
            case 280: case 300: case 530: case 650: case 660:
                m_known = {false, false, false};
                break;
            default:
                if (g >= 730 && g <= 890 && g != 800)
                    m_known = {false, false, false}; // a canned cycle ends where its R or initial plane is
                break;
            }
        }
        for (const Word& w : words) {
            if (g05 && w.letter == 'P' && w.plain)
                m_modeOn = w.value == 10000.0;
            if (g051 && w.letter == 'Q' && w.plain)
                m_modeOn = w.value == 1.0;
            if (w.letter == 'M' && w.plain && (w.value == 98.0 || w.value == 99.0))
                m_known = {false, false, false};
        }
    }

    // The position after a block's axis words; G92 sets it as given.
    void move(const std::vector<Word>& words)
    {
        bool g92 = false;
        for (const Word& w : words)
            g92 = g92 || (w.letter == 'G' && std::lround(w.value * 10.0) == 920);
        for (const Word& w : words) {
            const int a = axisOf(w.letter);
            if (a < 0)
                continue;
            if (!w.plain) {
                m_known[static_cast<std::size_t>(a)] = false;
            } else if (m_absolute || g92) {
                m_pos[static_cast<std::size_t>(a)] = w.value;
                m_known[static_cast<std::size_t>(a)] = true;
            } else {
                m_pos[static_cast<std::size_t>(a)] += w.value; // known only where it was
            }
        }
    }

    void startCurve(const std::vector<Word>& words)
    {
        ++result.curves;
        if (m_comp || m_feedMode == 93 || m_feedMode == 95 || m_polar)
            find("PS1006", "G06.2 under cutter compensation, G93, G95 or G12.1");
        if (m_opt.mode != FanucMode::None && !m_modeOn)
            find("mode", "G06.2 outside the smoothing mode");
        m_order = 4;
        for (const Word& w : words)
            if (w.letter == 'P' && w.plain)
                m_order = static_cast<int>(std::lround(w.value));
        // PS1009: the first control point is where the tool is.
        bool checked = false, all = true;
        for (const Word& w : words) {
            const int a = axisOf(w.letter);
            if (a < 0 || !w.plain)
                continue;
            const std::size_t k = static_cast<std::size_t>(a);
            // In G91 the first control point is a travel of 0 (the manual's rule), known or not.
            if (m_absolute && !m_known[k]) {
                all = false;
                continue;
            }
            checked = true;
            const double travel = m_absolute ? w.value - m_pos[k] : w.value;
            if (std::abs(travel) > 1e-9)
                find("PS1009", std::string("the first control point's ") + w.letter + " is not the current position");
        }
        if (checked && all)
            ++result.startsChecked;
        m_inCurve = true;
        m_nurbsModal = true;
        m_knots.clear();
        m_knotOnly = 0;
        curveBlock(words, true);
    }

    void curveBlock(const std::vector<Word>& words, bool controlPoint)
    {
        double k = 0.0;
        bool hasK = false;
        for (const Word& w : words)
            if (w.letter == 'K') {
                hasK = true;
                k = w.value;
            }
        if (!hasK) {
            find("PS1002", "a control point without a knot");
            return;
        }
        if (controlPoint && m_knotOnly > 0)
            find("PS1004", "a control point after the knot-only blocks");
        if (!controlPoint)
            ++m_knotOnly;
        m_knots.push_back(k);
        move(words);
        if (static_cast<int>(m_knotOnly) == m_order)
            closeCurve();
    }

    void closeCurve()
    {
        m_inCurve = false;
        const std::size_t p = static_cast<std::size_t>(m_order);
        const std::size_t n = m_knots.size();
        bool clamped = n >= 2 * p;
        for (std::size_t i = 1; clamped && i < p; ++i)
            clamped = m_knots[i] == m_knots[0] && m_knots[n - 1 - i] == m_knots[n - 1];
        if (!clamped)
            find("PS1007", "the first and the last " + std::to_string(p) + " knots are not each equal");
        std::size_t run = 1;
        for (std::size_t i = 1; i < n; ++i) {
            if (m_knots[i] < m_knots[i - 1])
                find("PS1007", "a knot smaller than the one before");
            run = m_knots[i] == m_knots[i - 1] ? run + 1 : 1;
            if (run == p + 1)
                find("PS1008", "a knot repeated more than " + std::to_string(p) + " times");
        }
    }

    const FanucCheckOptions& m_opt;
    std::size_t m_line = 0;
    bool m_inch = false, m_absolute = true, m_comp = false, m_polar = false, m_modeOn = false;
    int m_feedMode = 94;
    std::array<double, 3> m_pos{0.0, 0.0, 0.0};
    std::array<bool, 3> m_known{false, false, false};
    bool m_inCurve = false, m_nurbsModal = false;
    int m_order = 4;
    std::size_t m_knotOnly = 0;
    std::vector<double> m_knots;
};

} // namespace

FanucCheck checkFanucProgram(std::string_view text, const FanucCheckOptions& options)
{
    Checker c(options);
    std::size_t n = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view l = text.substr(start, end - start);
        if (!l.empty() && l.back() == '\r')
            l.remove_suffix(1);
        c.line(++n, l);
        if (end == text.size())
            break;
        start = end + 1;
    }
    c.finish();
    return c.result;
}

} // namespace sp::exporting
