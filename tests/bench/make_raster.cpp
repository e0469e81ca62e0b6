// Writes a generated smooth 3D raster of N G01 segments (default 1,000,000) to a file, for
// measuring the CLI on a large program: splinepost_make_raster /tmp/big.ngc 1000000
#include "tests/tools/program_generator.h"

#include <cstdlib>
#include <fstream>

int main(int argc, char** argv)
{
    if (argc < 2)
        return 64;
    const std::size_t n = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1000000;
    std::ofstream(argv[1], std::ios::binary) << sp::testgen::makeRasterProgram(n);
    return 0;
}
