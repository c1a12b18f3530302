#include "processors/imagewriter.h"

#include "core/error.h"
#include "core/image/imageio.h"

namespace lucent {

ImageWriter::ImageWriter()
    : file("file", "File", "Output image path (.png, .exr, .tif, ...)", "output.png",
           FileProperty::Mode::Save, "Images (*.png *.exr *.tif *.tiff)"),
      bitDepth("bitDepth", "Bit depth", "Sample format of the file",
               {{"auto", "Auto"}, {"8", "8 bit"}, {"16", "16 bit"}, {"half", "Half float"},
                {"float", "Float"}},
               "auto") {
    addPort(image);
    addProperty(file);
    addProperty(bitDepth);
}

void ImageWriter::process(ProcessContext& ctx) {
    auto rt = image.data();
    if (file.get().empty()) throw Error("property 'file' is empty");
    Image img = rt->readImage();
    // Render targets hold premultiplied color; files get straight color with alpha.
    for (std::size_t i = 0; i + 3 < img.pixels.size(); i += 4) {
        float a = img.pixels[i + 3];
        for (int c = 0; c < 3; ++c) img.pixels[i + c] = a > 0.0f ? img.pixels[i + c] / a : 0.0f;
    }
    auto path = file.resolved();
    writeImage(path, img, parseImageBitDepth(bitDepth.get()));
    ctx.writtenFiles.push_back(path);
}

}  // namespace lucent
