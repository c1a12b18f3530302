#include "core/light.h"

#include "core/error.h"
#include "core/strutil.h"

namespace lucent {

std::string lightToString(const Light& l) {
    return std::string("type=") + (l.type == Light::Type::Point ? "point" : "directional") +
           ";position=" + formatVec(l.position) + ";ambient=" + formatVec(l.ambient) +
           ";diffuse=" + formatVec(l.diffuse) + ";specular=" + formatVec(l.specular) +
           ";attenuation=" + formatVec(l.attenuation);
}

Light lightFromString(const std::string& s, const Light& base) {
    Light l = base;
    auto kv = parseKeyValues(
        s, {"type", "position", "ambient", "diffuse", "specular", "attenuation"}, "light");
    for (auto& [k, v] : kv) {
        if (k == "type") {
            if (v == "point") l.type = Light::Type::Point;
            else if (v == "directional") l.type = Light::Type::Directional;
            else throw ValueError("light type: '" + v + "' (allowed: point, directional)");
        } else if (k == "position") l.position = parseVec3(v, "light position");
        else if (k == "ambient") l.ambient = parseVec3(v, "light ambient");
        else if (k == "diffuse") l.diffuse = parseVec3(v, "light diffuse");
        else if (k == "specular") l.specular = parseVec3(v, "light specular");
        else if (k == "attenuation") l.attenuation = parseVec3(v, "light attenuation");
    }
    return l;
}

}  // namespace lucent
