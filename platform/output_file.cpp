#include "platform/output_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "platform/config.h"

namespace stereovp {

namespace {
std::string failure(const std::string& flag, const std::string& path, const std::string& why) {
    return flag + " " + path + ": " + why;
}
}  // namespace

void check_output_path(const std::string& flag, const std::string& path) {
    namespace fs = std::filesystem;
    if (path.empty()) throw InputError(flag + ": empty file name");
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (fs::is_directory(status)) throw InputError(failure(flag, path, "is a directory"));
    if (fs::exists(status)) {
        // Appending opens without truncating what a failed check would lose.
        std::FILE* f = std::fopen(path.c_str(), "ab");
        if (!f) throw InputError(failure(flag, path, std::string("cannot open for writing: ") + std::strerror(errno)));
        std::fclose(f);
        return;
    }
    fs::path parent = fs::path(path).parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent, ec))
        throw InputError(failure(flag, path, "cannot open for writing: " + parent.string() + " is not a directory"));
    if (::access(parent.c_str(), W_OK | X_OK) != 0)
        throw InputError(failure(flag, path, "cannot open for writing: directory " + parent.string() + ": " +
                                                 std::strerror(errno)));
}

void write_output_file(const std::string& flag, const std::string& path, std::string_view bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw InputError(failure(flag, path, std::string("cannot open for writing: ") + std::strerror(errno)));
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0;
    const int write_errno = errno;
    // fclose reports what the last buffer's write found (a full disk).
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed)
        throw InputError(failure(flag, path, std::string("write error: ") + std::strerror(written ? errno : write_errno)));
}

}  // namespace stereovp
