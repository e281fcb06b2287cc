#include "models/common/input_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include <sys/stat.h>

namespace stereovp {

std::vector<uint8_t> read_input_file(const std::string& path, uint64_t max_bytes) {
    // stat before open: opening a FIFO would block until a writer comes.
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw InputFileError(std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw InputFileError("is a directory");
    if (!S_ISREG(st.st_mode)) throw InputFileError("is not a regular file");
    if (static_cast<uint64_t>(st.st_size) > max_bytes)
        throw InputFileError("is " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(max_bytes) +
                             " this input may have");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw InputFileError(std::string("cannot open: ") + std::strerror(errno));
    std::vector<uint8_t> bytes(static_cast<std::size_t>(st.st_size));
    if (!bytes.empty() && std::fread(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
        throw InputFileError(std::string("read error: ") + std::strerror(errno));
    return bytes;
}

}  // namespace stereovp
