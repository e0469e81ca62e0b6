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

namespace {
Expected<fs::path> temporaryBeside(const std::string& path, const std::string& protectedPath)
{
    std::error_code ec;
    if (!protectedPath.empty() && fs::exists(path, ec) && fs::equivalent(path, protectedPath, ec))
        return makeError(ErrorCode::OutputNotWritable,
                         path + ": error: refusing to overwrite the input file");
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::random_device rd;
    return dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd()));
}
} // namespace

AtomicFileWriter::~AtomicFileWriter()
{
    if (m_file != nullptr) {
        std::fclose(m_file);
        std::error_code ec;
        fs::remove(m_tmp, ec);
    }
}

Expected<bool> AtomicFileWriter::open(const std::string& path, const std::string& protectedPath)
{
    auto tmp = temporaryBeside(path, protectedPath);
    if (!tmp)
        return tmp.takeError();
    m_path = path;
    m_tmp = tmp->string();
    m_file = std::fopen(m_tmp.c_str(), "wb");
    if (m_file == nullptr)
        return makeError(ErrorCode::OutputNotWritable, path + ": error: cannot write: " + std::strerror(errno));
    return true;
}

bool AtomicFileWriter::write(std::string_view data)
{
    if (m_file == nullptr || m_failed)
        return false;
    if (std::fwrite(data.data(), 1, data.size(), m_file) != data.size())
        m_failed = true;
    m_bytes += data.size();
    return !m_failed;
}

Expected<bool> AtomicFileWriter::commit()
{
    if (m_file == nullptr)
        return makeError(ErrorCode::OutputNotWritable, m_path + ": error: not open");
    const bool flushed = std::fflush(m_file) == 0;
    const bool closed = std::fclose(m_file) == 0;
    m_file = nullptr;
    std::error_code ec;
    if (m_failed || !flushed || !closed) {
        fs::remove(m_tmp, ec);
        return makeError(ErrorCode::OutputNotWritable, m_path + ": error: write failed");
    }
    fs::rename(m_tmp, m_path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(m_tmp, ignored);
        return makeError(ErrorCode::OutputNotWritable,
                         m_path + ": error: cannot rename temporary file: " + ec.message());
    }
    return true;
}

Expected<bool> writeFileAtomically(const std::string& path, const std::string& content,
                                   const std::string& protectedPath)
{
    AtomicFileWriter out;
    if (auto opened = out.open(path, protectedPath); !opened)
        return opened.takeError();
    out.write(content);
    return out.commit();
}

} // namespace sp::util
