#include "platform/install_layout.h"

#include <climits>
#include <cstdlib>
#include <stdexcept>

namespace stereovp {

std::string executable_dir() {
    char buf[PATH_MAX];
    if (!realpath("/proc/self/exe", buf)) throw std::runtime_error("cannot resolve /proc/self/exe");
    std::string path = buf;
    return path.substr(0, path.rfind('/'));
}

std::string install_path(const std::string& relative) {
    const std::string dir = executable_dir();
    return dir.substr(0, dir.rfind('/')) + "/" + relative;
}

}  // namespace stereovp
