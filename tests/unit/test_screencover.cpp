// ScreenCover (core/screencover.h) and occupiedCover (core/emptyspace.h): the pixels a ray
// caster's pass must cover, on the CPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "core/emptyspace.h"
#include "core/error.h"
#include "core/screencover.h"

using namespace lucent;

namespace {

bool inRects(const std::vector<glm::ivec4>& rects, int x, int y) {
    return std::any_of(rects.begin(), rects.end(), [&](const glm::ivec4& r) {
        return x >= r[0] && x < r[2] && y >= r[1] && y < r[3];
    });
}

/// Where the line o + t d (t >= 0) meets the box, in double: the slab test.
bool hits(const glm::dvec3& o, const glm::dvec3& d, const TextureBox& b) {
    double t0 = 0.0, t1 = 1e300;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0) {
            if (o[k] < b.lo[k] || o[k] > b.hi[k]) return false;
            continue;
        }
        double a = (double(b.lo[k]) - o[k]) / d[k], e = (double(b.hi[k]) - o[k]) / d[k];
        if (a > e) std::swap(a, e);
        t0 = std::max(t0, a);
        t1 = std::min(t1, e);
    }
    return t0 <= t1;
}

/// A camera looking at the unit box: texture space to clip space, as EntryExitPoints makes it.
glm::mat4 boxToClip(glm::vec3 eye, float fovy, glm::ivec2 size) {
    const glm::mat4 proj = glm::perspective(glm::radians(fovy), float(size.x) / float(size.y), 0.1f, 20.0f);
    return proj * glm::lookAt(eye, glm::vec3(0.5f), glm::vec3(0.0f, 1.0f, 0.0f));
}

}  // namespace

// Intervals of a band merge where they lie closer than kMergeGap; rows of bands with the same
// interval are one rectangle; the rows of a band are those anything covers.
TEST(ScreenCover, RectsAreBandsOfMergedIntervals) {
    ScreenCover c({100, 70});
    EXPECT_TRUE(c.empty());
    c.addRect({10, 3, 20, 40});   // bands 0-2, rows 3-39
    c.addRect({30, 5, 40, 12});   // band 0, 10 pixels right of it: merged
    c.addRect({70, 20, 80, 30});  // band 1, 50 pixels right: apart
    // Band 1 holds two intervals over the rows anything covers there (16-31); its left one
    // goes on down through band 2.
    EXPECT_EQ(c.rects(), (std::vector<glm::ivec4>{{10, 3, 40, 16}, {10, 16, 20, 40}, {70, 16, 80, 32}}));
    EXPECT_EQ(c.pixelCount(), 30LL * 13 + 10LL * 24 + 10LL * 16);
    EXPECT_FALSE(c.empty());

    // Clamped to the image, clipped to a rectangle, united.
    ScreenCover d({100, 70});
    d.addRect({-5, 60, 500, 90});
    EXPECT_EQ(d.rects(), (std::vector<glm::ivec4>{{0, 60, 100, 70}}));
    d.clip({50, 0, 60, 65});
    EXPECT_EQ(d.rects(), (std::vector<glm::ivec4>{{50, 60, 60, 65}}));
    ScreenCover u = c;
    u.unite(d);
    EXPECT_EQ(u.pixelCount(), c.pixelCount() + 50);
    d.clip({0, 0, 10, 10});
    EXPECT_TRUE(d.empty());
    EXPECT_EQ(d.pixelCount(), 0);
}

// A rectangle alone is one rectangle again, however many bands it spans: the pass over
// boxPixelRect's rectangle stays one draw.
TEST(ScreenCover, OneRectangleStaysOne) {
    ScreenCover c({512, 512});
    c.addRect({37, 41, 455, 397});
    EXPECT_EQ(c.rects(), (std::vector<glm::ivec4>{{37, 41, 455, 397}}));
    EXPECT_EQ(c.pixelCount(), (455LL - 37) * (397 - 41));
}

// Every pixel whose centre's ray meets one of the boxes is covered (the projection's bounds
// with a pixel each way); far from the boxes nothing is.
TEST(ScreenCover, BoxesCoverEveryPixelWhoseRayMeetsThem) {
    const glm::ivec2 size(96, 80);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<TextureBox> boxes;
    for (int k = 0; k < 12; ++k) {
        glm::vec3 lo(u(rng), u(rng), u(rng));
        lo *= 0.8f;
        boxes.push_back({lo, lo + glm::vec3(0.02f + 0.15f * u(rng))});
    }
    for (const glm::vec3 eye : {glm::vec3(0.9f, 1.4f, 2.6f), glm::vec3(-1.5f, 0.3f, 0.6f),
                                glm::vec3(0.5f, 0.5f, 1.6f)}) {
        const glm::mat4 m = boxToClip(eye, 45.0f, size);
        ScreenCover c(size);
        ASSERT_TRUE(c.addBoxes(m, boxes));
        const std::vector<glm::ivec4> rects = c.rects();
        const glm::dmat4 inv = glm::inverse(glm::dmat4(m));
        int met = 0, outside = 0;
        for (int y = 0; y < size.y; ++y)
            for (int x = 0; x < size.x; ++x) {
                const glm::dvec2 ndc = (glm::dvec2(x, y) + 0.5) / glm::dvec2(size) * 2.0 - 1.0;
                glm::dvec4 n = inv * glm::dvec4(ndc, -1.0, 1.0), f = inv * glm::dvec4(ndc, 1.0, 1.0);
                const glm::dvec3 o = glm::dvec3(n) / n.w, d = glm::dvec3(f) / f.w - o;
                const bool hit = std::any_of(boxes.begin(), boxes.end(),
                                             [&](const TextureBox& b) { return hits(o, d, b); });
                if (hit) {
                    ++met;
                    EXPECT_TRUE(inRects(rects, x, y)) << "pixel " << x << ", " << y;
                }
                if (!inRects(rects, x, y)) ++outside;
            }
        EXPECT_GT(met, 100);
        EXPECT_GT(outside, 0) << "the cover is the whole image: it tests nothing";
    }
}

// Rays that pass a box within `grow` are covered too: a ray caster's rays run between entry
// and exit points rounded to their texels, off the pixel's exact ray. Seen from close up, a
// ray that passes a little beside the box misses it by more than the pixel of margin and is
// covered only with the box grown.
TEST(ScreenCover, GrownBoxesCoverTheRaysThatPassNear) {
    const glm::ivec2 size(64, 64);
    const glm::vec3 eye(0.5f, 0.5f, 0.75f);  // 0.15 in front of the box's face at z = 0.6
    const glm::mat4 m = boxToClip(eye, 40.0f, size);
    // A pixel there is 0.0017 wide, the margin of a pixel less than the growth.
    const TextureBox box{glm::vec3(0.47f, 0.48f, 0.5f), glm::vec3(0.52f, 0.53f, 0.6f)};
    const float grow = 4e-3f;
    ScreenCover tight(size), grown(size);
    ASSERT_TRUE(tight.addBoxes(m, {box}));
    ASSERT_TRUE(grown.addBoxes(m, {box}, grow));
    const glm::dmat4 inv = glm::inverse(glm::dmat4(m));
    const TextureBox near{box.lo - grow, box.hi + grow};
    int missedByTight = 0;
    for (int y = 0; y < size.y; ++y)
        for (int x = 0; x < size.x; ++x) {
            const glm::dvec2 ndc = (glm::dvec2(x, y) + 0.5) / glm::dvec2(size) * 2.0 - 1.0;
            glm::dvec4 n = inv * glm::dvec4(ndc, -1.0, 1.0), f = inv * glm::dvec4(ndc, 1.0, 1.0);
            const glm::dvec3 o = glm::dvec3(n) / n.w, d = glm::dvec3(f) / f.w - o;
            if (!hits(o, d, near)) continue;
            EXPECT_TRUE(inRects(grown.rects(), x, y)) << "pixel " << x << ", " << y;
            missedByTight += !inRects(tight.rects(), x, y);
        }
    EXPECT_GT(missedByTight, 0) << "the grown box covers nothing the box does not: it tests nothing";
    // The rounding of the entry points' formats: half a unit of the last place in [0.5, 1).
    EXPECT_FLOAT_EQ(*positionRounding(0x805B /* GL_RGBA16 */), 0.5f / 65535.0f);
    EXPECT_FLOAT_EQ(*positionRounding(0x881A /* GL_RGBA16F */), 0.5f / 1024.0f);
    EXPECT_FLOAT_EQ(*positionRounding(0x8814 /* GL_RGBA32F */), 0.5f / 8388608.0f);
    EXPECT_FALSE(positionRounding(0x8229 /* GL_R8 */).has_value());
}

// A box corner at or behind the eye's plane: the corners' bounds bound nothing, so no cover
// (the Raycaster then draws boxPixelRect's rectangle, or everything).
TEST(ScreenCover, NoCoverWhereABoxReachesBehindTheEye) {
    const glm::mat4 m = boxToClip(glm::vec3(0.5f, 0.5f, 0.9f), 60.0f, {32, 32});
    ScreenCover c({32, 32});
    EXPECT_FALSE(c.addBoxes(m, {{glm::vec3(0.4f), glm::vec3(0.6f)}, {glm::vec3(0.0f), glm::vec3(1.0f)}}));
    EXPECT_TRUE(c.empty());
    EXPECT_TRUE(c.addBoxes(m, {{glm::vec3(0.4f), glm::vec3(0.6f)}}));
    EXPECT_FALSE(c.empty());
}

// The cover of an occupied ball of bricks: only the cells at its boundary, and every ray from
// outside that meets an occupied brick meets one of them.
TEST(ScreenCover, OccupiedCoverIsTheBoundaryOfTheOccupiedBricks) {
    const glm::ivec3 bricks(40, 36, 32);
    const glm::ivec3 dims(158, 142, 128);  // bricks of 4, the last ones partial
    std::vector<std::uint8_t> occupied(std::size_t(bricks.x * bricks.y * bricks.z), 0);
    std::vector<TextureBox> brickBoxes;
    std::vector<std::uint8_t> cells(std::size_t(20 * 18 * 16), 0);
    for (int z = 0; z < bricks.z; ++z)
        for (int y = 0; y < bricks.y; ++y)
            for (int x = 0; x < bricks.x; ++x) {
                const glm::vec3 c = glm::vec3(x, y, z) - glm::vec3(19.5f, 17.0f, 15.5f);
                const bool in = glm::length(c) < 14.0f || (x == 1 && y == 34 && z == 2);
                occupied[std::size_t(x + bricks.x * (y + bricks.y * z))] = in;
                if (!in) continue;
                cells[std::size_t(x / 2 + 20 * (y / 2 + 18 * (z / 2)))] = 1;
                const glm::vec3 lo = glm::vec3(x, y, z) * 4.0f / glm::vec3(dims);
                brickBoxes.push_back({lo, glm::min(lo + 4.0f / glm::vec3(dims), glm::vec3(1.0f))});
            }
    const std::vector<TextureBox> cover = occupiedCover(occupied, bricks, 4, dims, 2);
    ASSERT_FALSE(cover.empty());
    // Cells of 2^3 bricks: the ball's boundary, not its inside.
    const auto occupiedCells = std::size_t(std::count(cells.begin(), cells.end(), 1));
    EXPECT_LT(cover.size(), occupiedCells * 7 / 10);
    for (const TextureBox& b : cover) {
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(b.lo, glm::vec3(0.0f))));
        EXPECT_TRUE(glm::all(glm::lessThanEqual(b.hi, glm::vec3(1.0f))));
    }
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int met = 0;
    for (int k = 0; k < 3000; ++k) {
        // From a point outside the volume toward one inside it.
        glm::dvec3 o(u(rng), u(rng), u(rng));
        o[k % 3] = k % 2 ? -0.5 : 1.5;
        const glm::dvec3 d = glm::dvec3(u(rng), u(rng), u(rng)) - o;
        if (!std::any_of(brickBoxes.begin(), brickBoxes.end(),
                         [&](const TextureBox& b) { return hits(o, d, b); }))
            continue;
        ++met;
        EXPECT_TRUE(std::any_of(cover.begin(), cover.end(), [&](const TextureBox& b) { return hits(o, d, b); }))
            << "ray " << k;
    }
    EXPECT_GT(met, 500);
    EXPECT_THROW(occupiedCover(occupied, bricks + 1, 4, dims), Error);
    EXPECT_THROW(occupiedCover(occupied, bricks, 4, dims, 0), Error);
}
