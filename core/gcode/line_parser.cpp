#include "core/gcode/line_parser.h"

#include "core/util/tolerances.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sp::gcode {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr int kMaxExpressionDepth = 64; // bounds recursion on hostile input

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isLetter(char c) { return c >= 'A' && c <= 'Z'; }

/// The largest magnitude a word may have (util::kMaxCoordinate, kMaxFeed); +inf where the
/// reader checks the word itself (G and M codes, P, L, S and the like).
double wordLimit(char c)
{
    switch (c) {
    case 'X': case 'Y': case 'Z': case 'A': case 'B': case 'C': case 'U': case 'V': case 'W':
    case 'I': case 'J': case 'K': case 'R': case 'Q':
        return util::kMaxCoordinate;
    case 'F': return util::kMaxFeed;
    default: return std::numeric_limits<double>::infinity();
    }
}

// Exact powers of ten: a decimal with at most 15 significant digits divided by one of these is
// correctly rounded (both operands are exact doubles), so it equals strtod's result.
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                             1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                             1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

} // namespace

namespace {

// Whether the comment text after `(` starts with one of LinuxCNC's active comment words: MSG,
// DEBUG, PRINT, LOG… and PROBE…, in any case, after spaces.
bool isExecutedComment(std::string_view c)
{
    const std::size_t i = c.find_first_not_of(" \t");
    if (i == std::string_view::npos)
        return false;
    auto startsWith = [&](std::string_view word) {
        if (c.size() - i < word.size())
            return false;
        for (std::size_t k = 0; k < word.size(); ++k) {
            const char ch = c[i + k];
            if ((ch >= 'a' && ch <= 'z' ? static_cast<char>(ch - 'a' + 'A') : ch) != word[k])
                return false;
        }
        return true;
    };
    return startsWith("MSG,") || startsWith("DEBUG,") || startsWith("PRINT,") || startsWith("LOG") ||
           startsWith("PROBEOPEN") || startsWith("PROBECLOSE");
}

} // namespace

void NormalizedLine::normalize(std::string_view line)
{
    chars.clear();
    columns.clear();
    hasComment = false;
    executedComment = false;
    unclosedCommentColumn = 0;
    const std::size_t n = line.size();
    for (std::size_t i = 0; i < n; ++i) {
        const char c = line[i];
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v')
            continue;
        if (c == '(') {
            hasComment = true;
            const std::size_t close = line.find(')', i + 1);
            if (close == std::string_view::npos) {
                unclosedCommentColumn = static_cast<std::uint32_t>(i + 1);
                return;
            }
            executedComment = executedComment || isExecutedComment(line.substr(i + 1, close - i - 1));
            i = close;
            continue;
        }
        if (c == ';') {
            hasComment = true;
            return;
        }
        chars.push_back(c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c);
        columns.push_back(static_cast<std::uint32_t>(i + 1));
    }
}

bool LineParser::fail(std::size_t at, std::string message)
{
    m_errorColumn = m_line->columnAt(at);
    m_errorMessage = std::move(message);
    return false;
}

bool LineParser::evaluate(const NormalizedLine& line, double& out)
{
    m_line = &line;
    m_pos = 0;
    m_depth = 0;
    if (!parseRealValue(out))
        return false;
    if (m_pos != line.chars.size())
        return fail(m_pos, "unexpected text after value");
    return true;
}

bool LineParser::evaluateAt(const NormalizedLine& line, std::size_t& pos, double& out)
{
    m_line = &line;
    m_pos = pos;
    m_depth = 0;
    if (!parseRealValue(out))
        return false;
    pos = m_pos;
    return true;
}

// `#n = value` or `#<name> = value`: queued, to take effect after the line (RS274/NGC).
bool LineParser::parseAssignment()
{
    const std::size_t at = m_pos;
    ++m_pos;
    int number = 0;
    std::string name;
    if (!parseParameterTarget(number, name))
        return false;
    if (peek() != '=')
        return fail(m_pos, "expected '=' after parameter in assignment");
    ++m_pos;
    double v = 0.0;
    if (!parseRealValue(v))
        return false;
    if (!name.empty() && m_params.readOnly(name))
        return fail(at, "#<" + name + "> is read-only: it tells the interpreter's state");
    if (!name.empty())
        m_params.queueNamed(std::move(name), v);
    else if (m_params.validNumber(number))
        m_params.queueNumbered(number, v);
    else
        return fail(at, "parameter number out of range (1 to 5602)");
    return true;
}

// Polar coordinates (LinuxCNC): @ distance, ^ angle in degrees.
bool LineParser::parsePolarWord(Words& words)
{
    const char c = m_line->chars[m_pos];
    const std::size_t at = m_pos++;
    bool& has = c == '@' ? words.hasPolarDistance : words.hasPolarAngle;
    if (has)
        return fail(at, std::string("word '") + c + "' appears twice on one line");
    double v = 0.0;
    if (m_pos >= m_line->chars.size())
        return fail(at, std::string("missing value after '") + c + "'");
    if (!parseRealValue(v))
        return false;
    if (!std::isfinite(v))
        return fail(at, std::string("value of '") + c + "' is not finite");
    if (c == '@' && std::abs(v) > util::kMaxCoordinate)
        return fail(at, "polar distance beyond any machine's range (at most 1e+06)");
    has = true;
    (c == '@' ? words.polarDistance : words.polarAngle) = v;
    if (!(words.hasPolarDistance && words.hasPolarAngle))
        words.polarColumn = m_line->columnAt(at); // the first polar word of the line
    return true;
}

// A G or M code of value v, at letterAt.
bool LineParser::addCode(Words& words, char c, double v, std::size_t letterAt)
{
    const double scaled = v * 10.0;
    const double rounded = std::round(scaled);
    if (std::abs(scaled - rounded) > 1e-6 || rounded < 0.0 || rounded > 1e6)
        return fail(letterAt, std::string("bad ") + c + " code");
    const int code = static_cast<int>(rounded);
    if (c == 'G') {
        if (words.gCount == Words::kMaxCodes)
            return fail(letterAt, "too many G codes on one line");
        words.gCodes[static_cast<std::size_t>(words.gCount)] = code;
        words.gColumns[static_cast<std::size_t>(words.gCount++)] = m_line->columnAt(letterAt);
        return true;
    }
    if (code % 10 != 0)
        return fail(letterAt, "M codes have no decimal part");
    if (words.mCount == Words::kMaxCodes)
        return fail(letterAt, "too many M codes on one line");
    words.mCodes[static_cast<std::size_t>(words.mCount)] = code / 10;
    words.mColumns[static_cast<std::size_t>(words.mCount++)] = m_line->columnAt(letterAt);
    return true;
}

bool LineParser::parse(const NormalizedLine& line, std::size_t startIndex, Words& words,
                       bool flagWords)
{
    m_line = &line;
    m_pos = startIndex;
    m_depth = 0;
    words.clear();
    const std::size_t n = line.chars.size();
    while (m_pos < n) {
        const char c = line.chars[m_pos];
        if (c == '#') {
            if (!parseAssignment())
                return false;
            continue;
        }
        if (c == '@' || c == '^') {
            if (!parsePolarWord(words))
                return false;
            continue;
        }
        if (!isLetter(c)) {
            std::string msg = "unexpected character '";
            msg += c;
            msg += '\'';
            return fail(m_pos, std::move(msg));
        }
        const std::size_t letterAt = m_pos;
        ++m_pos;
        if (c == 'E' && letterAt > 0 && (isDigit(line.chars[letterAt - 1]) || line.chars[letterAt - 1] == '.') &&
            line.columnAt(letterAt) == line.columnAt(letterAt - 1) + 1 &&
            (isDigit(peek()) || ((peek() == '+' || peek() == '-') && m_pos + 1 < n && isDigit(line.chars[m_pos + 1])))) {
            // `X1e300` would read as X1 and an E word: G-code writes no exponents.
            return fail(letterAt, "a number with an exponent (as in 1e300) is not G-code: write it out in full "
                                  "(an E word needs a space before it)");
        }
        if (c == 'O') {
            // Program number (Fanuc `O1000`, or `O0001` before a program). O-word control flow
            // (sub, call, if, while, ...) is taken by the reader before a line gets here
            // (control_flow.h); an O-word left is one it does not know.
            if (letterAt == startIndex && isDigit(peek())) {
                double number = 0.0;
                if (!parseNumber(number))
                    return false;
                if (m_pos == n) {
                    words.programNumber = true;
                    return true;
                }
            }
            return fail(letterAt, "O-word subroutines and control flow are not supported");
        }
        double v = 0.0;
        if (flagWords && (m_pos >= n || isLetter(peek()))) {
            // a flag parameter: no value
        } else if (m_pos >= n) {
            return fail(letterAt, std::string("missing value after '") + c + "'");
        } else if (!parseRealValue(v)) {
            return false;
        }
        if (!std::isfinite(v))
            return fail(letterAt, std::string("value of '") + c + "' is not finite");
        if (const double limit = wordLimit(c); std::abs(v) > limit) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "%c%g is beyond any machine's range (at most %g)", c, v, limit);
            return fail(letterAt, buf);
        }
        if (c == 'G' || c == 'M') {
            if (!addCode(words, c, v, letterAt))
                return false;
            continue;
        }
        const auto bit = 1u << (c - 'A');
        if (words.present & bit)
            return fail(letterAt, std::string("word '") + c + "' appears twice on one line");
        words.present |= bit;
        words.value[static_cast<std::size_t>(c - 'A')] = v;
        words.column[static_cast<std::size_t>(c - 'A')] = line.columnAt(letterAt);
    }
    return true;
}

bool LineParser::parseRealValue(double& out)
{
    const char c = peek();
    if (c == '[')
        return parseBracketExpression(out);
    if (c == '#')
        return parseParameterRef(out);
    if (c == '+' || c == '-') {
        // A sign binds to the value that follows: X-#1, X-[1+2], X-.5. Signs nest as brackets do
        // (X----1), under the same bound.
        if (++m_depth > kMaxExpressionDepth)
            return fail(m_pos, "signs nested too deeply");
        ++m_pos;
        double v = 0.0;
        if (!parseRealValue(v))
            return false;
        --m_depth;
        out = c == '-' ? -v : v;
        return true;
    }
    if (isDigit(c) || c == '.')
        return parseNumber(out);
    if (isLetter(c))
        return parseFunction(out);
    if (c == '\0')
        return fail(m_pos, "missing value at end of line");
    return fail(m_pos, std::string("expected a number, found '") + c + "'");
}

bool LineParser::parseNumber(double& out)
{
    const std::string& s = m_line->chars;
    const std::size_t begin = m_pos;
    std::size_t i = m_pos;
    std::uint64_t mantissa = 0;
    int digits = 0;
    int fractionDigits = 0;
    bool dot = false;
    bool anyDigit = false;
    for (; i < s.size(); ++i) {
        const char c = s[i];
        if (isDigit(c)) {
            anyDigit = true;
            if (mantissa == 0 && c == '0' && !dot) // leading zeros carry no digits
                continue;
            if (digits < 19)
                mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
            ++digits;
            if (dot)
                ++fractionDigits;
        } else if (c == '.') {
            if (dot)
                return fail(i, "number with two decimal points");
            dot = true;
        } else {
            break;
        }
    }
    if (!anyDigit)
        return fail(begin, "expected digits");
    m_pos = i;
    if (digits <= 15 && fractionDigits <= 22) {
        out = static_cast<double>(mantissa) / kPow10[fractionDigits];
        return true;
    }
    // Long literals: let the standard library round them.
    const auto res = std::from_chars(s.data() + begin, s.data() + i, out);
    if (res.ec != std::errc())
        return fail(begin, "number out of range");
    return true;
}

bool LineParser::parseBracketExpression(double& out)
{
    const std::size_t open = m_pos;
    if (++m_depth > kMaxExpressionDepth)
        return fail(open, "expression nested too deeply");
    ++m_pos; // '['
    if (!parseBinary(0, out))
        return false;
    if (peek() != ']')
        return fail(m_pos, peek() == '\0' ? "missing ']' to close expression" : "expected ']' or an operator");
    ++m_pos;
    --m_depth;
    return true;
}

// Operator levels, lowest first: 0 AND OR XOR; 1 EQ NE GT GE LT LE; 2 + -; 3 * / MOD; 4 **.
// Operators of equal level apply left to right (LinuxCNC's rule).
bool LineParser::matchOperator(int level, int& op)
{
    const std::string_view rest = std::string_view(m_line->chars).substr(m_pos);
    auto take = [&](std::string_view tok, int id) {
        if (rest.substr(0, tok.size()) == tok) {
            op = id;
            m_pos += tok.size();
            return true;
        }
        return false;
    };
    switch (level) {
    case 0: return take("AND", 1) || take("XOR", 3) || take("OR", 2);
    case 1:
        return take("EQ", 1) || take("NE", 2) || take("GT", 3) || take("GE", 4) || take("LT", 5) ||
               take("LE", 6);
    case 2: return take("+", 1) || take("-", 2);
    case 3:
        if (rest.substr(0, 2) == "**")
            return false;
        return take("*", 1) || take("/", 2) || take("MOD", 3);
    case 4: return take("**", 1);
    default: return false;
    }
}

bool LineParser::parseBinary(int level, double& out)
{
    if (level > 4)
        return parseOperand(out);
    if (!parseBinary(level + 1, out))
        return false;
    for (;;) {
        const std::size_t at = m_pos;
        int op = 0;
        if (!matchOperator(level, op))
            return true;
        double rhs = 0.0;
        if (!parseBinary(level + 1, rhs))
            return false;
        switch (level) {
        case 0:
            if (op == 1) out = (out != 0.0 && rhs != 0.0) ? 1.0 : 0.0;
            else if (op == 2) out = (out != 0.0 || rhs != 0.0) ? 1.0 : 0.0;
            else out = ((out != 0.0) != (rhs != 0.0)) ? 1.0 : 0.0;
            break;
        case 1: {
            // LinuxCNC compares with a small tolerance for EQ/NE.
            constexpr double kEqTol = 1e-6;
            bool r = false;
            switch (op) {
            case 1: r = std::abs(out - rhs) < kEqTol; break;
            case 2: r = std::abs(out - rhs) >= kEqTol; break;
            case 3: r = out > rhs; break;
            case 4: r = out >= rhs; break;
            case 5: r = out < rhs; break;
            default: r = out <= rhs; break;
            }
            out = r ? 1.0 : 0.0;
            break;
        }
        case 2: out = op == 1 ? out + rhs : out - rhs; break;
        case 3:
            if (op == 1) {
                out *= rhs;
            } else {
                if (rhs == 0.0)
                    return fail(at, op == 2 ? "division by zero" : "MOD by zero");
                out = op == 2 ? out / rhs : out - rhs * std::floor(out / rhs);
            }
            break;
        default: {
            const double r = std::pow(out, rhs);
            if (!std::isfinite(r))
                return fail(at, "power has no real result");
            out = r;
            break;
        }
        }
    }
}

bool LineParser::parseOperand(double& out) { return parseRealValue(out); }

bool LineParser::parseName(std::string& name)
{
    // `<` already consumed; names end at `>` (white space was removed by normalisation).
    const std::size_t close = m_line->chars.find('>', m_pos);
    if (close == std::string::npos)
        return fail(m_pos, "missing '>' after parameter name");
    name.assign(m_line->chars, m_pos, close - m_pos);
    if (name.empty())
        return fail(m_pos, "empty parameter name");
    m_pos = close + 1;
    return true;
}

bool LineParser::parseParameterTarget(int& number, std::string& name)
{
    if (peek() == '<') {
        ++m_pos;
        return parseName(name);
    }
    // #n, #[expr], ##n: the number is itself a value.
    const std::size_t at = m_pos;
    double v = 0.0;
    if (peek() == '#') {
        if (!parseParameterRef(v))
            return false;
    } else if (peek() == '[') {
        if (!parseBracketExpression(v))
            return false;
    } else if (isDigit(peek())) {
        if (!parseNumber(v))
            return false;
    } else {
        return fail(at, "expected a parameter number or <name> after '#'");
    }
    const double r = std::round(v);
    // Range first: casting a double outside int's range is undefined (found by fuzzing).
    if (!(std::abs(r) < 1e6) || std::abs(v - r) > 1e-6 || !m_params.validNumber(static_cast<int>(r)))
        return fail(at, "parameter number must be an integer from 1 to 5602");
    number = static_cast<int>(r);
    return true;
}

bool LineParser::parseParameterRef(double& out)
{
    const std::size_t at = m_pos;
    if (++m_depth > kMaxExpressionDepth)
        return fail(at, "parameter reference nested too deeply");
    ++m_pos; // '#'
    int number = 0;
    std::string name;
    if (!parseParameterTarget(number, name))
        return false;
    --m_depth;
    if (!name.empty()) {
        if (!m_params.named(name, out)) {
            if (!m_params.assignedOnLine(name))
                return fail(at, "named parameter #<" + name + "> is not defined");
            out = 0.0; // assigned earlier on this line, not yet in effect
        }
        return true;
    }
    out = m_params.numbered(number);
    return true;
}

bool LineParser::parseFunction(double& out)
{
    const std::size_t at = m_pos;
    std::size_t end = m_pos;
    while (end < m_line->chars.size() && isLetter(m_line->chars[end]))
        ++end;
    const std::string fn = m_line->chars.substr(m_pos, end - m_pos);
    static const char* const kNames[] = {"ABS", "ACOS", "ASIN", "ATAN", "COS",  "EXP",   "FIX",
                                         "FUP", "LN",   "ROUND", "SIN", "SQRT", "TAN", "EXISTS"};
    int which = -1;
    for (int i = 0; i < 14; ++i)
        if (fn == kNames[i])
            which = i;
    if (which < 0)
        return fail(at, "unknown function or misplaced word '" + fn + "'");
    m_pos = end;
    if (peek() != '[')
        return fail(m_pos, fn + " needs an argument in [ ]");
    if (which == 13) { // EXISTS[#<name>]
        ++m_pos;
        if (peek() != '#' || peek(1) != '<')
            return fail(m_pos, "EXISTS takes a named parameter");
        m_pos += 2;
        std::string name;
        if (!parseName(name))
            return false;
        if (peek() != ']')
            return fail(m_pos, "missing ']'");
        ++m_pos;
        out = m_params.exists(name) ? 1.0 : 0.0;
        return true;
    }
    double a = 0.0;
    if (!parseBracketExpression(a))
        return false;
    switch (which) {
    case 0: out = std::abs(a); return true;
    case 1:
        if (a < -1.0 || a > 1.0) return fail(at, "ACOS argument out of [-1, 1]");
        out = std::acos(a) / kDegToRad; return true;
    case 2:
        if (a < -1.0 || a > 1.0) return fail(at, "ASIN argument out of [-1, 1]");
        out = std::asin(a) / kDegToRad; return true;
    case 3: {
        if (peek() != '/')
            return fail(m_pos, "ATAN needs the form ATAN[y]/[x]");
        ++m_pos;
        if (peek() != '[')
            return fail(m_pos, "ATAN needs the form ATAN[y]/[x]");
        double b = 0.0;
        if (!parseBracketExpression(b))
            return false;
        out = std::atan2(a, b) / kDegToRad;
        return true;
    }
    case 4: out = std::cos(a * kDegToRad); return true;
    case 5: out = std::exp(a); if (!std::isfinite(out)) return fail(at, "EXP overflows"); return true;
    case 6: out = std::floor(a); return true;
    case 7: out = std::ceil(a); return true;
    case 8:
        if (a <= 0.0) return fail(at, "LN of a value not above zero");
        out = std::log(a); return true;
    case 9: out = std::round(a); return true;
    case 10: out = std::sin(a * kDegToRad); return true;
    case 11:
        if (a < 0.0) return fail(at, "SQRT of a negative value");
        out = std::sqrt(a); return true;
    default: out = std::tan(a * kDegToRad); return true;
    }
}

} // namespace sp::gcode
