#pragma once
// What the random program generators share: a seeded random stream, the program text they
// write line by line, and numbers at four decimals in the program's unit (m_scale: 1 in mm,
// 0.04 in inch, so that one box of coordinates serves both).

#include <cstdio>
#include <random>
#include <string>

namespace sp::testgen {

class ProgramWriter {
protected:
    explicit ProgramWriter(unsigned seed) : m_rng(seed) {}

    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(m_rng); }
    bool coin(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(m_rng) < p; }
    double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(m_rng); }
    void line(const std::string& s) { m_out += s + "\n"; }
    std::string num(double v) const
    {
        char buf[48];
        std::snprintf(buf, sizeof buf, "%.4f", v * m_scale);
        return buf;
    }

    /// The opening of a program: inch (three in ten) or mm, G17 G90 G94, a rapid to X0 Y0 at
    /// height `z` and the feed `feed`, both in mm (scaled to inch there).
    void begin(double z, double feed)
    {
        m_scale = coin(0.3) ? 0.04 : 1.0;
        line(m_scale < 1.0 ? "G20 G17 G90 G94" : "G21 G17 G90 G94");
        line("G0 X0 Y0 Z" + num(z));
        line("F" + num(feed));
    }

    std::mt19937 m_rng;
    std::string m_out;
    double m_scale = 1.0;
};

} // namespace sp::testgen
