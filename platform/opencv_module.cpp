#include "platform/opencv_module.h"

#include <dlfcn.h>

#include "platform/config.h"
#include "platform/install_layout.h"

namespace stereovp {

OpenCvModule& opencv_module() {
    static OpenCvModule* module = [] {
        const std::string path = install_path("lib/stereovp/stereovp_opencv.so");
        // Never unloaded: the module lives as long as the process.
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        const char* why = handle ? nullptr : dlerror();
        auto factory = handle ? reinterpret_cast<OpenCvModuleFactory>(dlsym(handle, kOpenCvModuleFactory)) : nullptr;
        if (!factory)
            throw SetupError("cannot load the image module " + path + " (needed for PNG/JPG images, resizing and "
                             "eval; PGM and raw8 work without it): " + (why ? why : "no " + std::string(kOpenCvModuleFactory)));
        return factory();
    }();
    return *module;
}

}  // namespace stereovp
