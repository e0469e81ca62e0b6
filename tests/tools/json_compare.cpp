// Compares two JSON files structurally, numbers within a relative tolerance (default 1e-9):
//   splinepost_json_compare EXPECTED GOT [REL_TOL [IGNORED_KEY ...]]
// Exit 0 when equal, 1 with the first difference on stderr, 2 on unreadable input. Golden files
// that hold results of transcendental functions (arcs) may differ in the last bits between
// processors whose libm takes other code paths.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>
#include <algorithm>

using nlohmann::json;

namespace {
double g_tol = 1e-9;
std::vector<std::string> g_ignored; // object keys not compared (implementation detail)

bool same(const json& a, const json& b, const std::string& where)
{
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>(), y = b.get<double>();
        if (std::abs(x - y) <= g_tol * std::max(1.0, std::max(std::abs(x), std::abs(y))))
            return true;
        std::fprintf(stderr, "%s: %.17g != %.17g\n", where.c_str(), x, y);
        return false;
    }
    if (a.type() != b.type()) {
        std::fprintf(stderr, "%s: type differs\n", where.c_str());
        return false;
    }
    if (a.is_array()) {
        if (a.size() != b.size()) {
            std::fprintf(stderr, "%s: %zu != %zu elements\n", where.c_str(), a.size(), b.size());
            return false;
        }
        for (std::size_t i = 0; i < a.size(); ++i)
            if (!same(a[i], b[i], where + "[" + std::to_string(i) + "]"))
                return false;
        return true;
    }
    if (a.is_object()) {
        if (a.size() != b.size()) {
            std::fprintf(stderr, "%s: keys differ\n", where.c_str());
            return false;
        }
        for (auto it = a.begin(); it != a.end(); ++it) {
            if (std::find(g_ignored.begin(), g_ignored.end(), it.key()) != g_ignored.end())
                continue;
            if (!b.contains(it.key())) {
                std::fprintf(stderr, "%s: missing key %s\n", where.c_str(), it.key().c_str());
                return false;
            }
            if (!same(it.value(), b[it.key()], where + "." + it.key()))
                return false;
        }
        return true;
    }
    if (a != b) {
        std::fprintf(stderr, "%s: %s != %s\n", where.c_str(), a.dump().c_str(), b.dump().c_str());
        return false;
    }
    return true;
}
} // namespace

int main(int argc, char** argv)
{
    if (argc < 3)
        return 2;
    if (argc > 3)
        g_tol = std::atof(argv[3]);
    for (int i = 4; i < argc; ++i)
        g_ignored.push_back(argv[i]);
    std::ifstream fa(argv[1]), fb(argv[2]);
    if (!fa || !fb)
        return 2;
    try {
        const json a = json::parse(fa), b = json::parse(fb);
        return same(a, b, "$") ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
}
