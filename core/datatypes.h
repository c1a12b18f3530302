#pragma once
// Port data types provided by core. Plugins add their own by specializing PortTraits.
#include "core/port.h"
#include "core/rendertarget.h"
#include "core/transferfunction.h"
#include "core/volume.h"

namespace lucent {

template <> struct PortTraits<Volume> {
    static constexpr const char* name = "Volume";
    static constexpr const char* color = "#4c9be8";
};
template <> struct PortTraits<RenderTarget> {
    static constexpr const char* name = "RenderTarget";
    static constexpr const char* color = "#e8a33c";
};
template <> struct PortTraits<TransferFunction> {
    static constexpr const char* name = "TransferFunction";
    static constexpr const char* color = "#9b59b6";
};

}  // namespace lucent
