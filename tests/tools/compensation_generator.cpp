// Random LinuxCNC programs that cut contours with cutter radius compensation, for the
// differential test against LinuxCNC's interpreter (tests/core/gcode/test_conformance.cpp):
// G41 and G42 (with a tool's D, or G41.1/G42.1 with a diameter), entry moves as lines or arcs,
// star-shaped contours of lines and arcs in both directions (outside and inside corners,
// tangent and crossing joins), plunges along Z while compensated, feed changes, comments, an
// incremental move, exits with G40, in the XY and XZ planes, in mm or inch. Some gouge: then
// both readers must refuse them at the same line with the same message.
#include "tests/tools/program_generator.h"
#include "tests/tools/program_writer.h"

#include <cmath>
#include <string>
#include <vector>

namespace sp::testgen {

namespace {

class CompensationGenerator : ProgramWriter {
public:
    explicit CompensationGenerator(unsigned seed) : ProgramWriter(seed) {}

    std::string program()
    {
        begin(5.0, 600.0);
        const bool xz = coin(0.2);
        if (xz)
            line("G18");
        m_first = xz ? "Z" : "X";
        m_second = xz ? "X" : "Y";
        m_centre[0] = xz ? "K" : "I";
        m_centre[1] = xz ? "I" : "J";
        const int contours = pick(1, 3);
        for (int c = 0; c < contours; ++c)
            contour();
        line("M2");
        return m_out;
    }

private:
    struct P {
        double a = 0.0, b = 0.0;
    };

    std::string at(const P& p) const { return " " + m_first + num(p.a) + " " + m_second + num(p.b); }

    // An arc from `s` to `e` (its centre off the chord's middle by `bulge` chords), as I J, or
    // as R where it is short.
    std::string arc(const P& s, const P& e, double bulge, bool ccw)
    {
        const double ma = 0.5 * (s.a + e.a), mb = 0.5 * (s.b + e.b);
        const double da = e.a - s.a, db = e.b - s.b;
        const P c{ma - bulge * db, mb + bulge * da};
        std::string w = std::string(ccw ? "G3" : "G2") + at(e);
        if (coin(0.25)) {
            const double r = std::hypot(c.a - s.a, c.b - s.b);
            // Short arc: the centre to the right of the chord for G2, left for G3.
            const bool shortArc = ccw == (bulge > 0.0);
            return w + " R" + num(shortArc ? r : -r);
        }
        return w + " " + m_centre[0] + num(c.a - s.a) + " " + m_centre[1] + num(c.b - s.b);
    }

    std::string compCode()
    {
        const bool left = coin(0.5);
        if (coin(0.3))
            return std::string(left ? "G41.1" : "G42.1") + " D" + num(real(0.5, 4.0));
        return std::string(left ? "G41" : "G42") + " D" + std::to_string(pick(1, 3));
    }

    void contour()
    {
        const P c{real(-15, 15), real(-15, 15)};
        const int n = pick(3, 8);
        std::vector<P> v;
        const double turn = coin(0.5) ? 1.0 : -1.0;
        const double a0 = real(0, 6.28);
        for (int k = 0; k < n; ++k) {
            const double ang = a0 + turn * 6.2831853 * (k + real(0.1, 0.9)) / n;
            const double r = real(8, 25);
            v.push_back({c.a + r * std::cos(ang), c.b + r * std::sin(ang)});
        }
        const double out = real(30, 45);
        const P entry{c.a + out * std::cos(a0), c.b + out * std::sin(a0)};
        line("G0" + at(entry));
        line("G0 " + std::string(m_first == "Z" ? "Y" : "Z") + num(2.0));
        if (coin(0.5)) {
            line(compCode());
            line("G1" + at(v[0]));
        } else if (coin(0.7)) {
            line(compCode() + " G1" + at(v[0]));
        } else {
            line(compCode() + " " + arc(entry, v[0], real(-0.6, 0.6), coin(0.5)));
        }
        if (coin(0.5))
            line("G1 " + std::string(m_first == "Z" ? "Y" : "Z") + num(-1.0));
        for (int k = 1; k <= n; ++k) {
            const P& s = v[static_cast<std::size_t>(k - 1)];
            const P& e = v[static_cast<std::size_t>(k % n)];
            switch (pick(0, 9)) {
            case 0: line("(side " + std::to_string(k) + ")"); line("G1" + at(e)); break;
            case 1: line("F" + num(real(300, 900))); line("G1" + at(e)); break;
            case 2: line("G91 G1 " + m_first + num(e.a - s.a) + " " + m_second + num(e.b - s.b)); line("G90"); break;
            case 3: case 4: line(arc(s, e, real(-0.8, 0.8), coin(0.5))); break;
            case 5: line(arc(s, e, turn * real(0.05, 0.4), turn > 0)); break; // bulging outward
            default: line("G1" + at(e)); break;
            }
        }
        line("G1" + at(v[1 % v.size()]));
        const P exit{c.a + out * std::cos(a0 + 3.0), c.b + out * std::sin(a0 + 3.0)};
        if (coin(0.4)) {
            line("G40 G1" + at(exit));
        } else if (coin(0.5)) {
            line("G40");
            line("G0" + at(exit));
        } else {
            // One axis word: the other is the programmed point's, not where the tool is.
            line("G40");
            line("G0 " + m_first + num(exit.a));
        }
        line("G0 " + std::string(m_first == "Z" ? "Y" : "Z") + num(5.0));
    }

    std::string m_first, m_second, m_centre[2];
};

} // namespace

std::string makeCompensationProgram(unsigned seed) { return CompensationGenerator(seed).program(); }

} // namespace sp::testgen
