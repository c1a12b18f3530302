#include "core/image/imageio.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/fileutil.h"
#include "core/strutil.h"

namespace lucent {

ImageBitDepth parseImageBitDepth(const std::string& s) {
    if (s == "auto") return ImageBitDepth::Auto;
    if (s == "8") return ImageBitDepth::UInt8;
    if (s == "16") return ImageBitDepth::UInt16;
    if (s == "half") return ImageBitDepth::Half;
    if (s == "float") return ImageBitDepth::Float;
    throw ValueError("bit depth '" + s + "' (allowed: auto, 8, 16, half, float)");
}

void writeImage(const std::filesystem::path& path, const Image& image, ImageBitDepth depth) {
    if (image.width < 1 || image.height < 1 || image.pixels.size() !=
        std::size_t(image.width) * image.height * image.channels)
        throw Error(path.string() + ": cannot write an empty or inconsistent image");
    std::string ext = toLower(path.extension().string());
    if (depth == ImageBitDepth::Auto)
        depth = (ext == ".exr" || ext == ".hdr") ? ImageBitDepth::Float : ImageBitDepth::UInt8;
    OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    switch (depth) {
        case ImageBitDepth::UInt16: type = OIIO::TypeDesc::UINT16; break;
        case ImageBitDepth::Half: type = OIIO::TypeDesc::HALF; break;
        case ImageBitDepth::Float: type = OIIO::TypeDesc::FLOAT; break;
        default: break;
    }
    std::error_code ec;
    auto dir = path.parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
        throw Error(path.string() + ": folder " + dir.string() + " does not exist");

    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) throw Error(path.string() + ": no image writer for '" + ext + "': " + OIIO::geterror());
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    // Integer formats quantize: clamp first so out-of-range floats do not wrap.
    std::vector<float> px = image.pixels;
    if (type == OIIO::TypeDesc::UINT8 || type == OIIO::TypeDesc::UINT16)
        for (float& v : px) v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;

    if (out->supports("ioproxy")) {
        // Encode in memory, then write the bytes ourselves: OIIO's PNG writer ignores a failing
        // write() (a full disk, a file-size limit) and reports success for a truncated file,
        // whereas writeFileAtomic checks every write and the fsync before renaming into place.
        std::vector<unsigned char> bytes;
        OIIO::Filesystem::IOVecOutput proxy(bytes);
        bool ok = out->set_ioproxy(&proxy) && out->open(path.string(), spec) &&
                  out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close();
        if (!ok) {
            std::string err = out->geterror();
            throw Error(path.string() + ": write failed: " + (err.empty() ? "unknown error" : err));
        }
        out.reset();
        writeFileAtomic(path, std::string(bytes.begin(), bytes.end()));
        return;
    }

    // Formats without I/O proxies write a temporary file themselves; OIIO picks the format
    // from the extension, so the temporary keeps it.
    auto tmp = temporarySibling(path, path.extension().string());
    bool ok = out->open(tmp.string(), spec) &&
              out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close();
    if (!ok) {
        std::string err = out->geterror();
        out.reset();  // closes the file before it is removed
        discardTemporary(tmp);
        throw Error(path.string() + ": write failed: " + (err.empty() ? "unknown error" : err));
    }
    commitTemporary(tmp, path);
}

Image readImage(const std::filesystem::path& path) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) throw Error(path.string() + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.depth > 1 ||
        std::int64_t(spec.width) * spec.height > (std::int64_t(1) << 28))
        throw Error(path.string() + ": unsupported image dimensions");
    Image img(spec.width, spec.height, spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
        throw Error(path.string() + ": read failed: " + in->geterror());
    in->close();
    return img;
}

}  // namespace lucent
