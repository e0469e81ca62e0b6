// Writes the bundled sample program to the path given (or stdout).
#include "tests/tools/program_generator.h"

#include <cstdio>
#include <fstream>

int main(int argc, char** argv)
{
    const std::string text = sp::testgen::makeVaseProgram();
    if (argc < 2) {
        std::fwrite(text.data(), 1, text.size(), stdout);
        return 0;
    }
    std::ofstream out(argv[1], std::ios::binary);
    out << text;
    return out ? 0 : 73;
}
