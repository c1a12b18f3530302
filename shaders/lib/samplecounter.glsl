// The volume samples a pass takes, as a 64-bit count in two 32-bit words of a shader storage
// buffer at binding SAMPLE_COUNTER_BINDING (default 0), zeroed and read on the C++ side by
// resetCounter64 and readCounter64 (core/gl/glbuffer.h).
#pragma once
#ifndef SAMPLE_COUNTER_BINDING
#define SAMPLE_COUNTER_BINDING 0
#endif

layout(std430, binding = SAMPLE_COUNTER_BINDING) buffer SampleCounter {
    uint samplesLow;
    uint samplesHigh;
};

void countSamples(uint n) {
    uint before = atomicAdd(samplesLow, n);
    if (before + n < before) atomicAdd(samplesHigh, 1u);  // the low word wrapped
}
