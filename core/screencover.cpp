#include "core/screencover.h"

#include <algorithm>
#include <cmath>

#include <GL/glew.h>

namespace lucent {

ScreenCover::ScreenCover(glm::ivec2 size)
    : size_(glm::max(size, glm::ivec2(0))),
      bands_(std::size_t((size_.y + kBandHeight - 1) / kBandHeight)) {}

bool ScreenCover::empty() const {
    for (const Band& b : bands_)
        if (b.y1 > b.y0 && !b.intervals.empty()) return false;
    return true;
}

void ScreenCover::normalize(Band& band) const {
    auto& v = band.intervals;
    std::sort(v.begin(), v.end(), [](const glm::ivec2& a, const glm::ivec2& b) { return a.x < b.x; });
    std::size_t n = 0;
    for (const glm::ivec2& i : v) {
        if (n > 0 && i.x - v[n - 1].y < kMergeGap) {
            v[n - 1].y = std::max(v[n - 1].y, i.y);
        } else {
            v[n++] = i;
        }
    }
    v.resize(n);
}

void ScreenCover::add(int x0, int y0, int x1, int y1) {
    x0 = std::clamp(x0, 0, size_.x);
    x1 = std::clamp(x1, 0, size_.x);
    y0 = std::clamp(y0, 0, size_.y);
    y1 = std::clamp(y1, 0, size_.y);
    if (x1 <= x0 || y1 <= y0) return;
    for (int k = y0 / kBandHeight; k * kBandHeight < y1; ++k) {
        Band& b = bands_[std::size_t(k)];
        const int a = std::max(y0, k * kBandHeight), e = std::min(y1, (k + 1) * kBandHeight);
        if (b.y1 > b.y0) {
            b.y0 = std::min(b.y0, a);
            b.y1 = std::max(b.y1, e);
        } else {
            b.y0 = a;
            b.y1 = e;
        }
        // Most boxes land in or next to an interval the band already has: widen it in place.
        bool merged = false;
        for (glm::ivec2& i : b.intervals) {
            if (x0 - i.y < kMergeGap && i.x - x1 < kMergeGap) {
                i = glm::ivec2(std::min(i.x, x0), std::max(i.y, x1));
                merged = true;
                break;
            }
        }
        if (!merged) b.intervals.emplace_back(x0, x1);
        if (merged && b.intervals.size() > 1) normalize(b);  // a widened one may reach the next
    }
}

void ScreenCover::addRect(const glm::ivec4& rect) { add(rect[0], rect[1], rect[2], rect[3]); }

std::optional<float> positionRounding(unsigned format) {
    switch (format) {
    case GL_RGBA32F: return 0.5f / float(1 << 23);  // the ulp of [0.5, 1)
    case GL_RGBA16F: return 0.5f / float(1 << 10);
    case GL_RGBA16: return 0.5f / 65535.0f;
    case GL_RGBA8: return 0.5f / 255.0f;
    default: return std::nullopt;
    }
}

std::optional<glm::ivec4> projectedPixelBounds(const glm::mat4& boxToClip, const TextureBox& box,
                                               glm::ivec2 size) {
    // Clip coordinates are affine in the box's: its corners are its lo corner's image plus
    // the images of its edges (4 additions a corner instead of a matrix product).
    const glm::vec4 c0 = boxToClip * glm::vec4(box.lo, 1.0f);
    const glm::vec3 d = box.hi - box.lo;
    const glm::vec4 ex = boxToClip[0] * d.x, ey = boxToClip[1] * d.y, ez = boxToClip[2] * d.z;
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (int i = 0; i < 8; ++i) {
        glm::vec4 c = c0;
        if (i & 1) c += ex;
        if (i & 2) c += ey;
        if (i & 4) c += ez;
        if (!(c.w > 1e-6f)) return std::nullopt;  // NaN too
        const glm::vec2 ndc = glm::vec2(c) / c.w;
        lo = glm::min(lo, ndc);
        hi = glm::max(hi, ndc);
    }
    // NDC [-1, 1] to pixels, a pixel more each way. Clamped before the conversion: a box
    // almost in the eye's plane projects far beyond the image.
    const glm::vec2 s(size);
    const glm::vec2 a = glm::clamp(glm::floor((lo * 0.5f + 0.5f) * s) - 1.0f, glm::vec2(0.0f), s);
    const glm::vec2 b = glm::clamp(glm::ceil((hi * 0.5f + 0.5f) * s) + 1.0f, glm::vec2(0.0f), s);
    const glm::ivec2 x0(a), x1(b);
    return glm::ivec4(x0, glm::max(x1, x0));
}

long long pixelCount(const std::vector<glm::ivec4>& rects) {
    long long n = 0;
    for (const glm::ivec4& r : rects) n += (long long)(r[2] - r[0]) * (r[3] - r[1]);
    return n;
}

bool ScreenCover::addBoxes(const glm::mat4& boxToClip, const std::vector<TextureBox>& boxes,
                           float grow) {
    std::vector<glm::ivec4> found;
    found.reserve(boxes.size());
    for (const TextureBox& box : boxes) {
        const std::optional<glm::ivec4> r =
            projectedPixelBounds(boxToClip, {box.lo - grow, box.hi + grow}, size_);
        if (!r) return false;
        found.push_back(*r);
    }
    for (const glm::ivec4& r : found) addRect(r);
    return true;
}

void ScreenCover::unite(const ScreenCover& other) {
    for (const glm::ivec4& r : other.rects()) addRect(r);
}

void ScreenCover::clip(const glm::ivec4& rect) {
    for (std::size_t k = 0; k < bands_.size(); ++k) {
        Band& b = bands_[k];
        b.y0 = std::max(b.y0, rect[1]);
        b.y1 = std::min(b.y1, rect[3]);
        std::vector<glm::ivec2> kept;
        if (b.y1 > b.y0) {
            for (const glm::ivec2& i : b.intervals) {
                const glm::ivec2 c(std::max(i.x, rect[0]), std::min(i.y, rect[2]));
                if (c.y > c.x) kept.push_back(c);
            }
        }
        b.intervals = std::move(kept);
        if (b.intervals.empty()) b.y0 = b.y1 = 0;
    }
}

std::vector<glm::ivec4> ScreenCover::rects() const {
    std::vector<glm::ivec4> out;
    // The rectangles of the band above that may still grow downwards: those ending at the
    // band's top row.
    std::vector<std::size_t> open, next;
    for (const Band& b0 : bands_) {
        Band b = b0;
        next.clear();
        if (b.y1 > b.y0) {
            normalize(b);
            for (const glm::ivec2& i : b.intervals) {
                bool grown = false;
                for (std::size_t o : open) {
                    glm::ivec4& r = out[o];
                    if (r[0] == i.x && r[2] == i.y && r[3] == b.y0) {
                        r[3] = b.y1;
                        next.push_back(o);
                        grown = true;
                        break;
                    }
                }
                if (!grown) {
                    out.emplace_back(i.x, b.y0, i.y, b.y1);
                    next.push_back(out.size() - 1);
                }
            }
        }
        open.swap(next);
    }
    return out;
}

long long ScreenCover::pixelCount() const { return lucent::pixelCount(rects()); }

}  // namespace lucent
