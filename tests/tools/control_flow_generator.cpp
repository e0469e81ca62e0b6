// Random LinuxCNC programs with O-word control flow and canned cycles, for the differential test
// against LinuxCNC's interpreter (tests/core/gcode/test_conformance.cpp) and the reader's
// benchmark. Each construct is written so that rs274 accepts it wherever the tool is: arcs are
// incremental semicircles or full circles, loops count with parameters of their own.
#include "tests/tools/program_generator.h"
#include "tests/tools/program_writer.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace sp::testgen {

namespace {

class ControlFlowGenerator : ProgramWriter {
public:
    explicit ControlFlowGenerator(unsigned seed) : ProgramWriter(seed) {}

    std::string program()
    {
        m_inch = coin(0.3);
        m_scale = m_inch ? 0.04 : 1.0;
        line(m_inch ? "G20 G17 G90 G94" : "G21 G17 G90 G94");
        line("G0 X0 Y0 Z" + num(10.0));
        line("F" + num(m_inch ? 40.0 : 1000.0));
        line("S1000 M3"); // for the feed per revolution (G95) some moves use
        const int subs = pick(0, 3);
        for (int k = 0; k < subs; ++k)
            subroutine(k);
        m_subs = subs;
        const int statements = pick(6, 16);
        for (int i = 0; i < statements; ++i)
            statement(0, false);
        line("M2");
        return m_out;
    }

private:
    bool m_inch = false;
    int m_subs = 0;         ///< subroutines the main program may call
    int m_nextLabel = 100;  ///< numbered O-words of loops and branches
    int m_counters = 0;     ///< loop counters #<_cN> written so far
    std::vector<std::string> m_globals; ///< named globals assigned so far, in the main program

    std::string label() { return "o" + std::to_string(m_nextLabel++); }

    /// A coordinate in the working box: a number, or an expression of the parameters in scope.
    std::string coordinate(bool inSub, double lo, double hi)
    {
        const int kind = pick(0, inSub ? 3 : 2);
        const double v = real(lo, hi);
        if (kind == 0 || (kind == 1 && m_globals.empty()))
            return num(v);
        if (kind == 1) // a global: its value stays in [0, 20], so this stays in the box
            return "[" + num(v * 0.5) + " + #<" + m_globals[static_cast<std::size_t>(pick(0, static_cast<int>(m_globals.size()) - 1))] + "> * " + num(0.1) + "]";
        if (kind == 2)
            return "[" + num(v) + " * COS[" + std::to_string(pick(0, 90)) + "]]";
        return "[" + num(v * 0.5) + " + #" + std::to_string(pick(1, 2)) + " * " + num(0.2) + "]";
    }

    void move(bool inSub)
    {
        const char* code = coin(0.3) ? "G0" : "G1";
        if (coin(0.2)) { // incremental
            line(std::string("G91 ") + code + " X" + num(real(-5, 5)) + " Y" + num(real(-5, 5)) + " Z" + num(real(-1, 1)));
            line("G90");
        } else if (coin(0.1)) { // from where the tool is, through LinuxCNC's state parameters
            line(std::string(code) + " X[#<_x> + " + num(real(-3, 3)) + "] Y[#5421 * 0.5] Z[#<_z> + " +
                 num(real(-0.5, 0.5)) + "]");
        } else if (coin(0.05)) { // per revolution, then per minute again (each change clears F)
            line(std::string("G95 ") + code + " X" + num(real(-40, 40)) + " F" + num(real(0.05, 0.3)));
            line("G94 F" + num(m_inch ? 40.0 : 1000.0));
        } else if (coin(0.1)) { // polar, absolute
            line(std::string(code) + " @" + num(real(5, 30)) + " ^" + std::to_string(pick(-180, 180)));
        } else {
            line(std::string(code) + " X" + coordinate(inSub, -40, 40) + " Y" + coordinate(inSub, -40, 40) +
                 (coin(0.5) ? " Z" + coordinate(inSub, -2, 5) : ""));
        }
    }

    void arc()
    {
        // Planes and their letters: (first, second) axis words and centre words.
        static const char* kPlane[] = {"G17", "G18", "G19"};
        static const char kFirst[] = {'X', 'Z', 'Y'}, kSecond[] = {'Y', 'X', 'Z'};
        static const char kCentre1[] = {'I', 'K', 'J'}, kCentre2[] = {'J', 'I', 'K'};
        const int p = pick(0, 2);
        const double a = real(-4, 4), b = real(-4, 4);
        if (std::abs(a) + std::abs(b) < 0.5)
            return;
        const char* dir = coin(0.5) ? "G2" : "G3";
        std::string s = std::string(kPlane[p]) + " ";
        if (coin(0.6)) { // a semicircle from where the tool is: end and centre incremental
            s += std::string("G91 ") + dir + " " + kFirst[p] + num(2 * a) + " " + kSecond[p] + num(2 * b) + " " +
                 kCentre1[p] + num(a) + " " + kCentre2[p] + num(b);
        } else { // a full circle, helical sometimes, P turns sometimes
            s += std::string(dir) + " " + kCentre1[p] + num(a) + " " + kCentre2[p] + num(b);
            if (p == 0 && coin(0.4))
                s = "G17 G91 " + std::string(dir) + " Z" + num(real(-1, 0)) + " I" + num(a) + " J" + num(b);
            if (coin(0.3))
                s += " P" + std::to_string(pick(1, 3));
        }
        line(s);
        line("G90 G17");
    }

    void cycle()
    {
        // The plane (G17 mostly), its axis words, the depth word along its normal, and the
        // I J K letters of G87's offsets along the plane's axes and of its top.
        static const char* kPlane[] = {"G17", "G18", "G19"};
        static const char kFirst[] = {'X', 'Z', 'Y'}, kSecond[] = {'Y', 'X', 'Z'}, kDepth[] = {'Z', 'Y', 'X'};
        static const char kOff1[] = {'I', 'K', 'J'}, kOff2[] = {'J', 'I', 'K'}, kTop[] = {'K', 'J', 'I'};
        const int p = coin(0.6) ? 0 : pick(1, 2);
        const auto w = [&](char letter, double v) { return std::string(" ") + letter + num(v); };
        static const char* kCycles[] = {"G81", "G82", "G83", "G73", "G85", "G87"};
        const char* c = kCycles[pick(0, 5)];
        const bool incremental = coin(0.3);
        std::string extra;
        if (c[2] == '2')
            extra = " P" + std::to_string(pick(0, 2)) + ".5";
        if (c[2] == '3')
            extra = " Q" + num(real(0.3, 1.5));
        if (c[2] == '7') // back boring: beside the hole by I J, up to K (from the bottom in G91)
            extra = w(kOff1[p], real(-1, 1)) + w(kOff2[p], real(-1, 1)) +
                    w(kTop[p], incremental ? real(0.2, 0.5) : real(-3, -1));
        const std::string retract = coin(0.5) ? "G98" : "G99";
        const std::string repeats = coin(0.3) ? " L" + std::to_string(pick(2, 4)) : "";
        if (p != 0)
            line(kPlane[p]);
        if (incremental) { // R from the start level, the depth from R, steps in the plane
            line(retract + " G91 " + c + w(kFirst[p], real(-5, 5)) + w(kSecond[p], real(-5, 5)) + " R" +
                 num(real(-1, 1)) + w(kDepth[p], real(-4, -0.5)) + extra + repeats);
            line("G90");
        } else {
            const double r = real(0, 3);
            line(retract + " " + c + w(kFirst[p], real(-30, 30)) + w(kSecond[p], real(-30, 30)) + " R" + num(r) +
                 w(kDepth[p], r - real(0.5, 4)) + extra + repeats);
            for (int k = pick(0, 2); k > 0; --k) // more holes in the same cycle mode
                line(w(kFirst[p], real(-30, 30)).substr(1) + (coin(0.5) ? w(kSecond[p], real(-30, 30)) : ""));
        }
        line(p != 0 ? "G80 G17" : "G80");
    }

    /// Assigns a global; one assigned where it surely runs (`sure`) may be read later.
    void assignGlobal(bool sure)
    {
        const std::string name = "_g" + std::to_string(pick(0, 3));
        line("#<" + name + "> = " + num(real(0, 20) / m_scale));
        if (!sure)
            return;
        for (const auto& g : m_globals)
            if (g == name)
                return;
        m_globals.push_back(name);
    }

    /// A loop counter of its own: nested loops never share one.
    std::string counter() { return "#<_c" + std::to_string(m_counters++) + ">"; }

    void block(int depth, bool inSub, int statements)
    {
        for (int i = 0; i < statements; ++i)
            statement(depth, inSub);
    }

    void statement(int depth, bool inSub)
    {
        const int kind = depth >= 2 ? pick(0, 3) : pick(0, 10);
        switch (kind) {
        case 0: case 1: move(inSub); break;
        case 2: arc(); break;
        case 3: if (inSub) move(inSub); else assignGlobal(depth == 0); break;
        case 4: cycle(); break;
        case 5: { // while with an optional break or continue
            const std::string l = label(), c = counter();
            const int n = pick(1, 4);
            line(c + " = 0");
            line(l + " while [" + c + " LT " + std::to_string(n) + "]");
            line(c + " = [" + c + " + 1]");
            if (coin(0.3)) {
                const std::string b = label();
                line(b + " if [" + c + " EQ " + std::to_string(pick(1, n)) + "]");
                line(l + (coin(0.5) ? " break" : " continue"));
                line(b + " endif");
            }
            block(depth + 1, inSub, pick(1, 3));
            line(l + " endwhile");
            break;
        }
        case 6: { // repeat
            const std::string l = label();
            line(l + " repeat [" + std::to_string(pick(1, 3)) + "]");
            block(depth + 1, inSub, pick(1, 3));
            line(l + " endrepeat");
            break;
        }
        case 7: { // do-while: the body runs once before the test
            const std::string l = label(), c = counter();
            line(c + " = 0");
            line(l + " do");
            line(c + " = [" + c + " + 1]");
            block(depth + 1, inSub, pick(1, 2));
            line(l + " while [" + c + " LT " + std::to_string(pick(0, 3)) + "]");
            break;
        }
        case 8: { // if / elseif / else
            const std::string l = label();
            const std::string p = inSub ? "#1" : m_globals.empty() ? "[" + num(real(0, 10)) + "]" : "#<" + m_globals.front() + ">";
            line(l + " if [" + p + " GT " + num(real(-5, 10)) + "]");
            block(depth + 1, inSub, pick(1, 2));
            if (coin(0.5)) {
                line(l + " elseif [" + p + " LT " + num(real(-5, 10)) + "]");
                block(depth + 1, inSub, 1);
            }
            if (coin(0.5)) {
                line(l + " else");
                block(depth + 1, inSub, 1);
            }
            line(l + " endif");
            break;
        }
        default: // a call, with the value the subroutine returns used after it
            if (m_subs == 0 || inSub) {
                move(inSub);
                break;
            }
            const int k = pick(0, m_subs - 1);
            line("o<s" + std::to_string(k) + "> call [" + num(real(-10, 10)) + "] [" + num(real(-10, 10)) + "]");
            line("G1 X[#<_value> + " + num(real(-5, 5)) + "] Y" + num(real(-20, 20)));
            break;
        }
    }

    void subroutine(int k)
    {
        const std::string name = "o<s" + std::to_string(k) + ">";
        line(name + " sub");
        line("#<local> = [#1 + #2]"); // a local of this call; #1 and #2 are its arguments
        block(1, true, pick(1, 4));
        if (k > 0 && coin(0.7)) // calls the one before it: nesting, with its own arguments
            line("o<s" + std::to_string(pick(0, k - 1)) + "> call [#2] [#1]");
        if (coin(0.4)) { // an early return on some arguments
            const std::string l = label();
            line(l + " if [#1 GT 5]");
            line(name + " return [#<local> * 0.5]");
            line(l + " endif");
        }
        line(name + (coin(0.7) ? " endsub [#<local>]" : " endsub"));
    }
};

} // namespace

std::string makeControlFlowProgram(unsigned seed) { return ControlFlowGenerator(seed).program(); }

std::string makeLoopProgram(std::size_t passes)
{
    std::string out = "G21 G17 G90 G94\nG0 X0 Y0 Z5\nF1000\n"
                      "o<step> sub\nG1 X[#1] Y[#2 * 0.5]\nG1 X[#1 + 1] Y[#2]\no<step> endsub\n"
                      "#<_i> = 0\n"
                      "o1 while [#<_i> LT " + std::to_string(passes) + "]\n"
                      "#<_px> = [#<_i> MOD 100]\n"
                      "G1 X#<_px> Y0 Z-1\n"
                      "G1 X[#<_px> + 0.5] Y1\n"
                      "o<step> call [#<_px>] [2]\n"
                      "o<step> call [#<_px>] [3]\n"
                      "G91 G1 X0.1 Y0.1\nG90 G1 Y4\nG1 Z0\nG1 Z-1\n"
                      "#<_i> = [#<_i> + 1]\n"
                      "o1 endwhile\nM2\n";
    return out;
}

} // namespace sp::testgen
