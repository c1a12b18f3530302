// libFuzzer target: the NIfTI-1 reader (core/io/niftireader.cpp, header through niftiio). The
// input is the .nii file (written as v.nii.gz when it starts with the gzip magic), optionally
// followed by "@@DATA@@\n" and the contents of v.img (the image of a two-file "ni1" pair).
#include <nifti1_io.h>

#include "tests/fuzz/fuzzvolume.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    nifti_set_debug_level(0);  // niftiio would print every refusal to stderr
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    bool gz = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
    lucent::fuzz::removeScratch(gz ? "v.nii" : "v.nii.gz");
    lucent::fuzz::readVolumeInput(data, size, gz ? "v.nii.gz" : "v.nii", "v.img");
    return 0;
}
