#pragma once
// Which pixels of an image a ray caster's pass must cover (docs/performance.md, "Pixels
// whose rays meet no occupied brick"): llvmpipe runs the whole ray-casting shader, masked, for a SIMD
// group of pixels whose rays find nothing (an early return is no branch there), so a pass
// leaves out the pixels whose rays can meet nothing visible. A ScreenCover holds those pixels
// as rows of bands of kBandHeight pixel rows, each band a list of pixel intervals: llvmpipe
// shades blocks of 16 x 16 pixels a scissor rectangle covers whole at full speed, and a
// rectangle cut across them costs its partially covered blocks more than it leaves out.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

/// An axis-aligned box [lo, hi] in the space of the unit box [0,1]^3 (texture space).
struct TextureBox {
    glm::vec3 lo{0.0f};
    glm::vec3 hi{0.0f};
};

/// How far a texture-space position in [0,1]^3 stored in a texel of `format` may lie from
/// the one written (half a unit of its last place, for each coordinate); nothing for formats
/// this does not know.
std::optional<float> positionRounding(unsigned format);

/// The pixels (x0, y0, x1, y1, half-open, GL's rows) of an image of `size` that hold every
/// pixel centre on the projection of `box` under `boxToClip`: the bounds of its projected
/// corners, a pixel wider on each side for their rounding, clamped to the image (x1 >= x0,
/// y1 >= y0). Nothing where a corner lies at or behind the eye's plane (w <= 1e-6, or NaN):
/// the corners' bounds are then no bound of the projection. boxPixelRect and
/// ScreenCover::addBoxes both go through here.
std::optional<glm::ivec4> projectedPixelBounds(const glm::mat4& boxToClip, const TextureBox& box,
                                               glm::ivec2 size);

/// The pixels of disjoint rectangles (x0, y0, x1, y1).
long long pixelCount(const std::vector<glm::ivec4>& rects);

class ScreenCover {
public:
    static constexpr int kBandHeight = 16;
    /// Intervals of a band closer than this merge into one (a scissored draw each).
    static constexpr int kMergeGap = 16;

    ScreenCover() = default;
    explicit ScreenCover(glm::ivec2 size);

    glm::ivec2 size() const { return size_; }
    bool empty() const;

    /// Adds the pixels of the half-open rectangle (x0, y0, x1, y1) (GL's rows, clamped to the
    /// image).
    void addRect(const glm::ivec4& rect);
    /// Adds every pixel whose centre may lie on the projection of one of `boxes`, each grown
    /// by `grow` on every side, under `boxToClip` (a pixel beyond its projected corners'
    /// bounds each way, for their rounding). `grow` covers rays that pass within it of a box
    /// without meeting it: a ray caster's rays run between entry and exit points rounded to
    /// their texture format (positionRounding). False, and nothing added, where a corner
    /// lies at or behind the eye's plane: the corners' bounds are then no bound of the
    /// projection.
    bool addBoxes(const glm::mat4& boxToClip, const std::vector<TextureBox>& boxes,
                  float grow = 0.0f);
    /// Adds the pixels of `other` (same size).
    void unite(const ScreenCover& other);
    /// Keeps only the pixels in the rectangle `rect` (x0, y0, x1, y1).
    void clip(const glm::ivec4& rect);

    /// The covered pixels as disjoint rectangles (x0, y0, x1, y1): per band its intervals, with
    /// the rows of the band that anything covers (a superset of the pixels added: intervals
    /// closer than kMergeGap are one), and bands below each other with the same interval as
    /// one rectangle.
    std::vector<glm::ivec4> rects() const;
    /// The number of pixels of rects().
    long long pixelCount() const;

private:
    struct Band {
        int y0 = 0, y1 = 0;                // the rows covered, [y0, y1); y0 == y1: none
        std::vector<glm::ivec2> intervals;  // [x0, x1), sorted and merged (normalize)
    };
    void add(int x0, int y0, int x1, int y1);
    void normalize(Band& band) const;

    glm::ivec2 size_{0};
    std::vector<Band> bands_;
};

}  // namespace lucent
