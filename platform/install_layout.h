// Where stereovp finds its parts: relative to its own executable, in the
// install layout that the build tree mirrors.
//
//   <prefix>/bin/stereovp                          (build: build/platform/stereovp)
//   <prefix>/lib/stereovp/stereovp_opencv.so       image codecs and `eval` (dlopen'ed)
//   <prefix>/share/stereovp/python/gen/            the config validator and block catalog
#pragma once
#include <string>

namespace stereovp {

/// The running executable (/proc/self/exe, symlinks resolved).
std::string executable_path();

/// Directory of the running executable (/proc/self/exe, symlinks resolved).
std::string executable_dir();

/// `relative` under the prefix: the parent of the executable's directory.
std::string install_path(const std::string& relative);

}  // namespace stereovp
