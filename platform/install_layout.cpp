#include "platform/install_layout.h"

#include <climits>
#include <cstdlib>
#include <stdexcept>

namespace stereovp {

std::string executable_path() {
    char buf[PATH_MAX];
    if (!realpath("/proc/self/exe", buf)) throw std::runtime_error("cannot resolve /proc/self/exe");
    return buf;
}

std::string executable_dir() {
    const std::string path = executable_path();
    return path.substr(0, path.rfind('/'));
}

std::string install_path(const std::string& relative) {
    const std::string dir = executable_dir();
    return dir.substr(0, dir.rfind('/')) + "/" + relative;
}

}  // namespace stereovp
