// Writes a copy of a G-code program for running on a real controller in a test:
//   splinepost_prepare_program IN OUT [--feed F] [--lines N] [--no-operator] [--start-at-zero]
// --feed F sets every F word to F; --lines N keeps the first N lines and ends the program
// with M2; --no-operator drops what waits for the operator or a tool table (M0, M1, M6, T
// words); --start-at-zero states where a controller started fresh has the tool, X0 Y0 Z0, in
// a first block (after a leading %), so that a program that moves before it sets every axis
// is a program from a known place. Comments are kept as they are.
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

bool isCode(const std::string& s, std::size_t i, char letter)
{
    return std::toupper(static_cast<unsigned char>(s[i])) == letter &&
           (i == 0 || !std::isalpha(static_cast<unsigned char>(s[i - 1])));
}

// The end of the number starting at i (digits, one point, a sign).
std::size_t numberEnd(const std::string& s, std::size_t i)
{
    while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.' || s[i] == '-' || s[i] == '+'))
        ++i;
    return i;
}

std::string prepare(const std::string& line, const char* feed, bool noOperator)
{
    std::string out;
    for (std::size_t i = 0; i < line.size();) {
        if (line[i] == '(') {
            const std::size_t e = line.find(')', i);
            const std::size_t end = e == std::string::npos ? line.size() : e + 1;
            out += line.substr(i, end - i);
            i = end;
            continue;
        }
        if (line[i] == ';') {
            out += line.substr(i);
            break;
        }
        if (feed != nullptr && isCode(line, i, 'F') && i + 1 < line.size() &&
            (std::isdigit(static_cast<unsigned char>(line[i + 1])) || line[i + 1] == '.')) {
            out += "F";
            out += feed;
            i = numberEnd(line, i + 1);
            continue;
        }
        if (noOperator && isCode(line, i, 'T') && i + 1 < line.size() && std::isdigit(static_cast<unsigned char>(line[i + 1]))) {
            i = numberEnd(line, i + 1);
            continue;
        }
        if (noOperator && isCode(line, i, 'M')) {
            const std::size_t e = numberEnd(line, i + 1);
            const int m = std::atoi(line.substr(i + 1, e - i - 1).c_str());
            if (e > i + 1 && line.substr(i + 1, e - i - 1).find('.') == std::string::npos && (m == 0 || m == 1 || m == 6)) {
                i = e;
                continue;
            }
        }
        out += line[i++];
    }
    return out;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s IN OUT [--feed F] [--lines N] [--no-operator] [--start-at-zero]\n", argv[0]);
        return 64;
    }
    const char* feed = nullptr;
    long keep = -1;
    bool noOperator = false, startAtZero = false;
    for (int i = 3; i < argc; ++i) {
        if (std::strcmp(argv[i], "--feed") == 0 && i + 1 < argc)
            feed = argv[++i];
        else if (std::strcmp(argv[i], "--lines") == 0 && i + 1 < argc)
            keep = std::strtol(argv[++i], nullptr, 10);
        else if (std::strcmp(argv[i], "--no-operator") == 0)
            noOperator = true;
        else if (std::strcmp(argv[i], "--start-at-zero") == 0)
            startAtZero = true;
        else
            return 64;
    }
    std::ifstream in(argv[1], std::ios::binary);
    if (!in)
        return 66;
    std::ostringstream out;
    std::string line;
    long n = 0;
    bool cut = false;
    while (std::getline(in, line)) {
        if (keep >= 0 && n == keep) {
            cut = true;
            break;
        }
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        const std::string p = prepare(line, feed, noOperator);
        if (startAtZero && n == 0 && p.find('%') != 0)
            out << "G0 X0 Y0 Z0 (where the controller starts)\n";
        // A cut program must not end on the closing % of a block it does not have.
        if (!(keep >= 0 && n > 0 && p.find('%') == 0))
            out << p << '\n';
        if (startAtZero && n == 0 && p.find('%') == 0)
            out << "G0 X0 Y0 Z0 (where the controller starts)\n";
        ++n;
    }
    if (cut)
        out << "M2\n";
    std::ofstream o(argv[2], std::ios::binary);
    o << out.str();
    return o ? 0 : 73;
}
