#include "core/image_io.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <thread>

#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfThreading.h>
#include <png.h>
#include <stb_image.h>

#include "core/error.h"

namespace radlab {
namespace {

std::string lowercase_extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void write_exr(const std::string& path, const Image& image) {
  try {
    Imf::Header header(image.width, image.height);
    // ZIP (the default) on one thread took 1.2 s for a 2048² frame; PIZ over the cores, 0.55 s
    // and a 20 % smaller file. Both are lossless. A small frame is written as it is: PIZ took
    // 5-9 ms for a 128² one (its Huffman tables a block whatever the block's size), ZIP 2-3,
    // none 1 ms, a short render's file being a few per cent of its time.
    const bool small = static_cast<long long>(image.width) * image.height <= 256 * 256;
    header.compression() = small ? Imf::NO_COMPRESSION : Imf::PIZ_COMPRESSION;
    for (const char* name : {"R", "G", "B"}) {
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    }
    static const bool threads = [] {
      Imf::setGlobalThreadCount(
          static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
      return true;
    }();
    (void)threads;
    Imf::OutputFile file(path.c_str(), header);
    Imf::FrameBuffer frame;
    char* base = reinterpret_cast<char*>(const_cast<glm::vec3*>(image.pixels.data()));
    const size_t x_stride = sizeof(glm::vec3);
    const size_t y_stride = x_stride * image.width;
    for (int c = 0; c < 3; ++c) {
      const char* name = c == 0 ? "R" : c == 1 ? "G" : "B";
      frame.insert(name, Imf::Slice(Imf::FLOAT, base + c * sizeof(float), x_stride, y_stride));
    }
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    throw Error(path, std::string("cannot write EXR: ") + e.what());
  }
}

Image read_exr(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const int width = window.max.x - window.min.x + 1;
    const int height = window.max.y - window.min.y + 1;
    if (width <= 0 || height <= 0 || static_cast<long long>(width) * height > (1LL << 28)) {
      throw Error(path, "EXR image size is out of range");
    }
    Image image(width, height);
    // OpenEXR addresses pixels by their data-window coordinates, so the base pointer is
    // shifted back by the window's origin.
    char* base = reinterpret_cast<char*>(image.pixels.data());
    const size_t x_stride = sizeof(glm::vec3);
    const size_t y_stride = x_stride * width;
    base -= window.min.x * static_cast<std::ptrdiff_t>(x_stride) +
            window.min.y * static_cast<std::ptrdiff_t>(y_stride);
    Imf::FrameBuffer frame;
    for (int c = 0; c < 3; ++c) {
      const char* name = c == 0 ? "R" : c == 1 ? "G" : "B";
      frame.insert(name,
                   Imf::Slice(Imf::FLOAT, base + c * sizeof(float), x_stride, y_stride, 1, 1, 0.0));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path, std::string("cannot read EXR: ") + e.what());
  }
}

// PFM: a text header "PF\n<width> <height>\n<scale>\n" then float RGB rows from the bottom up;
// a negative scale means little-endian.
void write_pfm(const std::string& path, const Image& image) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path, "cannot open for writing");
  out << "PF\n" << image.width << ' ' << image.height << "\n-1.0\n";
  static_assert(std::endian::native == std::endian::little, "PFM writer assumes little-endian");
  for (int y = image.height - 1; y >= 0; --y) {
    out.write(reinterpret_cast<const char*>(&image.pixels[static_cast<size_t>(y) * image.width]),
              static_cast<std::streamsize>(sizeof(glm::vec3) * image.width));
  }
  if (!out) throw Error(path, "write failed");
}

Image read_pfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open");
  std::string magic;
  long long width = 0, height = 0;
  double scale = 0;
  in >> magic >> width >> height >> scale;
  if (!in || magic != "PF") throw Error(path, "not a colour PFM file");
  if (width <= 0 || height <= 0 || width > (1LL << 28) || height > (1LL << 28) ||
      width * height > (1LL << 28)) {
    throw Error(path, "PFM image size is out of range");
  }
  if (scale >= 0) throw Error(path, "big-endian PFM is not supported");
  in.get();  // the single white-space character after the scale
  Image image(static_cast<int>(width), static_cast<int>(height));
  for (int y = image.height - 1; y >= 0; --y) {
    in.read(reinterpret_cast<char*>(&image.pixels[static_cast<size_t>(y) * image.width]),
            static_cast<std::streamsize>(sizeof(glm::vec3) * image.width));
  }
  if (!in) throw Error(path, "PFM file is truncated");
  return image;
}

// libpng's errors arrive through longjmp: nothing in this frame needs a destructor, and the
// messages stay quiet (the caller names the file in one line).
void quiet_png_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void quiet_png_warning(png_structp, png_const_charp) {}

// Writes the PNG to an open file: nullptr, or what went wrong. stb's writer tried all five
// filters on every row and compressed with its own deflate: 0.30 s for a 2048² Cornell box
// frame, as long as tracing it with a point light. One filter (Up) and zlib at level 1 took the
// whole `render --mode raytrace` of that frame from 0.61 to 0.48 s, the file 0.25 to 0.22 MB.
const char* write_png_file(std::FILE* file, const Image8& image) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, quiet_png_error, quiet_png_warning);
  if (!png) return "cannot write PNG: out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return "cannot write PNG";
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, image.rgb.data() + static_cast<std::size_t>(y) * stride);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return nullptr;
}

}  // namespace

bool image_format_from_path(const std::string& path, ImageFormat* format) {
  const std::string ext = lowercase_extension(path);
  if (ext == "png")
    *format = ImageFormat::png;
  else if (ext == "exr")
    *format = ImageFormat::exr;
  else if (ext == "pfm")
    *format = ImageFormat::pfm;
  else
    return false;
  return true;
}

void write_png(const std::string& path, const Image8& image) {
  std::unique_ptr<std::FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "wb"),
                                                          &std::fclose);
  if (!file) throw Error(path, std::string("cannot open for writing: ") + std::strerror(errno));
  if (const char* what = write_png_file(file.get(), image)) throw Error(path, what);
  if (std::fclose(file.release()) != 0) throw Error(path, "cannot write PNG");
}

Image8 read_png(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> data(
      stbi_load(path.c_str(), &width, &height, &channels, 3), &stbi_image_free);
  if (!data) throw Error(path, std::string("cannot read PNG: ") + stbi_failure_reason());
  Image8 image(width, height);
  std::memcpy(image.rgb.data(), data.get(), image.rgb.size());
  return image;
}

void write_linear_image(const std::string& path, const Image& image) {
  ImageFormat format;
  if (!image_format_from_path(path, &format) || format == ImageFormat::png) {
    throw Error(path, "a linear image must be .exr or .pfm");
  }
  if (format == ImageFormat::exr)
    write_exr(path, image);
  else
    write_pfm(path, image);
}

Image read_linear_image(const std::string& path) {
  ImageFormat format;
  if (!image_format_from_path(path, &format) || format == ImageFormat::png) {
    throw Error(path, "a linear image must be .exr or .pfm");
  }
  return format == ImageFormat::exr ? read_exr(path) : read_pfm(path);
}

}  // namespace radlab
