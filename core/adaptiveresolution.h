#pragma once
// Interactive quality: while the user drags the camera, frames render at a fraction of the
// image size, chosen so that a frame stays within a time budget; when the drag ends, the
// final frame renders at full size (Evaluator::setImageScale). A frame's time is taken to
// grow with its pixel count, which holds for ray casting (docs/performance.md).
namespace lucent {

class AdaptiveResolution {
public:
    /// budgetMs: the frame time to stay within while interacting; minScale: the smallest
    /// fraction of the image's width and height to drop to.
    explicit AdaptiveResolution(double budgetMs = 100.0, double minScale = 0.25);

    /// The scale for the next interactive frame, a multiple of kStep in [minScale, 1].
    double scale() const { return scale_; }
    double budgetMs() const { return budgetMs_; }
    double minScale() const { return minScale_; }

    /// A frame at scale `renderedAt` took frameMs: moves scale() to the largest step whose
    /// predicted time, frameMs (s / renderedAt)^2, stays within the budget. A frame within
    /// 15 % of the budget keeps its scale (no flicker between two sizes). Returns the new
    /// scale. Without renderedAt, the frame rendered at scale().
    double update(double frameMs, double renderedAt);
    double update(double frameMs) { return update(frameMs, scale_); }

    static constexpr double kStep = 1.0 / 16.0;

private:
    double budgetMs_;
    double minScale_;
    double scale_ = 1.0;
};

}  // namespace lucent
