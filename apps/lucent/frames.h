#pragma once
// What `lucent run`, `lucent sweep` and `lucent bench` share about timed frames: which
// processors a frame re-runs, how cameras and lights move between frames, the --vary lists,
// and the statistics of the timings.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lucent {
class Evaluator;
class Network;
class Processor;
class Property;
}  // namespace lucent

namespace lucent::cli {

/// The median; NaN for no values.
double median(std::vector<double> v);
/// The q-quantile (0..1) by linear interpolation between order statistics; NaN for none.
double quantile(std::vector<double> v, double q);

/// What one timed frame evaluates: the processors that feed the sinks (so file writing is
/// not timed), and those a camera move re-runs (each processor owning a camera property;
/// without any camera, everything below the sources).
struct FramePlan {
    std::vector<Processor*> targets;
    std::vector<Processor*> moving;
};
FramePlan planFrames(Network& net, Evaluator& ev);

/// Turns every camera about its center by `degrees` around its up vector. Linked cameras are
/// equal, so each turns once.
void orbitCameras(Network& net, float degrees);
/// Turns every light about the world origin (the volume's centre) by `degrees` around `axis`:
/// a point light's position, a directional light's direction.
void orbitLights(Network& net, float degrees, const glm::vec3& axis);
/// The up vector of the network's first camera, (0, 0, 1) without one.
glm::vec3 firstCameraUp(const Network& net);

/// One --vary list: "processor.property" and its values.
struct Vary {
    std::string path;
    std::vector<std::string> values;
    std::string origin;  // "file:line" for sweep files, empty for the command line
};
/// A problem with a --vary: a usage error on the command line, file:line in a sweep file.
[[noreturn]] void varyError(const Vary& v, const std::string& msg);
/// "a,b,c" or, with a leading '|', "|a|b|c" (for values that contain commas).
std::vector<std::string> splitValues(const std::string& list);
Vary makeVary(const std::string& path, const std::string& list, const std::string& origin);
/// "processor.property=v1,v2,..." from the command line.
Vary parseVaryOption(const std::string& spec);
/// Finds the varied property and checks that it takes every value (varyError otherwise);
/// leaves its value as it was.
Property& checkVary(Network& net, const Vary& v);

}  // namespace lucent::cli
