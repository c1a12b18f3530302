#include "core/emptyspace.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/gl/gltexture.h"
#include "core/gl/glprogram.h"
#include "core/reference/referencefield.h"
#include "core/scene.h"
#include "core/strutil.h"
#include "core/transferfunction.h"
#include "core/volume.h"

namespace lucent {

BrickRanges computeBrickRanges(const Volume& volume, int brickSize) {
    BrickRanges r;
    r.brickSize = std::max(1, brickSize);
    const glm::ivec3 dims = volume.dims();
    r.bricks = (dims + r.brickSize - 1) / r.brickSize;
    r.range.assign(std::size_t(r.bricks.x) * std::size_t(r.bricks.y) * std::size_t(r.bricks.z),
                   glm::vec2(0.0f));
    // ReferenceField::voxel reads voxels as the texture holds them (NaN -> 0, clamped indices).
    const ReferenceField field(volume);
    const int b = r.brickSize;
    for (int bz = 0; bz < r.bricks.z; ++bz)
        for (int by = 0; by < r.bricks.y; ++by)
            for (int bx = 0; bx < r.bricks.x; ++bx) {
                double lo = INFINITY, hi = -INFINITY;
                for (int k = bz * b - 1; k <= std::min(bz * b + b, dims.z); ++k)
                    for (int j = by * b - 1; j <= std::min(by * b + b, dims.y); ++j)
                        for (int i = bx * b - 1; i <= std::min(bx * b + b, dims.x); ++i) {
                            double v = field.voxel(i, j, k);
                            lo = std::min(lo, v);
                            hi = std::max(hi, v);
                        }
                std::size_t idx = (std::size_t(bz) * std::size_t(r.bricks.y) + std::size_t(by)) *
                                      std::size_t(r.bricks.x) + std::size_t(bx);
                r.range[idx] = glm::vec2(float(volumeValueToTF(volume, lo)),
                                         float(volumeValueToTF(volume, hi)));
            }
    return r;
}

std::vector<std::uint8_t> brickOccupancy(const BrickRanges& ranges, const TransferFunction& tf,
                                         double isoValue, double margin) {
    constexpr int n = TransferFunction::kTableSize;
    // visible[i]: texels 0..i-1 with non-zero opacity, as a prefix count.
    std::vector<int> visible(n + 1, 0);
    for (int i = 0; i < n; ++i)
        visible[i + 1] = visible[i] + (float(tf.sample((i + 0.5) / n).a) > 0.0f ? 1 : 0);
    auto texel = [&](double s) {
        // The lower texel a linear lookup at s reads (clamped to the edge as the sampler).
        double c = std::clamp(s, 0.0, 1.0) * n - 0.5;
        return std::clamp(int(std::floor(c)), 0, n - 1);
    };
    std::vector<std::uint8_t> occupied(ranges.range.size(), 0);
    for (std::size_t k = 0; k < ranges.range.size(); ++k) {
        double lo = double(ranges.range[k].x) - margin, hi = double(ranges.range[k].y) + margin;
        int a = texel(lo), b = std::min(texel(hi) + 1, n - 1);
        bool seen = visible[b + 1] - visible[a] > 0;
        // A ray looking for an iso surface meets it where values reach the iso value.
        bool iso = isoValue >= 0.0 && isoValue <= hi;
        occupied[k] = seen || iso ? 1 : 0;
    }
    return occupied;
}

std::vector<std::uint8_t> emptyDistance(const std::vector<std::uint8_t>& occupied, glm::ivec3 bricks) {
    const std::size_t count = std::size_t(bricks.x) * std::size_t(bricks.y) * std::size_t(bricks.z);
    if (occupied.size() != count)
        throw Error("emptyDistance: " + std::to_string(occupied.size()) + " bricks for a grid of " +
                    formatSize(bricks));
    // A breadth-first search from every occupied brick over the 26 neighbours: its layer k is
    // the shell of Chebyshev distance k.
    std::vector<std::uint8_t> distance(count, 255);
    std::vector<std::size_t> layer, next;
    for (std::size_t k = 0; k < count; ++k)
        if (occupied[k] != 0) {
            distance[k] = 0;
            layer.push_back(k);
        }
    const std::size_t sx = std::size_t(bricks.x), sxy = sx * std::size_t(bricks.y);
    for (int d = 1; d < 255 && !layer.empty(); ++d) {
        next.clear();
        for (std::size_t k : layer) {
            const int x = int(k % sx), y = int((k / sx) % std::size_t(bricks.y)), z = int(k / sxy);
            for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy, nz = z + dz;
                        if (nx < 0 || ny < 0 || nz < 0 || nx >= bricks.x || ny >= bricks.y ||
                            nz >= bricks.z)
                            continue;
                        const std::size_t n = std::size_t(nz) * sxy + std::size_t(ny) * sx + std::size_t(nx);
                        if (distance[n] != 255) continue;
                        distance[n] = std::uint8_t(d);
                        next.push_back(n);
                    }
        }
        layer.swap(next);
    }
    return distance;
}

double interiorEmptyFraction(const std::vector<std::uint8_t>& occupied, glm::ivec3 bricks) {
    if (occupied.size() != std::size_t(bricks.x) * bricks.y * bricks.z)
        throw Error("interiorEmptyFraction: " + std::to_string(occupied.size()) +
                    " bricks for a grid of " + formatSize(bricks));
    auto at = [&](glm::ivec3 c) {
        return occupied[(std::size_t(c.z) * bricks.y + c.y) * bricks.x + c.x] != 0;
    };
    long long span = 0, empty = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        for (int a = 0; a < bricks[u]; ++a)
            for (int b = 0; b < bricks[v]; ++b) {
                int first = -1, last = -1, count = 0;
                for (int k = 0; k < bricks[axis]; ++k) {
                    glm::ivec3 c(0);
                    c[axis] = k;
                    c[u] = a;
                    c[v] = b;
                    if (!at(c)) continue;
                    if (first < 0) first = k;
                    last = k;
                    ++count;
                }
                if (first < 0) continue;
                span += last - first + 1;
                empty += last - first + 1 - count;
            }
    }
    return span > 0 ? double(empty) / double(span) : 0.0;
}

OccupancyCache::OccupancyCache(int brickSize) : brickSize_(std::max(1, brickSize)) {}
OccupancyCache::~OccupancyCache() = default;

void OccupancyCache::update(const std::shared_ptr<const Volume>& volume, const TransferFunction& tf,
                            double isoValue, double margin) {
    if (!ranges_ || volume_.lock() != volume) {
        ranges_ = std::make_unique<BrickRanges>(computeBrickRanges(*volume, brickSize_));
        volume_ = volume;
        texture_.reset();
    }
    if (texture_ && keys_ == tf.keys() && iso_ == isoValue && margin_ == margin) return;
    keys_ = tf.keys();
    iso_ = isoValue;
    margin_ = margin;
    std::vector<std::uint8_t> occupied = brickOccupancy(*ranges_, tf, isoValue, margin);
    interiorEmpty_ = lucent::interiorEmptyFraction(occupied, ranges_->bricks);
    occupied = emptyDistance(occupied, ranges_->bricks);
    if (!texture_) {
        texture_ = std::make_shared<Texture3D>(ranges_->bricks, GL_R8, GL_RED, GL_UNSIGNED_BYTE,
                                               occupied.data());
        texture_->setFilter(GL_NEAREST, GL_NEAREST);
    } else {
        texture_->upload(GL_RED, GL_UNSIGNED_BYTE, occupied.data());
    }
}

bool OccupancyCache::skipEndsOnly(const std::string& mode) const {
    if (mode == "auto") return interiorEmpty_ <= kEndsOnlyInteriorEmpty;
    return mode == "ends";
}

void OccupancyCache::bind(Program& program) const {
    if (!texture_) return;
    program.setUniform("brickSize", float(ranges_->brickSize));
    texture_->bind(15);
}

}  // namespace lucent
