// The OpenImageIO module's loader: finds glint_oiio.so, loads it with dlopen on first use and
// reads one file through it (oiio_module.h says why it is a module).
//
// Where the module is looked for, first found wins:
//  1. $GLINT_OIIO_MODULE, the module's full path, when set (tests point it elsewhere);
//  2. the directory of the running executable (/proc/self/exe): build/glint_oiio.so beside
//     build/glint;
//  3. GLINT_OIIO_INSTALL_SUBDIR from there: an installed tree's bin/../lib/glint/ (set by
//     cmake/GlintInstall.cmake), wherever the tree was installed or unpacked;
//  4. GLINT_OIIO_MODULE_DIR, set at build time (the build directory), for programs that live
//     elsewhere (build/tests/...).
// The module is opened RTLD_NODELETE and closed after each read: the loader keeps nothing
// between calls (the dynamic loader's own list makes a second dlopen cheap), and
// OpenImageIO, which starts threads and registers plug-ins, is never unloaded.
#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

#include "glint/core/error.h"
#include "image/image_file.h"
#include "image/oiio_module.h"

#ifndef GLINT_OIIO_MODULE_DIR
#define GLINT_OIIO_MODULE_DIR ""
#endif
#ifndef GLINT_OIIO_INSTALL_SUBDIR
#define GLINT_OIIO_INSTALL_SUBDIR ""
#endif

namespace glint::image::detail {

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> module_candidates() {
  if (const char* env = std::getenv("GLINT_OIIO_MODULE"); env && *env) return {fs::path(env)};
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe.parent_path() / kOiioModuleFile);
  if (!ec && *GLINT_OIIO_INSTALL_SUBDIR)
    out.push_back(
        (exe.parent_path() / GLINT_OIIO_INSTALL_SUBDIR / kOiioModuleFile).lexically_normal());
  const fs::path built(GLINT_OIIO_MODULE_DIR);
  if (!built.empty() && (out.empty() || built / kOiioModuleFile != out.front()))
    out.push_back(built / kOiioModuleFile);
  return out;
}

// The reason the module cannot serve `format`, as the end of a one-line message.
[[noreturn]] void refuse(const fs::path& path, const std::string& format, const std::string& why) {
  throw InputError(path.string(), "",
                   "reading a " + format + " file needs glint's OpenImageIO module, which " + why +
                       "; the module is built with glint (target glint_oiio) and needs " +
                       "Debian's " + kOiioPackage + " (libopenimageio-dev to build it)");
}

// The module's callback (GlintOiioAllocateFn): the image's memory, in glint's own Image.
struct Allocation {
  Image* image;
  std::string failure;  // why the memory was refused ("" when it was not)
};

float* allocate(void* user, int width, int height, int channels, const char* const* names) {
  auto* a = static_cast<Allocation*>(user);
  try {  // nothing may throw into the module's frames (oiio_module.h)
    std::vector<std::string> list(names, names + channels);
    *a->image = Image(width, height, std::move(list));
    return a->image->pixels.data();
  } catch (const std::exception& e) {
    a->failure = std::string("cannot allocate the image: ") + e.what();
  } catch (...) {
    a->failure = "cannot allocate the image";
  }
  return nullptr;
}

}  // namespace

ReadResult read_with_oiio(const fs::path& path, const ImageFile& file) {
  const std::vector<fs::path> candidates = module_candidates();
  void* handle = nullptr;
  std::string tried;
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (!fs::exists(c, ec)) {
      tried += (tried.empty() ? "" : ", ") + c.string();
      continue;
    }
    handle = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (!handle) {
      const char* why = dlerror();
      refuse(path, file.format, "did not load (" + std::string(why ? why : c.string()) + ")");
    }
    break;
  }
  if (!handle) refuse(path, file.format, "is not installed (looked for " + tried + ")");
  auto read = reinterpret_cast<GlintOiioReadFn>(dlsym(handle, kOiioReadSymbol));
  if (!read) {
    dlclose(handle);
    refuse(path, file.format,
           "did not load (no entry point " + std::string(kOiioReadSymbol) + ": not glint's)");
  }
  ReadResult r;
  Allocation target{&r.image, {}};
  GlintOiioInfo info{};
  char error[512] = "";
  const int ok = read(path.c_str(), allocate, &target, &info, error, sizeof error);
  dlclose(handle);
  if (!ok) throw InputError(path.string(), "", target.failure.empty() ? error : target.failure);
  r.is_float = info.is_float != 0;
  r.declared_linear = info.declared_linear != 0;
  r.straight_alpha = info.straight_alpha != 0;
  return r;
}

}  // namespace glint::image::detail
