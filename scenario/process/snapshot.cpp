// EGL surfaceless context, MuJoCo offscreen rendering and PNG writing.
#include "scenario/process/snapshot.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fmt/format.h>
#include <png.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace autoexp::scenario {

struct Snapshotter::Impl {
  const mjModel* model = nullptr;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  mjvScene scene;
  mjrContext gl;
  mjvOption option;
  mjvCamera camera;

  void make_current() {
    if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE)
      throw std::runtime_error("snapshot: eglMakeCurrent failed");
  }
};

Snapshotter::Snapshotter(const mjModel* m) : impl_(std::make_unique<Impl>()) {
  impl_->model = m;
  // Surfaceless Mesa display: no X server or GPU needed.
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  impl_->display = get_display != nullptr
                       ? get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                       : eglGetDisplay(EGL_DEFAULT_DISPLAY);
  EGLint major = 0;
  EGLint minor = 0;
  if (impl_->display == EGL_NO_DISPLAY || eglInitialize(impl_->display, &major, &minor) != EGL_TRUE)
    throw std::runtime_error("snapshot: cannot initialise an EGL display");
  const EGLint attributes[] = {EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_ALPHA_SIZE,
                               8,
                               EGL_DEPTH_SIZE,
                               24,
                               EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (eglChooseConfig(impl_->display, attributes, &config, 1, &count) != EGL_TRUE || count < 1)
    throw std::runtime_error("snapshot: no suitable EGL configuration");
  eglBindAPI(EGL_OPENGL_API);
  impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, nullptr);
  if (impl_->context == EGL_NO_CONTEXT)
    throw std::runtime_error("snapshot: cannot create a GL context");
  impl_->make_current();

  mjv_defaultScene(&impl_->scene);
  mjr_defaultContext(&impl_->gl);
  mjv_defaultOption(&impl_->option);
  mjv_defaultCamera(&impl_->camera);
  mjv_makeScene(m, &impl_->scene, 4000);
  mjr_makeContext(m, &impl_->gl, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->gl);
}

Snapshotter::~Snapshotter() {
  if (impl_->context != EGL_NO_CONTEXT) {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context);
    mjr_freeContext(&impl_->gl);
    mjv_freeScene(&impl_->scene);
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
  }
  if (impl_->display != EGL_NO_DISPLAY) eglTerminate(impl_->display);
}

void Snapshotter::write_png(const mjData* d, const SnapshotView& view, const std::string& path) {
  impl_->make_current();
  const mjModel* m = impl_->model;
  mjvCamera& cam = impl_->camera;
  if (!view.camera.empty()) {
    const int id = mj_name2id(m, mjOBJ_CAMERA, view.camera.c_str());
    if (id < 0)
      throw std::runtime_error(fmt::format("snapshot: no camera named '{}'", view.camera));
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = id;
  } else {
    cam.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) cam.lookat[i] = view.lookat[i];
    cam.distance = view.distance;
    cam.azimuth = view.azimuth;
    cam.elevation = view.elevation;
  }
  const int width = std::min(view.width, impl_->gl.offWidth);
  const int height = std::min(view.height, impl_->gl.offHeight);
  const mjrRect viewport{0, 0, width, height};
  mjv_updateScene(m, const_cast<mjData*>(d), &impl_->option, nullptr, &cam, mjCAT_ALL,
                  &impl_->scene);
  mjr_render(viewport, &impl_->scene, &impl_->gl);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(3 * width * height));
  mjr_readPixels(rgb.data(), nullptr, viewport, &impl_->gl);

  // PNG rows top to bottom; OpenGL's are bottom to top.
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    throw std::runtime_error(fmt::format("{}: PNG write failed", path));
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = height - 1; row >= 0; --row)
    png_write_row(png, rgb.data() + static_cast<std::size_t>(3 * width * row));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file) != 0) throw std::runtime_error(fmt::format("{}: cannot close", path));
}

}  // namespace autoexp::scenario
