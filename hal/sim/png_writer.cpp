// write_png (declared in sim_renderer.hpp): 8-bit RGB through libpng.

#include <cstdio>
#include <memory>

#include "hal/sim/sim_renderer.hpp"

#ifdef ACE_HAVE_MUJOCO
#include <png.h>
#endif

namespace ace::sim {

#ifdef ACE_HAVE_MUJOCO

Status write_png(const std::string& path, const RgbImage& image) {
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != row * static_cast<std::size_t>(image.height)) {
    return Status::error("png: '" + path + "': the image is empty or its size is inconsistent");
  }
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) return Status::error("png: cannot create '" + path + "'");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return Status::error("png: out of memory");
  }
  // libpng reports errors by longjmp; nothing with a destructor lives between here and the end.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return Status::error("png: writing '" + path + "' failed (disk full?)");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.rgb.data() + static_cast<std::size_t>(y) * row);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) return Status::error("png: writing '" + path + "' failed");
  return Status::ok();
}

#else

Status write_png(const std::string& path, const RgbImage&) {
  return Status::error("png: '" + path + "': this build has no libpng (host builds only)");
}

#endif

}  // namespace ace::sim
