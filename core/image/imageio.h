#pragma once
// Image files through OpenImageIO (PNG 8/16 bit, EXR half/float, TIFF, ...), with
// unassociated alpha so color is never divided or multiplied by alpha on the way.
#include <filesystem>
#include <string>

#include "core/image/image.h"

namespace lucent {

enum class ImageBitDepth { Auto, UInt8, UInt16, Half, Float };

/// "auto", "8", "16", "half", "float"; throws ValueError otherwise.
ImageBitDepth parseImageBitDepth(const std::string& s);

/// Writes atomically (temporary file, then rename): a failed write leaves no partial file.
/// Auto picks 8 bit for PNG/JPEG/TIFF and float for EXR/HDR. Throws Error naming the path.
void writeImage(const std::filesystem::path& path, const Image& image,
                ImageBitDepth depth = ImageBitDepth::Auto);
/// Reads any format OIIO knows into float channels (8/16-bit scaled to [0,1]).
Image readImage(const std::filesystem::path& path);

}  // namespace lucent
