// Runs a fuzz target over files and folders (the seeds and every crash found so far):
//   splinepost_fuzz_regressions gcode tests/fuzz/seeds/gcode tests/fuzz/regressions/gcode
// A crash, hang or abort fails the test that runs this.
#include "tests/fuzz/fuzz_targets.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

int main(int argc, char** argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s gcode|machine|path PATH...\n", argv[0]);
        return 64;
    }
    const auto target = sp::fuzz::targetByName(argv[1]);
    if (target == nullptr) {
        std::fprintf(stderr, "unknown target %s\n", argv[1]);
        return 64;
    }
    std::size_t files = 0;
    auto run = [&](const std::filesystem::path& p) {
        std::ifstream in(p, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        ++files;
    };
    for (int i = 2; i < argc; ++i) {
        const std::filesystem::path p(argv[i]);
        if (std::filesystem::is_directory(p)) {
            for (const auto& e : std::filesystem::recursive_directory_iterator(p))
                if (e.is_regular_file() && e.path().filename() != ".keep")
                    run(e.path());
        } else if (std::filesystem::exists(p)) {
            run(p);
        }
    }
    std::printf("%s: %zu inputs ran clean\n", argv[1], files);
    return 0;
}
