#include "platform/config_cache.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "platform/sha256.h"

namespace stereovp {

std::string config_cache_key(const std::string& path, const std::string& bytes,
                             const std::vector<std::string>& overrides, const std::string& catalog_hash) {
    Sha256 h;
    // Lengths first, so no two different inputs give the same byte stream.
    auto field = [&h](const std::string& s) {
        h.update(std::to_string(s.size()) + ":");
        h.update(s);
    };
    field("stereovp resolved config v1");
    field(catalog_hash);
    field(path);
    field(bytes);
    for (const auto& o : overrides) field(o);
    return h.hex_digest();
}

std::string config_cache_dir() {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    if (xdg && *xdg == '/') return std::string(xdg) + "/stereovp";
    const char* home = std::getenv("HOME");
    if (home && *home) return std::string(home) + "/.cache/stereovp";
    return "";
}

std::optional<std::string> cache_lookup(const std::string& key) {
    const std::string dir = config_cache_dir();
    if (dir.empty()) return std::nullopt;
    std::ifstream in(dir + "/" + key + ".json", std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    if (!in.good() && !in.eof()) return std::nullopt;
    return text.str();
}

namespace {
// mkdir -p, owner-only (the cache may name private paths).
bool make_dirs(const std::string& dir) {
    for (std::size_t slash = dir.find('/', 1);; slash = dir.find('/', slash + 1)) {
        const std::string part = dir.substr(0, slash);
        if (mkdir(part.c_str(), 0700) != 0 && errno != EEXIST) return false;
        if (slash == std::string::npos) return true;
    }
}
}  // namespace

void cache_store(const std::string& key, const std::string& text) {
    const std::string dir = config_cache_dir();
    if (dir.empty() || !make_dirs(dir)) return;
    const std::string final_path = dir + "/" + key + ".json";
    const std::string temp = final_path + ".tmp." + std::to_string(getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << text;
        out.close();
        if (!out) {
            std::remove(temp.c_str());
            return;
        }
    }
    if (std::rename(temp.c_str(), final_path.c_str()) != 0) std::remove(temp.c_str());
}

}  // namespace stereovp
