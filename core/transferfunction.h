#pragma once
// A 1D transfer function: RGBA keys over normalized intensity [0,1], linearly interpolated.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

class Texture1D;

struct TFKey {
    float x = 0.0f;       // normalized intensity in [0,1]
    glm::vec4 rgba{0.0f}; // color and opacity in [0,1]; opacity is per unit sample distance
    bool operator==(const TFKey& o) const = default;
};

class TransferFunction {
public:
    TransferFunction();
    explicit TransferFunction(std::vector<TFKey> keys);
    ~TransferFunction();
    TransferFunction(const TransferFunction& o);
    TransferFunction& operator=(const TransferFunction& o);

    /// Keys sorted by x. Fewer than one key is refused (ValueError).
    const std::vector<TFKey>& keys() const { return keys_; }
    void setKeys(std::vector<TFKey> keys);
    /// Linear interpolation between keys, constant beyond the first and last key.
    glm::dvec4 sample(double x) const;
    bool operator==(const TransferFunction& o) const { return keys_ == o.keys_; }

    /// Lookup table texture (RGBA32F, `resolution` texels covering [0,1] at texel centres),
    /// built on first use with a current GL context and cached until the keys change.
    const Texture1D& texture(int resolution = kTableSize) const;
    /// The lookup table size every shader that classifies uses, so raycasters, shadow rays
    /// and the shadow processors see the same opacities.
    static constexpr int kTableSize = 1024;

private:
    std::vector<TFKey> keys_;
    mutable std::shared_ptr<Texture1D> texture_;
    mutable std::uint64_t textureContext_ = 0;  // GLContext::serial() it was made under
};

/// "x r g b a; x r g b a; ..." with shortest round-trip numbers.
std::string transferFunctionToString(const TransferFunction& tf);
TransferFunction transferFunctionFromString(const std::string& s);
/// readTransferFunction refuses larger files (and anything but a regular file).
constexpr std::uintmax_t kMaxTransferFunctionFileBytes = std::uintmax_t(16) << 20;
/// Reads Lucent ".tf" text files (the string format, '#' comments) and Voreen ".tfi" XML.
/// Errors name the file and line.
TransferFunction readTransferFunction(const std::string& path);

}  // namespace lucent
