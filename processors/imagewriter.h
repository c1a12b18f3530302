#pragma once
#include "core/datatypes.h"
#include "core/processor.h"
#include "core/properties.h"

namespace lucent {

/// Sink: writes its input image to a file (PNG 8/16 bit, EXR half/float, TIFF, ...).
/// Color is written un-premultiplied with its alpha (unassociated alpha).
/// Inport  image.
/// Properties:
///   file      output path; relative paths go to the output folder (`lucent run --output`).
///   bitDepth  auto (8 bit for PNG/TIFF/JPEG, float for EXR/HDR), 8, 16, half, float.
class ImageWriter : public Processor {
    LUCENT_PROCESSOR(ImageWriter, "ImageWriter", "Data Output", "Writes an image to a file")
public:
    ImageWriter();
    bool isSink() const override { return true; }
    void process(ProcessContext& ctx) override;

    Inport<RenderTarget> image{"image", "image to write"};
    FileProperty file;
    OptionProperty bitDepth;
};

}  // namespace lucent
