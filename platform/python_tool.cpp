#include "platform/python_tool.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

#include "platform/config.h"
#include "platform/install_layout.h"

namespace stereovp {

void exec_python_tool(const std::string& module, const std::vector<std::string>& args) {
    // pyevents holds only aedat (pip --no-deps): nothing in it shadows Debian's packages.
    const std::string events = install_path("pyevents");
    const std::string path = python_package_dir() + (access(events.c_str(), R_OK) == 0 ? ":" + events : "");
    const char* old = std::getenv("PYTHONPATH");
    setenv("PYTHONPATH", (old && *old ? path + ":" + old : path).c_str(), 1);
    setenv("STEREOVP_BIN", executable_path().c_str(), 1);
    std::vector<std::string> words = {STEREOVP_PYTHON, "-m", module};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(STEREOVP_PYTHON, argv.data());
    throw SetupError(std::string("cannot start ") + STEREOVP_PYTHON + ": " + std::strerror(errno));
}

}  // namespace stereovp
