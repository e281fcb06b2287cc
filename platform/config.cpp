#include "platform/config.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>

namespace stereovp {

namespace {

std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string slurp(FILE* f) {
    std::string s;
    std::array<char, 65536> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), f)) > 0) s.append(buf.data(), n);
    return s;
}

// Runs `command` through the shell; returns its exit status, stdout and stderr.
int run_capture(const std::string& command, std::string& out, std::string& errors) {
    char err_path[] = "/tmp/stereovp-config-XXXXXX";
    const int fd = mkstemp(err_path);
    if (fd < 0) throw std::runtime_error("cannot create a temporary file for the config validator");
    close(fd);
    FILE* p = popen((command + " 2>" + err_path).c_str(), "r");
    if (!p) throw std::runtime_error("cannot run the config validator");
    out = slurp(p);
    const int status = pclose(p);
    if (FILE* e = fopen(err_path, "r")) {
        errors = slurp(e);
        fclose(e);
    }
    unlink(err_path);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 127;
}

}  // namespace

nlohmann::json load_config(const std::string& path, const std::vector<std::string>& overrides) {
    // The validator and the block catalog live in the source tree; an
    // installed copy can be pointed at with STEREOVP_HOME. It runs in the
    // user's directory so its messages name the file as the user typed it.
    const char* home = std::getenv("STEREOVP_HOME");
    const std::string root = home ? home : STEREOVP_SOURCE_DIR;
    std::string cmd = "PYTHONPATH=" + shell_quote(root) + " " STEREOVP_PYTHON " -m gen.config " + shell_quote(path);
    for (const auto& o : overrides) cmd += " --set " + shell_quote(o);
    std::string out, errors;
    const int rc = run_capture(cmd, out, errors);
    while (!errors.empty() && errors.back() == '\n') errors.pop_back();
    if (rc == 2) throw InputError(errors.empty() ? path + ": invalid config" : errors);
    if (rc != 0) throw std::runtime_error("config validator failed (status " + std::to_string(rc) + "): " + errors);
    try {
        return nlohmann::json::parse(out);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(std::string("config validator printed malformed JSON: ") + e.what());
    }
}

}  // namespace stereovp
