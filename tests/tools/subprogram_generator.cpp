// Random Fanuc-style subprogram programs as LinuxCNC 2.9 runs them, for the differential test
// against its interpreter (tests/core/gcode/test_conformance.cpp): `M98 P… L…` calls from the
// main program and from subprograms (nested, repeated, L0), `O…` subprograms after the main
// program's M30, each ending in M99, moving incrementally and by a parameter they count up.
#include "tests/tools/program_generator.h"
#include "tests/tools/program_writer.h"

#include <cstdio>
#include <random>
#include <string>

namespace sp::testgen {

namespace {

class SubprogramGenerator : ProgramWriter {
public:
    explicit SubprogramGenerator(unsigned seed) : ProgramWriter(seed) {}

    std::string program()
    {
        begin(5.0, 800.0);
        m_subs = pick(1, 4);
        line("#1 = 0");
        const int statements = pick(4, 12);
        for (int i = 0; i < statements; ++i)
            statement(-1);
        line("M30");
        for (int k = 0; k < m_subs; ++k) {
            line(std::string(coin(0.5) ? "O" : "O0") + std::to_string(100 + k) + (coin(0.3) ? " (subprogram)" : ""));
            const int body = pick(1, 4);
            for (int i = 0; i < body; ++i)
                statement(k);
            line("M99");
        }
        return m_out;
    }

private:
    int m_subs = 0;


    /// One statement of the main program (sub < 0) or of subprogram `sub`, which calls only
    /// subprograms after its own (no recursion).
    void statement(int sub)
    {
        const int first = sub + 1;
        switch (pick(0, 5)) {
        case 0: case 1:
            if (first < m_subs) {
                std::string call = "M98 P" + std::to_string(100 + pick(first, m_subs - 1));
                const int l = pick(-1, 3);
                if (l >= 0)
                    call += " L" + std::to_string(l);
                line(call);
                break;
            }
            [[fallthrough]];
        case 2: line("G91 G1 X" + num(real(-3, 3)) + " Y" + num(real(-3, 3)) + "\nG90"); break;
        case 3: line("#1 = [#1 + 1]\nG1 X[#1 * " + num(0.5) + "] Z" + num(real(-1, 1))); break;
        case 4: line("G91 G2 X" + num(2.0) + " Y0 I" + num(1.0) + " J0\nG90"); break;
        default: line(std::string(coin(0.5) ? "G0" : "G1") + " X" + num(real(-20, 20)) + " Y" + num(real(-20, 20))); break;
        }
    }
};

} // namespace

std::string makeSubprogramProgram(unsigned seed) { return SubprogramGenerator(seed).program(); }

} // namespace sp::testgen
