#pragma once
#include "core/datatypes.h"
#include "core/processor.h"
#include "core/properties.h"

namespace lucent {

/// Type "TransferFunction": the source of a transfer function, from inline keys or a file.
/// Outport  tf: the transfer function.
/// Properties:
///   keys  inline keys "x r g b a; ..." (x: normalized intensity over the volume's data range;
///         opacity per voxel-length step), used when `file` is empty.
///   file  a Lucent .tf text file or a Voreen .tfi file; when set it replaces `keys`.
class TransferFunctionSource : public Processor {
    LUCENT_PROCESSOR(TransferFunctionSource, "TransferFunction", "Data Input",
                     "Transfer function from inline keys or a .tf/.tfi file")
public:
    TransferFunctionSource();
    void process(ProcessContext& ctx) override;
    bool usesImageSize() const override { return false; }

    Outport<TransferFunction> tf{"tf", "the transfer function"};
    TransferFunctionProperty keys;
    FileProperty file;
};

}  // namespace lucent
