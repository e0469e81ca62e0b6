#include "core/gcode/siemens_poly.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace sp::gcode {

namespace {

// From `at`, past an N number.
std::size_t afterBlockNumber(const std::string& c, std::size_t at)
{
    if (at < c.size() && c[at] == 'N') {
        std::size_t k = at + 1;
        while (k < c.size() && c[k] >= '0' && c[k] <= '9')
            ++k;
        if (k > at + 1)
            return k;
    }
    return at;
}

// A plain number at `at` (sign, digits, point): its value, and `at` moved past it.
bool number(const std::string& c, std::size_t& at, double& out)
{
    const std::size_t from = at;
    if (at < c.size() && (c[at] == '+' || c[at] == '-'))
        ++at;
    bool digits = false;
    while (at < c.size() && ((c[at] >= '0' && c[at] <= '9') || c[at] == '.')) {
        digits = digits || c[at] != '.';
        ++at;
    }
    if (!digits)
        return false;
    out = std::strtod(c.substr(from, at - from).c_str(), nullptr);
    return true;
}

int axisIndex(char a) { return a == 'X' ? 0 : a == 'Y' ? 1 : a == 'Z' ? 2 : -1; }

} // namespace

bool isPolyBlock(const NormalizedLine& line, std::size_t start)
{
    const std::size_t at = afterBlockNumber(line.chars, start);
    return line.chars.compare(at, 4, "POLY") == 0;
}

bool parsePolyBlock(std::string_view line, PolyWords& out, std::string& problem, std::uint32_t& column,
                    bool& comment)
{
    // The line without spaces, in capitals, to its `;` comment; each character's column.
    std::string c;
    std::vector<std::uint32_t> cols;
    comment = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char ch = line[i];
        if (ch == ';') {
            comment = true;
            break;
        }
        if (ch == ' ' || ch == '\t' || ch == '\r')
            continue;
        c.push_back(ch >= 'a' && ch <= 'z' ? static_cast<char>(ch - 'a' + 'A') : ch);
        cols.push_back(static_cast<std::uint32_t>(i + 1));
    }
    std::size_t at = c.compare(0, 1, "/") == 0 ? 1 : 0;
    at = afterBlockNumber(c, at) + 4;
    auto columnAt = [&](std::size_t i) { return cols.empty() ? 1u : cols[std::min(i, cols.size() - 1)]; };
    auto fail = [&](std::size_t where, const char* what) {
        problem = what;
        column = columnAt(where);
        return false;
    };
    out = PolyWords{};
    while (at < c.size()) {
        const std::size_t word = at;
        if (c.compare(at, 3, "PO[") == 0) {
            const int a = at + 3 < c.size() ? axisIndex(c[at + 3]) : -1;
            if (a < 0 || c.compare(at + 4, 3, "]=(") != 0)
                return fail(word, "POLY: PO[X], PO[Y] or PO[Z] =( end, a2[, a3] ) expected");
            at += 7;
            // Numbers separated by commas, none after the last: `(1+2, 3)` is an expression,
            // not the three numbers 1, +2 and 3.
            double v[3] = {0.0, 0.0, 0.0};
            int n = 0;
            bool comma = false;
            while (n < 3 && number(c, at, v[n])) {
                ++n;
                comma = at < c.size() && c[at] == ',';
                if (!comma)
                    break;
                ++at;
            }
            if (n < 2 || comma || at >= c.size() || c[at] != ')')
                return fail(word, "POLY: PO[…] needs ( end, a2[, a3] ) in plain numbers");
            ++at;
            out.axis[a] = true;
            out.end[a] = v[0];
            out.a2[a] = v[1];
            out.a3[a] = v[2];
        } else if (c.compare(at, 3, "PL=") == 0) {
            at += 3;
            if (!number(c, at, out.pl) || !(out.pl > 0.0))
                return fail(word, "POLY: PL= needs a positive number");
        } else if (axisIndex(c[at]) >= 0 || c[at] == 'F') {
            const char letter = c[at++];
            if (at < c.size() && c[at] == '=')
                ++at;
            double v = 0.0;
            if (!number(c, at, v))
                return fail(word, "POLY: a plain number expected");
            if (letter == 'F') {
                out.hasFeed = true;
                out.feed = v;
                out.feedColumn = columnAt(word);
            } else {
                const int a = axisIndex(letter);
                out.axis[a] = true;
                out.end[a] = v;
            }
        } else {
            return fail(word, "POLY: only PO[X|Y|Z]=(…), X Y Z, F and PL= are read in a POLY block");
        }
    }
    return true;
}

} // namespace sp::gcode
