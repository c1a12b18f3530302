#include "core/properties.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "core/network.h"
#include "core/strutil.h"

namespace lucent {

namespace {
std::string rangeText(float a, float b) {
    return "[" + formatFloat(a) + ", " + formatFloat(b) + "]";
}
}  // namespace

// ---- bool
BoolProperty::BoolProperty(std::string id, std::string label, std::string description, bool value,
                           InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), value, level) {}
std::string BoolProperty::toString() const { return get() ? "true" : "false"; }
void BoolProperty::fromString(const std::string& s) { set(parseBool(s, what())); }

// ---- int
IntProperty::IntProperty(std::string id, std::string label, std::string description, int value,
                         int min, int max, InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), value, level),
      min_(min), max_(max) {
    validate(value);
}
std::string IntProperty::toString() const { return std::to_string(get()); }
void IntProperty::fromString(const std::string& s) {
    long long v = parseInt(s, what());
    if (v < min_ || v > max_) {
        throw ValueError(what() + ": " + trim(s) + " is out of range [" + std::to_string(min_) +
                         ", " + std::to_string(max_) + "]");
    }
    set(static_cast<int>(v));
}
std::string IntProperty::constraints() const {
    return "int in [" + std::to_string(min_) + ", " + std::to_string(max_) + "]";
}
void IntProperty::validate(const int& v) const {
    if (v < min_ || v > max_) {
        throw ValueError(what() + ": " + std::to_string(v) + " is out of range [" +
                         std::to_string(min_) + ", " + std::to_string(max_) + "]");
    }
}

// ---- float
FloatProperty::FloatProperty(std::string id, std::string label, std::string description,
                             float value, float min, float max, InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), value, level),
      min_(min), max_(max) {
    validate(value);
}
std::string FloatProperty::toString() const { return formatFloat(get()); }
void FloatProperty::fromString(const std::string& s) { set(parseFloat(s, what())); }
std::string FloatProperty::constraints() const { return "float in " + rangeText(min_, max_); }
void FloatProperty::validate(const float& v) const {
    if (!std::isfinite(v)) throw ValueError(what() + ": value is not finite");
    if (v < min_ || v > max_) {
        throw ValueError(what() + ": " + formatFloat(v) + " is out of range " +
                         rangeText(min_, max_));
    }
}

// ---- vec3
Vec3Property::Vec3Property(std::string id, std::string label, std::string description,
                           glm::vec3 value, glm::vec3 min, glm::vec3 max, InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), value, level),
      min_(min), max_(max) {
    validate(value);
}
std::string Vec3Property::toString() const { return formatVec(get()); }
void Vec3Property::fromString(const std::string& s) { set(parseVec3(s, what())); }
std::string Vec3Property::constraints() const {
    return "vec3 'x y z' in [" + formatVec(min_) + "] .. [" + formatVec(max_) + "]";
}
void Vec3Property::validate(const glm::vec3& v) const {
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(v[i])) throw ValueError(what() + ": value is not finite");
        if (v[i] < min_[i] || v[i] > max_[i]) {
            throw ValueError(what() + ": " + formatVec(v) + " is out of range; allowed " +
                             constraints());
        }
    }
}

// ---- color
ColorProperty::ColorProperty(std::string id, std::string label, std::string description,
                             glm::vec4 value, InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), value, level) {
    validate(value);
}
std::string ColorProperty::toString() const { return formatVec(get()); }
void ColorProperty::fromString(const std::string& raw) {
    std::string s = trim(raw);
    if (!s.empty() && s[0] == '#') {
        if (s.size() != 7 && s.size() != 9) throw ValueError(what() + ": '" + s + "' is not #rrggbb[aa]");
        glm::vec4 c(1.0f);
        for (std::size_t i = 0; i * 2 + 1 < s.size(); ++i) {
            std::string hex = s.substr(1 + i * 2, 2);
            // Two hex digits exactly: strtol alone would also take " f", "+f" and "-1".
            if (!std::isxdigit(static_cast<unsigned char>(hex[0])) ||
                !std::isxdigit(static_cast<unsigned char>(hex[1])))
                throw ValueError(what() + ": '" + s + "' is not #rrggbb[aa]");
            long v = std::strtol(hex.c_str(), nullptr, 16);
            c[static_cast<int>(i)] = static_cast<float>(v) / 255.0f;
        }
        set(c);
        return;
    }
    auto v = parseFloatList(s, what());
    if (v.size() == 3) set(glm::vec4(v[0], v[1], v[2], 1.0f));
    else if (v.size() == 4) set(glm::vec4(v[0], v[1], v[2], v[3]));
    else throw ValueError(what() + ": expected 'r g b [a]' or #rrggbb[aa], got '" + s + "'");
}
void ColorProperty::validate(const glm::vec4& v) const {
    for (int i = 0; i < 4; ++i) {
        if (!std::isfinite(v[i]) || v[i] < 0.0f || v[i] > 1.0f) {
            throw ValueError(what() + ": " + formatVec(v) + " has a channel outside [0,1]");
        }
    }
}

// ---- option
OptionProperty::OptionProperty(std::string id, std::string label, std::string description,
                               std::vector<Option> options, std::string selected,
                               InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), selected, level),
      options_(std::move(options)) {
    validate(selected);
}
std::string OptionProperty::constraints() const {
    std::vector<std::string> keys;
    for (auto& o : options_) keys.push_back(o.key);
    return "one of: " + join(keys, ", ");
}
int OptionProperty::selectedIndex() const {
    for (std::size_t i = 0; i < options_.size(); ++i)
        if (options_[i].key == get()) return static_cast<int>(i);
    return -1;
}
void OptionProperty::validate(const std::string& v) const {
    for (auto& o : options_)
        if (o.key == v) return;
    throw ValueError(what() + ": unknown option '" + v + "' (" + constraints() + ")");
}

// ---- string
StringProperty::StringProperty(std::string id, std::string label, std::string description,
                               std::string value, InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), std::move(value),
                    level) {}

// ---- file
FileProperty::FileProperty(std::string id, std::string label, std::string description,
                           std::string value, Mode mode, std::string filter,
                           InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), std::move(value),
                    level),
      mode_(mode), filter_(std::move(filter)) {}

std::filesystem::path FileProperty::resolved() const {
    if (get().empty()) return {};
    std::filesystem::path p(get());
    if (p.is_absolute()) return p.lexically_normal();
    std::filesystem::path base;
    if (auto* proc = processor(); proc && proc->network()) {
        base = mode_ == Mode::Open ? proc->network()->baseDirectory()
                                   : proc->network()->outputDirectory();
    }
    if (base.empty()) base = std::filesystem::current_path();
    return std::filesystem::absolute(base / p).lexically_normal();
}

// ---- transfer function
TransferFunctionProperty::TransferFunctionProperty(std::string id, std::string label,
                                                   std::string description,
                                                   TransferFunction value,
                                                   InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), std::move(value),
                    level) {}
std::string TransferFunctionProperty::toString() const { return transferFunctionToString(get()); }
void TransferFunctionProperty::fromString(const std::string& s) {
    // Only parse errors get this property's name here; set() names it itself.
    TransferFunction v;
    try {
        v = transferFunctionFromString(s);
    } catch (const ValueError& e) {
        throw ValueError(what() + ": " + e.what());
    }
    set(v);
}
void TransferFunctionProperty::validate(const TransferFunction& tf) const {
    if (tf.keys().empty()) throw ValueError(what() + ": a transfer function needs at least one key");
}

// ---- camera
CameraProperty::CameraProperty(std::string id, std::string label, std::string description,
                               Camera value, InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), value, level) {
    validate(value);
}
std::string CameraProperty::toString() const { return cameraToString(get()); }
void CameraProperty::fromString(const std::string& s) {
    // Only parse errors get this property's name here; set() names it itself.
    Camera v;
    try {
        v = cameraFromString(s, get());
    } catch (const ValueError& e) {
        throw ValueError(what() + ": " + e.what());
    }
    set(v);
}
std::string CameraProperty::constraints() const {
    return "'eye=x y z;center=x y z;up=x y z;fovy=deg;projection=perspective|orthographic;"
           "orthoHeight=h' (keys optional)";
}
void CameraProperty::validate(const Camera& c) const {
    glm::vec3 dir = c.center - c.eye;
    if (glm::length(dir) <= 0.0f) throw ValueError(what() + ": eye and center coincide");
    if (glm::length(glm::cross(dir, c.up)) <= 1e-6f * glm::length(dir) * glm::length(c.up))
        throw ValueError(what() + ": up is parallel to the view direction (or zero)");
    if (!(c.fovy > 0.0f && c.fovy < 180.0f))
        throw ValueError(what() + ": fovy " + formatFloat(c.fovy) + " is outside (0, 180)");
    if (!(c.orthoHeight > 0.0f))
        throw ValueError(what() + ": orthoHeight must be positive");
}

// ---- light
LightProperty::LightProperty(std::string id, std::string label, std::string description,
                             Light value, InvalidationLevel level)
    : ValueProperty(std::move(id), std::move(label), std::move(description), value, level) {
    validate(value);
}
std::string LightProperty::toString() const { return lightToString(get()); }
void LightProperty::fromString(const std::string& s) {
    // Only parse errors get this property's name here; set() names it itself.
    Light v;
    try {
        v = lightFromString(s, get());
    } catch (const ValueError& e) {
        throw ValueError(what() + ": " + e.what());
    }
    set(v);
}
std::string LightProperty::constraints() const {
    return "'type=point|directional;position=x y z;ambient=r g b;diffuse=r g b;specular=r g b;"
           "attenuation=c l q' (keys optional)";
}
void LightProperty::validate(const Light& l) const {
    auto a = l.attenuation;
    if (a.x < 0.0f || a.y < 0.0f || a.z < 0.0f)
        throw ValueError(what() + ": attenuation coefficients must not be negative");
    if (a.x == 0.0f && a.y == 0.0f && a.z == 0.0f)
        throw ValueError(what() + ": attenuation coefficients are all zero (1/(c + l d + q d^2) "
                                  "would divide by zero); use 1 0 0 for no attenuation");
    if (l.type == Light::Type::Directional && glm::length(l.position) == 0.0f)
        throw ValueError(what() + ": a directional light needs a non-zero direction");
    for (int i = 0; i < 3; ++i) {
        if (l.ambient[i] < 0.0f || l.diffuse[i] < 0.0f || l.specular[i] < 0.0f)
            throw ValueError(what() + ": light colors must not be negative");
    }
}

}  // namespace lucent
