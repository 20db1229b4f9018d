// Offscreen rendering with EGL (surfaceless Mesa) and MuJoCo's OpenGL renderer, and PNG
// encoding with libpng.
#include "scenario/world/render.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <png.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace autoexp::scenario {
namespace {

/// The process's EGL display (initialised once; EGL displays are per process).
EGLDisplay egl_display() {
  static EGLDisplay display = [] {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    EGLDisplay dpy = get_platform_display ? get_platform_display(EGL_PLATFORM_SURFACELESS_MESA,
                                                                 EGL_DEFAULT_DISPLAY, nullptr)
                                          : eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint major = 0, minor = 0;
    if (dpy == EGL_NO_DISPLAY || eglInitialize(dpy, &major, &minor) != EGL_TRUE) {
      return EGL_NO_DISPLAY;
    }
    return dpy;
  }();
  return display;
}

}  // namespace

struct Renderer::Impl {
  const mjModel* model = nullptr;
  int width = 0, height = 0;
  EGLContext context = EGL_NO_CONTEXT;
  mjvScene scene;
  mjvOption option;
  mjrContext rcontext;
  bool scene_made = false, context_made = false;

  void make_current() const {
    if (eglMakeCurrent(egl_display(), EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
      throw std::runtime_error("render: cannot make the EGL context current");
    }
  }

  ~Impl() {
    if (context != EGL_NO_CONTEXT) {
      eglMakeCurrent(egl_display(), EGL_NO_SURFACE, EGL_NO_SURFACE, context);
      if (context_made) mjr_freeContext(&rcontext);
      if (scene_made) mjv_freeScene(&scene);
      eglMakeCurrent(egl_display(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(egl_display(), context);
    }
  }

  Image draw(const mjData* d, mjvCamera& camera) {
    make_current();
    mjv_updateScene(model, const_cast<mjData*>(d), &option, nullptr, &camera, mjCAT_ALL, &scene);
    const mjrRect viewport{0, 0, width, height};
    mjr_setBuffer(mjFB_OFFSCREEN, &rcontext);
    mjr_render(viewport, &scene, &rcontext);
    Image image;
    image.width = width;
    image.height = height;
    std::vector<unsigned char> flipped(static_cast<std::size_t>(width) * height * 3);
    mjr_readPixels(flipped.data(), nullptr, viewport, &rcontext);
    image.rgb.resize(flipped.size());
    const std::size_t row = static_cast<std::size_t>(width) * 3;
    for (int y = 0; y < height; ++y) {
      std::memcpy(image.rgb.data() + row * y, flipped.data() + row * (height - 1 - y), row);
    }
    return image;
  }
};

Renderer::Renderer(const mjModel* m, int width, int height) : impl_(std::make_unique<Impl>()) {
  impl_->model = m;
  impl_->width = width;
  impl_->height = height;
  if (width <= 0 || height <= 0 || width > m->vis.global.offwidth ||
      height > m->vis.global.offheight) {
    throw std::runtime_error("render: image size " + std::to_string(width) + "x" +
                             std::to_string(height) + " exceeds the model's offscreen buffer " +
                             std::to_string(m->vis.global.offwidth) + "x" +
                             std::to_string(m->vis.global.offheight));
  }
  EGLDisplay display = egl_display();
  if (display == EGL_NO_DISPLAY) throw std::runtime_error("render: no EGL display (Mesa EGL)");
  // surfaceless configurations only offer pbuffers (eglChooseConfig defaults to windows)
  const EGLint attributes[] = {EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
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
  if (eglChooseConfig(display, attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
    throw std::runtime_error("render: no EGL configuration for OpenGL");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw std::runtime_error("render: no OpenGL API");
  impl_->context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (impl_->context == EGL_NO_CONTEXT) throw std::runtime_error("render: no EGL context");
  impl_->make_current();
  mjv_defaultOption(&impl_->option);
  // furniture, robot and object visuals; not the collision boxes, sites or frames
  for (int g = 0; g < mjNGROUP; ++g) impl_->option.geomgroup[g] = g <= 2;
  for (int g = 0; g < mjNGROUP; ++g) impl_->option.sitegroup[g] = 0;
  mjv_defaultScene(&impl_->scene);
  mjv_makeScene(m, &impl_->scene, 5000);
  impl_->scene_made = true;
  mjr_defaultContext(&impl_->rcontext);
  mjr_makeContext(m, &impl_->rcontext, mjFONTSCALE_100);
  impl_->context_made = true;
  if (impl_->rcontext.offWidth < width || impl_->rcontext.offHeight < height) {
    throw std::runtime_error("render: the offscreen buffer is smaller than requested");
  }
}

Renderer::~Renderer() = default;

void Renderer::set_shadows(bool on) { impl_->scene.flags[mjRND_SHADOW] = on ? 1 : 0; }

Image Renderer::render(const mjData* d, const std::string& camera) {
  const int id = mj_name2id(impl_->model, mjOBJ_CAMERA, camera.c_str());
  if (id < 0) throw std::out_of_range("render: the model has no camera '" + camera + "'");
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = id;
  return impl_->draw(d, cam);
}

Image Renderer::render(const mjData* d, const FreeCamera& free) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) cam.lookat[k] = free.lookat[k];
  cam.distance = free.distance;
  cam.azimuth = free.azimuth;
  cam.elevation = free.elevation;
  return impl_->draw(d, cam);
}

std::vector<unsigned char> encode_png(const Image& image) {
  std::vector<unsigned char> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) throw std::runtime_error("png: cannot create a writer");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("png: cannot create the image header");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("png: encoding failed");
  }
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, png_size_t length) {
        auto* buffer = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(p));
        buffer->insert(buffer->end(), data, data + length);
      },
      nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(image.rgb.data() + row * y));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

void write_png(const Image& image, const std::filesystem::path& path) {
  const std::vector<unsigned char> bytes = encode_png(image);
  std::ofstream file(path, std::ios::binary);
  file.write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  if (!file) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace autoexp::scenario
