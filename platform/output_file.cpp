#include "platform/output_file.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "platform/config.h"

namespace stereovp {

void check_output_file(const std::string& path, const std::string& option) {
    const bool existed = access(path.c_str(), F_OK) == 0;
    bool ok;
    {
        std::ofstream probe(path, std::ios::app);
        ok = static_cast<bool>(probe);
    }
    if (!existed && ok) std::remove(path.c_str());
    if (!ok) throw InputError(option + " " + path + ": cannot open the file for writing");
}

}  // namespace stereovp
