#pragma once
#include "core/datatypes.h"
#include "core/processor.h"
#include "core/properties.h"

namespace lucent {

/// Reads a volume file or generates a procedural volume.
/// Outport  volume: the volume.
/// Properties:
///   file       path of a .dat/.nrrd/.nhdr/.nii/.nii.gz/.mhd/.mha file, relative to the network file;
///              used when generator is "file".
///   generator  "file" or a procedural shape (sphere, torus, marschner-lobb, cube-in-cube,
///              cornell).
///   size       edge length in voxels of procedural volumes (1..1024, default 64).
///   voxelType  storage type of procedural volumes (uint8, uint16, int16, float32).
/// The volume is re-read only when one of these changes (or the file's time stamp does).
class VolumeSource : public Processor {
    LUCENT_PROCESSOR(VolumeSource, "VolumeSource", "Data Input",
                     "Reads a volume file or generates a procedural volume")
public:
    VolumeSource();
    void process(ProcessContext& ctx) override;
    bool usesImageSize() const override { return false; }
    /// The file only where generator is "file"; an empty one there is a problem too.
    std::vector<std::string> inputFileProblems() const override;

    Outport<Volume> volume{"volume", "the loaded or generated volume"};
    FileProperty file;
    OptionProperty generator;
    IntProperty size;
    OptionProperty voxelType;

private:
    std::string loadedKey_;
};

}  // namespace lucent
