// libFuzzer target: the mhd volume reader (core/io/mhdreader.cpp). The input is the
// header, optionally followed by "@@DATA@@\n" and the contents of the data file v.raw.
#include "tests/fuzz/fuzzvolume.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    lucent::fuzz::readVolumeInput(data, size, "v.mhd", "v.raw");
    return 0;
}
