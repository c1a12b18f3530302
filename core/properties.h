#pragma once
// The concrete property types.
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "core/light.h"
#include "core/property.h"
#include "core/transferfunction.h"

namespace lucent {

class BoolProperty : public ValueProperty<bool> {
public:
    BoolProperty(std::string id, std::string label, std::string description, bool value,
                 InvalidationLevel level = InvalidationLevel::InvalidResult);
    const char* typeName() const override { return "bool"; }
    std::string toString() const override;
    void fromString(const std::string& s) override;
};

class IntProperty : public ValueProperty<int> {
public:
    IntProperty(std::string id, std::string label, std::string description, int value, int min,
                int max, InvalidationLevel level = InvalidationLevel::InvalidResult);
    const char* typeName() const override { return "int"; }
    std::string toString() const override;
    void fromString(const std::string& s) override;
    std::string constraints() const override;
    int min() const { return min_; }
    int max() const { return max_; }

protected:
    void validate(const int& v) const override;

private:
    int min_, max_;
};

class FloatProperty : public ValueProperty<float> {
public:
    FloatProperty(std::string id, std::string label, std::string description, float value,
                  float min, float max, InvalidationLevel level = InvalidationLevel::InvalidResult);
    const char* typeName() const override { return "float"; }
    std::string toString() const override;
    void fromString(const std::string& s) override;
    std::string constraints() const override;
    float min() const { return min_; }
    float max() const { return max_; }

protected:
    void validate(const float& v) const override;

private:
    float min_, max_;
};

class Vec3Property : public ValueProperty<glm::vec3> {
public:
    Vec3Property(std::string id, std::string label, std::string description, glm::vec3 value,
                 glm::vec3 min, glm::vec3 max,
                 InvalidationLevel level = InvalidationLevel::InvalidResult);
    const char* typeName() const override { return "vec3"; }
    std::string toString() const override;
    void fromString(const std::string& s) override;
    std::string constraints() const override;
    glm::vec3 min() const { return min_; }
    glm::vec3 max() const { return max_; }

protected:
    void validate(const glm::vec3& v) const override;

private:
    glm::vec3 min_, max_;
};

/// RGBA color, each channel in [0,1].
class ColorProperty : public ValueProperty<glm::vec4> {
public:
    ColorProperty(std::string id, std::string label, std::string description, glm::vec4 value,
                  InvalidationLevel level = InvalidationLevel::InvalidResult);
    const char* typeName() const override { return "color"; }
    std::string toString() const override;
    /// "r g b a" in [0,1], "r g b" (alpha 1), or "#rrggbb" / "#rrggbbaa".
    void fromString(const std::string& s) override;
    std::string constraints() const override { return "color: r g b [a] in [0,1] or #rrggbb[aa]"; }

protected:
    void validate(const glm::vec4& v) const override;
};

/// One choice among named options (stored and serialized by key).
class OptionProperty : public ValueProperty<std::string> {
public:
    struct Option {
        std::string key;
        std::string label;
    };
    OptionProperty(std::string id, std::string label, std::string description,
                   std::vector<Option> options, std::string selected,
                   InvalidationLevel level = InvalidationLevel::InvalidResult);
    const char* typeName() const override { return "option"; }
    std::string toString() const override { return get(); }
    void fromString(const std::string& s) override { set(s); }
    std::string constraints() const override;
    const std::vector<Option>& options() const { return options_; }
    int selectedIndex() const;

protected:
    void validate(const std::string& v) const override;

private:
    std::vector<Option> options_;
};

class StringProperty : public ValueProperty<std::string> {
public:
    StringProperty(std::string id, std::string label, std::string description, std::string value,
                   InvalidationLevel level = InvalidationLevel::InvalidResult);
    const char* typeName() const override { return "string"; }
    std::string toString() const override { return get(); }
    void fromString(const std::string& s) override { set(s); }
};

/// A path as written by the user. Input files resolve relative to the network file's folder;
/// output files resolve relative to the network's output directory (`lucent run --output`).
class FileProperty : public ValueProperty<std::string> {
public:
    enum class Mode { Open, Save };
    FileProperty(std::string id, std::string label, std::string description, std::string value,
                 Mode mode, std::string filter = {},
                 InvalidationLevel level = InvalidationLevel::InvalidResult);
    const char* typeName() const override { return "file"; }
    std::string toString() const override { return get(); }
    void fromString(const std::string& s) override { set(s); }
    Mode mode() const { return mode_; }
    /// File-chooser filter, e.g. "Volumes (*.dat *.nrrd *.nhdr *.nii *.nii.gz *.mhd)".
    const std::string& filter() const { return filter_; }
    /// The absolute path, resolved as described above. Empty when the value is empty.
    std::filesystem::path resolved() const;

private:
    Mode mode_;
    std::string filter_;
};

class TransferFunctionProperty : public ValueProperty<TransferFunction> {
public:
    TransferFunctionProperty(std::string id, std::string label, std::string description,
                             TransferFunction value,
                             InvalidationLevel level = InvalidationLevel::InvalidResult);
    const char* typeName() const override { return "transferfunction"; }
    std::string toString() const override;
    void fromString(const std::string& s) override;
    std::string constraints() const override { return "keys 'x r g b a; ...' in [0,1]"; }

protected:
    void validate(const TransferFunction& tf) const override;
};

class CameraProperty : public ValueProperty<Camera> {
public:
    CameraProperty(std::string id, std::string label, std::string description, Camera value,
                   InvalidationLevel level = InvalidationLevel::InvalidResult);
    const char* typeName() const override { return "camera"; }
    std::string toString() const override;
    void fromString(const std::string& s) override;
    std::string constraints() const override;

protected:
    void validate(const Camera& c) const override;
};

class LightProperty : public ValueProperty<Light> {
public:
    LightProperty(std::string id, std::string label, std::string description, Light value,
                  InvalidationLevel level = InvalidationLevel::InvalidParameters);
    const char* typeName() const override { return "light"; }
    std::string toString() const override;
    void fromString(const std::string& s) override;
    std::string constraints() const override;

protected:
    void validate(const Light& l) const override;
};

}  // namespace lucent
