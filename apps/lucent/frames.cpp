#include "apps/lucent/frames.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "apps/lucent/cli.h"
#include "core/error.h"
#include "core/evaluator.h"
#include "core/network.h"
#include "core/properties.h"
#include "core/strutil.h"

namespace lucent::cli {

double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    double pos = std::clamp(q, 0.0, 1.0) * double(v.size() - 1);
    std::size_t i = std::size_t(std::floor(pos));
    if (i + 1 >= v.size()) return v.back();
    double w = pos - double(i);
    return v[i] * (1.0 - w) + v[i + 1] * w;
}

FramePlan planFrames(Network& net, Evaluator& ev) {
    FramePlan plan;
    for (auto* s : ev.sinks())
        for (auto* in : s->inports())
            if (auto* out = in->connectedOutport())
                if (std::find(plan.targets.begin(), plan.targets.end(), out->processor()) ==
                    plan.targets.end())
                    plan.targets.push_back(out->processor());
    for (auto& p : net.processors())
        for (auto* prop : p->properties())
            if (dynamic_cast<CameraProperty*>(prop)) {
                plan.moving.push_back(p.get());
                break;
            }
    if (plan.moving.empty())
        for (auto* p : ev.schedule(plan.targets))
            if (!p->inports().empty()) plan.moving.push_back(p);
    return plan;
}

void orbitCameras(Network& net, float degrees) {
    std::vector<std::pair<CameraProperty*, Camera>> next;
    for (auto& p : net.processors())
        for (auto* prop : p->properties())
            if (auto* cam = dynamic_cast<CameraProperty*>(prop)) {
                Camera c = cam->get();
                c.orbit(degrees);
                next.emplace_back(cam, c);
            }
    for (auto& [cam, c] : next) cam->set(c);
}

void orbitLights(Network& net, float degrees, const glm::vec3& axis) {
    glm::mat4 rot = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::normalize(axis));
    std::vector<std::pair<LightProperty*, Light>> next;
    for (auto& p : net.processors())
        for (auto* prop : p->properties())
            if (auto* lp = dynamic_cast<LightProperty*>(prop)) {
                Light l = lp->get();
                l.position = glm::vec3(rot * glm::vec4(l.position, 0.0f));
                next.emplace_back(lp, l);
            }
    for (auto& [lp, l] : next) lp->set(l);
}

glm::vec3 firstCameraUp(const Network& net) {
    for (auto& p : net.processors())
        for (auto* prop : p->properties())
            if (auto* cam = dynamic_cast<CameraProperty*>(prop)) return cam->get().up;
    return {0.0f, 0.0f, 1.0f};
}

void varyError(const Vary& v, const std::string& msg) {
    if (v.origin.empty()) throw UsageError("--vary: " + msg);
    throw Error(v.origin + ": " + msg);
}

std::vector<std::string> splitValues(const std::string& list) {
    char sep = ',';
    std::string body = list;
    if (!body.empty() && body.front() == '|') {
        sep = '|';
        body.erase(0, 1);
    }
    std::vector<std::string> out;
    for (auto& part : split(body, sep)) out.push_back(trim(part));
    return out;
}

Vary makeVary(const std::string& path, const std::string& list, const std::string& origin) {
    Vary v{trim(path), splitValues(list), origin};
    if (v.path.empty()) varyError(v, "empty property name before '='");
    if (trim(list).empty() || trim(list) == "|") varyError(v, "'" + v.path + "' has no values");
    for (auto& val : v.values)
        if (val.empty())
            varyError(v, "'" + v.path + "=" + list + "' has an empty value (separate values by ',' "
                         "or start with '|' to separate them by '|')");
    return v;
}

Vary parseVaryOption(const std::string& spec) {
    auto eq = spec.find('=');
    if (eq == std::string::npos)
        throw UsageError("--vary '" + spec + "': expected processor.property=value1,value2,...");
    return makeVary(spec.substr(0, eq), spec.substr(eq + 1), {});
}

Property& checkVary(Network& net, const Vary& v) {
    Property* prop = nullptr;
    try {
        prop = &net.findProperty(v.path);
    } catch (const Error& e) {
        varyError(v, e.what());
    }
    std::string saved = prop->toString();
    for (auto& val : v.values) {
        try {
            prop->fromString(val);
        } catch (const ValueError& e) {
            varyError(v, std::string(e.what()) + " (allowed: " + prop->constraints() + ")");
        }
    }
    prop->fromString(saved);
    return *prop;
}

}  // namespace lucent::cli
