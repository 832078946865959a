#include "texkit/io/oiioplugin.h"

#include "texkit/core/error.h"

#include <dlfcn.h>
#include <limits.h>
#include <mutex>
#include <unistd.h>

#ifndef TEXKIT_PLUGIN_RELDIR
#error "TEXKIT_PLUGIN_RELDIR: the plugin's folder relative to the executable's (lib/texkit/CMakeLists.txt)"
#endif

namespace texkit {

namespace {

std::string executable_folder() {
    char buf[PATH_MAX];
    const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0)
        return {};
    std::string exe(buf, size_t(n));
    const size_t slash = exe.rfind('/');
    return slash == std::string::npos ? std::string() : exe.substr(0, slash);
}

struct Loaded {
    std::once_flag once;
    const OiioPlugin* plugin = nullptr;
    std::string error;
};

Loaded& loaded() {
    static Loaded* l = new Loaded;  // the plugin stays loaded for the process
    return *l;
}

void load(Loaded& l) {
    const std::string path = oiio_plugin_path();
    if (path.empty()) {
        l.error = "cannot tell where this program is (/proc/self/exe)";
        return;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* e = ::dlerror();
        l.error = e ? e : "cannot load";
        if (::access(path.c_str(), F_OK) != 0)
            l.error = "not found at " + path;
        return;
    }
    auto entry = reinterpret_cast<OiioPluginEntry>(::dlsym(handle, TEXKIT_OIIO_PLUGIN_ENTRY));
    const OiioPlugin* p = entry ? entry() : nullptr;
    if (!p || p->abi != OiioPlugin::kAbi) {
        l.error = path + " is not this texkit's plugin (rebuild and reinstall texkit)";
        return;
    }
    l.plugin = p;
}

}  // namespace

std::string oiio_plugin_path() {
    const std::string folder = executable_folder();
    return folder.empty() ? std::string() : folder + "/" TEXKIT_PLUGIN_RELDIR "/texkit-oiio.so";
}

const OiioPlugin* oiio_plugin() {
    Loaded& l = loaded();
    std::call_once(l.once, [&] { load(l); });
    return l.plugin;
}

std::string oiio_plugin_error() {
    oiio_plugin();
    return loaded().error;
}

const OiioPlugin& require_oiio_plugin(const std::string& file, const std::string& what) {
    if (const OiioPlugin* p = oiio_plugin())
        return *p;
    throw Error(file, "is " + what + ", which texkit reads and writes through OpenImageIO's plugin: " +
                          oiio_plugin_error() + " (reinstall texkit with it, or convert the file)");
}

}  // namespace texkit
