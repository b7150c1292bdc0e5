#pragma once

#include <string>

#include "core/image.h"

namespace radlab {

// Image files by extension: .png (8-bit sRGB, display-referred), .exr and .pfm (linear float
// radiance). All functions throw Error naming the file when it cannot be read or written.
enum class ImageFormat { png, exr, pfm };

// Returns false when the path has none of the extensions above (case-insensitive).
bool image_format_from_path(const std::string& path, ImageFormat* format);

void write_png(const std::string& path, const Image8& image);
Image8 read_png(const std::string& path);

// .exr (32-bit float RGB) or .pfm, chosen by extension.
void write_linear_image(const std::string& path, const Image& image);
Image read_linear_image(const std::string& path);

}  // namespace radlab
