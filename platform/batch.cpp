#include "platform/batch.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/pidfd.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "platform/process_clock.h"

namespace stereovp {

namespace {

// Lines from fd 0 through read(2), not stdio: a FILE buffer of requests not
// yet answered would be copied into every child.
bool read_line(std::string& pending, std::string& line) {
    for (;;) {
        const auto nl = pending.find('\n');
        if (nl != std::string::npos) {
            line = pending.substr(0, nl);
            pending.erase(0, nl + 1);
            return true;
        }
        char buf[4096];
        const ssize_t n = read(0, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            line = pending;
            pending.clear();
            return !line.empty();
        }
        pending.append(buf, static_cast<std::size_t>(n));
    }
}

void answer(const nlohmann::json& j) {
    const std::string s = j.dump() + "\n";
    std::size_t off = 0;
    while (off < s.size()) {
        const ssize_t n = write(1, s.data() + off, s.size() - off);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;  // the sweep has gone: the next read ends the server
        off += static_cast<std::size_t>(n);
    }
}

int open_output(const std::string& path) { return open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666); }

// The child: stdin from /dev/null, stdout and stderr to the request's files,
// the wall-time anchor moved to the fork, then the run as from main(). It dies
// with the server, so a sweep that kills a wedged server leaves no run behind.
[[noreturn]] void run_child(pid_t server, const std::string& self, const std::vector<std::string>& args, int out,
                            int err, int (*entry)(int, char**)) {
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != server) _exit(127);
    const int null = open("/dev/null", O_RDONLY);
    if (null < 0 || dup2(null, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0) _exit(127);
    mark_main_entry();
    std::vector<std::string> storage{self};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : storage) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = entry(static_cast<int>(storage.size()), argv.data());
    std::fflush(nullptr);
    _exit(rc);
}

// Waits for the run, or kills it when nobody reads the answers any more (the
// sweep has gone: our stdout's reader closed), and then ends the server.
bool wait_run(pid_t pid, int& status) {
    const int child = pidfd_open(pid, 0);
    while (child >= 0) {
        pollfd fds[2] = {{child, POLLIN, 0}, {1, 0, 0}};
        if (poll(fds, 2, -1) < 0) {
            if (errno == EINTR) continue;
            break;
        }
        if (fds[1].revents & (POLLERR | POLLHUP)) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            _exit(0);
        }
        if (fds[0].revents) break;
    }
    if (child >= 0) close(child);
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return false;
    return true;
}

nlohmann::json serve(const std::string& self, const std::string& line, int (*entry)(int, char**)) {
    const nlohmann::json req = nlohmann::json::parse(line, nullptr, false);
    if (req.is_discarded() || !req.is_object() || !req.contains("argv") || !req["argv"].is_array() ||
        !req.value("stdout", nlohmann::json()).is_string() || !req.value("stderr", nlohmann::json()).is_string())
        return {{"error", "a request is one JSON object per line: {\"argv\": [...], \"stdout\": FILE, \"stderr\": FILE}"}};
    std::vector<std::string> args;
    for (const auto& a : req["argv"]) {
        if (!a.is_string()) return {{"error", "argv holds strings only"}};
        args.push_back(a.get<std::string>());
    }
    const std::string out_path = req["stdout"], err_path = req["stderr"];
    const int out = open_output(out_path);
    const int err = out < 0 ? -1 : open_output(err_path);
    if (out < 0 || err < 0) {
        const std::string why = std::strerror(errno);
        if (out >= 0) close(out);
        return {{"error", "cannot write " + (out < 0 ? out_path : err_path) + ": " + why}};
    }
    const pid_t server = getpid();
    const pid_t pid = fork();
    if (pid == 0) run_child(server, self, args, out, err, entry);
    close(out);
    close(err);
    if (pid < 0) return {{"error", std::string("fork: ") + std::strerror(errno)}};
    int status = 0;
    if (!wait_run(pid, status)) return {{"error", std::string("waitpid: ") + std::strerror(errno)}};
    if (WIFSIGNALED(status)) return {{"signal", WTERMSIG(status)}};
    return {{"status", WEXITSTATUS(status)}};
}

}  // namespace

int batch_server(int argc, char** argv, int (*entry)(int, char**)) {
    if (argc != 2) {
        std::fprintf(stderr, "stereovp batch takes no arguments: it reads one JSON request per line on stdin\n");
        return 2;
    }
    std::string pending, line;
    while (read_line(pending, line)) {
        if (line.empty()) continue;
        answer(serve(argv[0], line, entry));
    }
    return 0;
}

}  // namespace stereovp
