#include "core/util/file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <system_error>

namespace sp::util {

namespace fs = std::filesystem;

namespace {
Error inputError(const std::string& path, const std::string& what)
{
    return makeError(ErrorCode::InputMissing, "cannot read " + path + ": " + what,
                     {Diagnostic{Diagnostic::Severity::Error, path, 0, 0, what}});
}
} // namespace

Expected<std::string> readFile(const std::string& path)
{
    std::error_code ec;
    if (!fs::exists(path, ec))
        return inputError(path, "no such file");
    if (fs::is_directory(path, ec))
        return inputError(path, "is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return inputError(path, std::string("cannot open for reading: ") + std::strerror(errno));
    std::string text;
    in.seekg(0, std::ios::end);
    const auto size = in.tellg();
    if (size > 0) {
        text.resize(static_cast<std::size_t>(size));
        in.seekg(0, std::ios::beg);
        in.read(text.data(), size);
    }
    if (in.bad())
        return inputError(path, "read failed");
    return text;
}

Expected<bool> writeFileAtomically(const std::string& path, const std::string& content,
                                   const std::string& protectedPath)
{
    std::error_code ec;
    if (!protectedPath.empty() && fs::exists(path, ec) && fs::equivalent(path, protectedPath, ec))
        return makeError(ErrorCode::OutputNotWritable,
                         path + ": error: refusing to overwrite the input file");
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::random_device rd;
    const fs::path tmp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd()));
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            return makeError(ErrorCode::OutputNotWritable,
                             path + ": error: cannot write: " + std::strerror(errno));
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        out.flush();
        if (!out) {
            out.close();
            fs::remove(tmp, ec);
            return makeError(ErrorCode::OutputNotWritable, path + ": error: write failed");
        }
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        return makeError(ErrorCode::OutputNotWritable,
                         path + ": error: cannot rename temporary file: " + ec.message());
    }
    return true;
}

} // namespace sp::util
