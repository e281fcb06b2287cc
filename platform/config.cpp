#include "platform/config.h"

#include <cstdlib>
#include <sys/stat.h>

#include "models/common/input_file.h"
#include "platform/config_cache.h"
#include "platform/install_layout.h"
#include "platform/process.h"
#include "stereovp/catalog_hash.h"

namespace stereovp {

namespace {

// The validator bounds a config at 16 MiB (gen/yamlnode.py); a resolved JSON one
// is read here under the same bound. A file this cannot read goes to the
// validator, which names the reason at FILE:1:1.
constexpr uint64_t kMaxConfigFile = uint64_t{16} << 20;

bool read_file(const std::string& path, std::string& bytes) {
    try {
        const std::vector<uint8_t> data = read_input_file(path, kMaxConfigFile);
        bytes.assign(data.begin(), data.end());
        return true;
    } catch (const InputFileError&) {
        return false;
    }
}

// A resolved config (the validator's JSON) rather than a YAML source.
bool is_resolved(const nlohmann::json& j) { return j.is_object() && (j.contains("_catalog_hash") || j.contains("_loc")); }

nlohmann::json parse_resolved(const std::string& bytes) {
    const auto first = bytes.find_first_not_of(" \t\r\n");
    if (first == std::string::npos || bytes[first] != '{') return nlohmann::json();
    nlohmann::json j = nlohmann::json::parse(bytes, nullptr, false);
    return !j.is_discarded() && is_resolved(j) ? j : nlohmann::json();
}

void check_catalog_hash(const nlohmann::json& config, const std::string& path) {
    const std::string got = config.value("_catalog_hash", std::string("(none)"));
    if (got == kCatalogHash) return;
    throw InputError(path + ": error: this resolved config was validated against block catalog " + got +
                     ", but this stereovp was built from catalog " + kCatalogHash +
                     ": rebuild stereovp (cmake --build build) after changing gen/, or resolve the config again "
                     "with this build's validator");
}

// python3 -m gen.config, in the user's directory so its messages name the file as typed.
std::string run_validator(const std::string& path, const std::vector<std::string>& overrides) {
    std::vector<std::string> args = {"-m", "gen.config", path};
    for (const auto& o : overrides) {
        args.push_back("--set");
        args.push_back(o);
    }
    ProcessResult r;
    try {
        r = run_process(STEREOVP_PYTHON, args, {"PYTHONPATH=" + python_package_dir()});
    } catch (const SetupError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw SetupError(std::string("cannot start the config validator: ") + e.what());
    }
    std::string errors = r.err;
    while (!errors.empty() && errors.back() == '\n') errors.pop_back();
    if (!r.signalled && r.exit_status == 2) throw InputError(errors.empty() ? path + ": invalid config" : errors);
    if (r.signalled || r.exit_status != 0)
        throw std::runtime_error("config validator failed (" +
                                 (r.signalled ? "signal " + std::to_string(r.signal)
                                              : "status " + std::to_string(r.exit_status)) +
                                 "): " + errors);
    return r.out;
}

nlohmann::json parse_validator_output(const std::string& text) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(std::string("config validator printed malformed JSON: ") + e.what());
    }
}

}  // namespace

std::string python_package_dir() {
    const char* home = std::getenv("STEREOVP_HOME");
    const std::string dir = home ? std::string(home) : install_path("share/stereovp/python");
    struct stat st;
    if (stat((dir + "/gen/config/__init__.py").c_str(), &st) != 0)
        throw SetupError("the config validator is missing: no " + dir + "/gen/config " +
                         (home ? "(STEREOVP_HOME should name a directory holding the gen package)"
                               : "(reinstall stereovp, or set STEREOVP_HOME to a stereovp source tree)"));
    return dir;
}

nlohmann::json load_config(const std::string& path, const std::vector<std::string>& overrides) {
    std::string bytes;
    const bool readable = read_file(path, bytes);
    if (readable) {
        nlohmann::json resolved = parse_resolved(bytes);
        if (!resolved.is_null()) {
            if (!overrides.empty())
                throw InputError("--set " + overrides.front() + ": " + path +
                                 " is a resolved config (JSON); put overrides on the YAML it came from");
            check_catalog_hash(resolved, path);
            return resolved;
        }
    }
    // STEREOVP_HOME points at a live gen/ tree: always validate against it.
    const char* home = std::getenv("STEREOVP_HOME");
    const bool cacheable = readable && !home;
    const std::string key = cacheable ? config_cache_key(path, bytes, overrides, kCatalogHash) : "";
    if (cacheable) {
        if (auto hit = cache_lookup(key)) {
            nlohmann::json j = nlohmann::json::parse(*hit, nullptr, false);
            if (!j.is_discarded() && j.value("_catalog_hash", std::string()) == kCatalogHash) return j;
        }
    }
    const std::string text = run_validator(path, overrides);
    nlohmann::json config = parse_validator_output(text);
    check_catalog_hash(config, path);
    if (cacheable) cache_store(key, text);
    return config;
}

}  // namespace stereovp
