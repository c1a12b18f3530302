#include "core/adaptiveresolution.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace lucent {

AdaptiveResolution::AdaptiveResolution(double budgetMs, double minScale)
    : budgetMs_(budgetMs), minScale_(minScale) {
    if (!(budgetMs > 0.0) || !std::isfinite(budgetMs))
        throw ValueError("interactive frame budget " + std::to_string(budgetMs) +
                         " ms is not a positive time");
    if (!(minScale >= kStep && minScale <= 1.0))
        throw ValueError("interactive minimum scale " + std::to_string(minScale) +
                         " is outside [1/16, 1]");
    minScale_ = std::ceil(minScale / kStep - 1e-9) * kStep;
}

double AdaptiveResolution::update(double frameMs, double renderedAt) {
    if (!(frameMs >= 0.0) || !std::isfinite(frameMs)) return scale_;  // no usable measurement
    if (!(renderedAt > 0.0 && renderedAt <= 1.0)) return scale_;
    if (frameMs > 0.85 * budgetMs_ && frameMs <= 1.15 * budgetMs_) {
        scale_ = std::clamp(std::round(renderedAt / kStep) * kStep, minScale_, 1.0);
        return scale_;
    }
    // Time ~ pixels ~ s^2: the scale that would take the budget exactly.
    const double ideal = frameMs > 0.0 ? renderedAt * std::sqrt(budgetMs_ / frameMs) : 1.0;
    const double stepped = std::floor(ideal / kStep + 1e-9) * kStep;
    scale_ = std::clamp(stepped, minScale_, 1.0);
    return scale_;
}

}  // namespace lucent
