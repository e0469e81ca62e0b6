// Writes the man page from its template: the option list (@OPTIONS@) comes from the option
// table the command line is built from, so the two list the same options.
#include "core/pipeline/option_table.h"

#include <fstream>
#include <iostream>
#include <sstream>

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: splinepost_make_manpage TEMPLATE OUTPUT\n";
        return 64;
    }
    std::ifstream in(argv[1]);
    std::stringstream text;
    text << in.rdbuf();
    std::string page = text.str();
    const std::string mark = "@OPTIONS@";
    const std::size_t at = page.find(mark);
    if (!in || at == std::string::npos) {
        std::cerr << argv[1] << ": error: no " << mark << " in the template\n";
        return 65;
    }
    page.replace(at, mark.size(), sp::pipeline::manPageOptions());
    std::ofstream out(argv[2], std::ios::binary);
    out << page;
    return out ? 0 : 73;
}
