#pragma once
// What a print extrudes, read from its text alone: for the tests of the printer dialects and
// the prints of the corpus.

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace sp::test {

struct ExtrudedPoint {
    double x, y, z, filament; ///< where a move ends, and the filament extruded up to there
};

// What a print extrudes, layer by layer: the filament each Z receives, from the E words in
// M82/M83 (and G90/G91, as Marlin takes them), G92 E resets kept; each extruding move's
// filament per mm (arcs by their centre) in `ratios`; and where each move ends with the
// filament extruded up to there in `along`.
inline std::map<long, double> extrusionByLayer(const std::string& text, std::vector<double>* ratios = nullptr,
                                               std::vector<ExtrudedPoint>* along = nullptr)
{
    std::map<long, double> out;
    bool relative = false;
    double e = 0.0, x = 0.0, y = 0.0, z = 0.0, total = 0.0;
    for (std::size_t at = 0; at < text.size();) {
        std::size_t eol = text.find('\n', at);
        eol = eol == std::string::npos ? text.size() : eol;
        std::string l = text.substr(at, eol - at);
        at = eol + 1;
        l = l.substr(0, l.find(';'));
        for (std::size_t open = l.find('('); open != std::string::npos; open = l.find('(')) {
            const std::size_t close = l.find(')', open);
            l.erase(open, close == std::string::npos ? std::string::npos : close - open + 1);
        }
        std::map<char, double> w;
        for (std::size_t i = 0; i < l.size(); ++i)
            if (std::isalpha(static_cast<unsigned char>(l[i])))
                w[static_cast<char>(std::toupper(static_cast<unsigned char>(l[i])))] = std::atof(l.c_str() + i + 1);
        const int g = w.count('G') ? static_cast<int>(std::lround(w['G'] * 10)) : -1;
        if (w.count('M') && (w['M'] == 82 || w['M'] == 83))
            relative = w['M'] == 83;
        if (g == 900 || g == 910)
            relative = g == 910;
        if (g == 920) {
            if (w.count('E'))
                e = w['E'];
            continue;
        }
        const double nx = w.count('X') ? w['X'] : x, ny = w.count('Y') ? w['Y'] : y;
        if (w.count('Z'))
            z = w['Z'];
        if (w.count('E')) {
            const double d = relative ? w['E'] : w['E'] - e;
            e = relative ? e + d : w['E'];
            out[std::lround(z * 1000.0)] += d;
            total += d;
            double len = std::hypot(nx - x, ny - y);
            if ((g == 20 || g == 30) && w.count('I')) {
                const double cx = x + w['I'], cy = y + w['J'];
                const double r = std::hypot(x - cx, y - cy);
                double sweep = std::atan2(ny - cy, nx - cx) - std::atan2(y - cy, x - cx);
                if (g == 20 && sweep > 0)
                    sweep -= 2 * M_PI;
                if (g == 30 && sweep < 0)
                    sweep += 2 * M_PI;
                len = r * std::abs(sweep);
            }
            if (ratios && d > 0 && len > 1e-3)
                ratios->push_back(d / len);
        }
        if (along != nullptr && (w.count('X') || w.count('Y') || w.count('Z')))
            along->push_back({nx, ny, z, total});
        x = nx, y = ny;
    }
    return out;
}

// The points of `exported` (in order) at which the filament extruded so far differs from the
// program's at the same point, taken in order along the program's.
inline std::size_t filamentMismatches(const std::string& program, const std::string& exported)
{
    std::vector<ExtrudedPoint> a, b;
    extrusionByLayer(program, nullptr, &a);
    extrusionByLayer(exported, nullptr, &b);
    std::size_t k = 0, bad = 0;
    for (const ExtrudedPoint& p : b) {
        std::size_t j = k;
        while (j < a.size() && (std::abs(a[j].x - p.x) > 1e-6 || std::abs(a[j].y - p.y) > 1e-6 ||
                                std::abs(a[j].z - p.z) > 1e-6 || std::abs(a[j].filament - p.filament) > 1e-6))
            ++j;
        if (j == a.size()) {
            ++bad;
            continue;
        }
        k = j + 1;
    }
    return bad;
}

} // namespace sp::test
