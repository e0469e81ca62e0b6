// Random LinuxCNC programs that move through coordinate systems, for the differential test
// against LinuxCNC's interpreter (tests/core/gcode/test_conformance.cpp): G10 L2 and L20 on
// every system, G54–G59.3, G52, G92 and G92.1–G92.3, G53 moves, G28/G30 with and without axis
// words and G28.1/G30.1, between lines and incremental arcs in mm or inch.
#include "tests/tools/program_generator.h"
#include "tests/tools/program_writer.h"

#include <cstdio>
#include <random>
#include <string>

namespace sp::testgen {

namespace {

class OffsetGenerator : ProgramWriter {
public:
    explicit OffsetGenerator(unsigned seed) : ProgramWriter(seed) {}

    std::string program()
    {
        begin(10.0, 1000.0);
        const int statements = pick(10, 30);
        for (int i = 0; i < statements; ++i)
            statement();
        line("M2");
        return m_out;
    }

private:

    /// Some of X Y Z (at least one) with values in [lo, hi].
    std::string axes(double lo, double hi)
    {
        std::string s;
        while (s.empty())
            for (const char* a : {" X", " Y", " Z"})
                if (coin(0.5))
                    s += a + num(real(lo, hi));
        return s;
    }

    void statement()
    {
        static const char* kSystems[] = {"G54", "G55", "G56", "G57", "G58", "G59", "G59.1", "G59.2", "G59.3"};
        switch (pick(0, 12)) {
        case 0: line("G10 L2 P" + std::to_string(pick(0, 9)) + axes(-50, 50)); break;
        case 1: line("G10 L20 P" + std::to_string(pick(0, 9)) + axes(-20, 20)); break;
        case 2: line(kSystems[pick(0, 8)]); break;
        case 3: line("G52" + axes(-10, 10)); break;
        case 4: line("G92" + axes(-10, 10)); break;
        case 5: line(coin(0.5) ? "G92.1" : coin(0.5) ? "G92.2" : "G92.3"); break;
        case 6: line(std::string("G53 ") + (coin(0.5) ? "G0" : "G1") + axes(-30, 30)); break;
        case 7: line(std::string(coin(0.5) ? "G28" : "G30") + (coin(0.5) ? axes(-20, 20) : "")); break;
        case 8: line(coin(0.5) ? "G28.1" : "G30.1"); break;
        case 9: { // an incremental semicircle or full circle, then back to absolute
            const double r = real(1, 5);
            if (coin(0.5))
                line(std::string("G91 ") + (coin(0.5) ? "G2" : "G3") + " X" + num(2 * r) + " Y0 I" + num(r) + " J0");
            else
                line(std::string("G91 ") + (coin(0.5) ? "G2" : "G3") + " X0 Y0 I" + num(r) + " J0");
            line("G90");
            break;
        }
        case 10: line("G91 G1" + axes(-5, 5) + "\nG90"); break;
        default: line(std::string(coin(0.3) ? "G0" : "G1") + axes(-40, 40)); break;
        }
    }
};

} // namespace

std::string makeOffsetProgram(unsigned seed) { return OffsetGenerator(seed).program(); }

} // namespace sp::testgen
