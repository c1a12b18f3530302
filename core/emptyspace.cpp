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

namespace {

/// Bricks in a grid of `bricks`, and the flat index of brick (x, y, z), x fastest: the order
/// of BrickRanges::range, of occupancy lists and of the occupancy texture's texels.
std::size_t brickCount(glm::ivec3 bricks) {
    return std::size_t(bricks.x) * std::size_t(bricks.y) * std::size_t(bricks.z);
}
std::size_t brickIndex(glm::ivec3 bricks, int x, int y, int z) {
    return (std::size_t(z) * std::size_t(bricks.y) + std::size_t(y)) * std::size_t(bricks.x) + std::size_t(x);
}

}  // namespace

BrickRanges computeBrickRanges(const Volume& volume, int brickSize) {
    BrickRanges r;
    r.brickSize = std::max(1, brickSize);
    const glm::ivec3 dims = volume.dims();
    r.bricks = (dims + r.brickSize - 1) / r.brickSize;
    const int b = r.brickSize;
    // Min and max over each brick and its one-voxel apron (indices clamped to the volume, as
    // the texture's edge clamp reads them), one axis at a time, a slice of voxels at a time:
    // every voxel is read once per brick layer whose window holds it (at most 3 times), and
    // the memory is two slices. ReferenceField::voxel reads voxels as the texture holds them
    // (NaN -> 0).
    const ReferenceField field(volume);
    auto window = [&](int brick, int n) {  // the voxels along one axis that brick reads
        return glm::ivec2(std::max(brick * b - 1, 0), std::min(brick * b + b, n - 1));
    };
    const std::size_t nx = std::size_t(r.bricks.x), ny = std::size_t(dims.y), by = std::size_t(r.bricks.y);
    r.range.assign(nx * by * std::size_t(r.bricks.z), glm::vec2(0.0f));
    std::vector<double> row(std::size_t(dims.x));
    std::vector<glm::dvec2> alongX(nx * ny), layer(nx * by);
    auto widen = [](glm::dvec2& m, glm::dvec2 v) { m = glm::dvec2(std::min(m.x, v.x), std::max(m.y, v.y)); };
    for (int bz = 0; bz < r.bricks.z; ++bz) {
        std::fill(layer.begin(), layer.end(), glm::dvec2(INFINITY, -INFINITY));
        const glm::ivec2 wz = window(bz, dims.z);
        for (int z = wz.x; z <= wz.y; ++z) {
            for (int y = 0; y < dims.y; ++y) {  // along x
                for (int x = 0; x < dims.x; ++x) row[std::size_t(x)] = field.voxel(x, y, z);
                for (int bx = 0; bx < r.bricks.x; ++bx) {
                    const glm::ivec2 w = window(bx, dims.x);
                    glm::dvec2 m(INFINITY, -INFINITY);
                    for (int x = w.x; x <= w.y; ++x) widen(m, glm::dvec2(row[std::size_t(x)]));
                    alongX[std::size_t(y) * nx + std::size_t(bx)] = m;
                }
            }
            for (int bY = 0; bY < r.bricks.y; ++bY) {  // along y, into the brick layer
                const glm::ivec2 w = window(bY, dims.y);
                for (std::size_t bx = 0; bx < nx; ++bx)
                    for (int y = w.x; y <= w.y; ++y)
                        widen(layer[std::size_t(bY) * nx + bx], alongX[std::size_t(y) * nx + bx]);
            }
        }
        for (std::size_t k = 0; k < layer.size(); ++k)
            r.range[std::size_t(bz) * by * nx + k] = glm::vec2(float(volumeValueToTF(volume, layer[k].x)),
                                                               float(volumeValueToTF(volume, layer[k].y)));
    }
    return r;
}

BrickRanges coarsenBrickRanges(const BrickRanges& fine) {
    BrickRanges r;
    r.brickSize = 2 * fine.brickSize;
    r.bricks = (fine.bricks + 1) / 2;
    r.range.assign(brickCount(r.bricks), glm::vec2(INFINITY, -INFINITY));
    for (int z = 0; z < fine.bricks.z; ++z)
        for (int y = 0; y < fine.bricks.y; ++y)
            for (int x = 0; x < fine.bricks.x; ++x) {
                const glm::vec2 f = fine.range[brickIndex(fine.bricks, x, y, z)];
                glm::vec2& c = r.range[brickIndex(r.bricks, x / 2, y / 2, z / 2)];
                c = glm::vec2(std::min(c.x, f.x), std::max(c.y, f.y));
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
    const std::size_t count = brickCount(bricks);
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
                        const std::size_t n = brickIndex(bricks, nx, ny, nz);
                        if (distance[n] != 255) continue;
                        distance[n] = std::uint8_t(d);
                        next.push_back(n);
                    }
        }
        layer.swap(next);
    }
    return distance;
}

std::vector<std::uint8_t> octantDistances(const std::vector<std::uint8_t>& occupied, glm::ivec3 bricks) {
    const std::size_t count = brickCount(bricks);
    if (occupied.size() != count)
        throw Error("octantDistances: " + std::to_string(occupied.size()) + " bricks for a grid of " +
                    formatSize(bricks));
    std::vector<std::uint8_t> texels(8 * count, 0);
    // The texel byte of brick (x, y, z) for the octant of signs (sx, sy, sz), 1 for minus.
    const auto at = [&](int x, int y, int z, int sx, int sy, int sz) -> std::uint8_t& {
        return texels[8 * brickIndex(bricks, x, y, z) + std::size_t(4 * sx + sy + 2 * sz)];
    };
    for (int octant = 0; octant < 8; ++octant) {
        const int sx = octant & 1, sy = (octant >> 1) & 1, sz = octant >> 2;
        const glm::ivec3 step(sx ? -1 : 1, sy ? -1 : 1, sz ? -1 : 1);
        // The cube of edge d at c is c and the 7 cubes of edge d - 1 at c's neighbours c + j
        // in the octant (j in {0,1}^3 times the signs, j != 0): d(c) = 1 + min d(c + j) for
        // an empty c. The sweep runs against the octant, so that the neighbours come first.
        const auto coordinate = [](int k, int n, int s) { return s < 0 ? k : n - 1 - k; };
        for (int kz = 0; kz < bricks.z; ++kz)
            for (int ky = 0; ky < bricks.y; ++ky)
                for (int kx = 0; kx < bricks.x; ++kx) {
                    const int x = coordinate(kx, bricks.x, step.x), y = coordinate(ky, bricks.y, step.y),
                              z = coordinate(kz, bricks.z, step.z);
                    if (occupied[brickIndex(bricks, x, y, z)] != 0) continue;  // 0 already
                    int d = 255;
                    for (int j = 1; j < 8; ++j) {
                        const int nx = x + (j & 1) * step.x, ny = y + ((j >> 1) & 1) * step.y,
                                  nz = z + (j >> 2) * step.z;
                        if (nx < 0 || ny < 0 || nz < 0 || nx >= bricks.x || ny >= bricks.y || nz >= bricks.z)
                            continue;  // beyond the grid: empty, as far as the cap
                        d = std::min(d, int(at(nx, ny, nz, sx, sy, sz)) + 1);
                    }
                    at(x, y, z, sx, sy, sz) = std::uint8_t(std::min(d, 255));
                }
    }
    return texels;
}

std::vector<std::uint8_t> octantTexels(const std::vector<std::uint8_t>& distances,
                                       const std::vector<std::uint8_t>& masks) {
    if (distances.size() != 8 * masks.size())
        throw Error("octantTexels: " + std::to_string(distances.size()) + " octant distances for " +
                    std::to_string(masks.size()) + " bricks");
    std::vector<std::uint8_t> texels(distances.size());
    for (std::size_t k = 0; k < masks.size(); ++k) {
        // Occupied bricks have distance 0 for every octant (and empty ones none).
        const bool occupied = distances[8 * k] == 0;
        const std::uint8_t low = masks[k] & 15u, high = std::uint8_t(masks[k] >> 4);
        for (std::size_t j = 0; j < 8; ++j)
            texels[8 * k + j] = occupied ? ((j & 2) ? high : low)
                                         : std::uint8_t(127 + std::min<int>(distances[8 * k + j], 128));
    }
    return texels;
}

std::vector<std::uint8_t> subBrickMasks(const std::vector<std::uint8_t>& subOccupied,
                                        glm::ivec3 subBricks, glm::ivec3 bricks) {
    if (subOccupied.size() != brickCount(subBricks) || (subBricks + 1) / 2 != bricks)
        throw Error("subBrickMasks: " + std::to_string(subOccupied.size()) + " sub-bricks for a grid of " +
                    formatSize(subBricks) + " under " + formatSize(bricks));
    std::vector<std::uint8_t> masks(brickCount(bricks), 0);
    for (int z = 0; z < subBricks.z; ++z)
        for (int y = 0; y < subBricks.y; ++y)
            for (int x = 0; x < subBricks.x; ++x) {
                if (!subOccupied[brickIndex(subBricks, x, y, z)]) continue;
                masks[brickIndex(bricks, x / 2, y / 2, z / 2)] |=
                    std::uint8_t(1u << ((x & 1) + 2 * (y & 1) + 4 * (z & 1)));
            }
    return masks;
}

double interiorEmptyFraction(const std::vector<std::uint8_t>& occupied, glm::ivec3 bricks) {
    if (occupied.size() != brickCount(bricks))
        throw Error("interiorEmptyFraction: " + std::to_string(occupied.size()) +
                    " bricks for a grid of " + formatSize(bricks));
    auto at = [&](glm::ivec3 c) {
        return occupied[brickIndex(bricks, c.x, c.y, c.z)] != 0;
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

std::vector<TextureBox> occupiedCover(const std::vector<std::uint8_t>& occupied, glm::ivec3 bricks,
                                      int brickSize, glm::ivec3 dims, int cellBricks) {
    if (occupied.size() != brickCount(bricks))
        throw Error("occupiedCover: " + std::to_string(occupied.size()) + " bricks for a grid of " +
                    formatSize(bricks));
    if (cellBricks < 1 || brickSize < 1)
        throw Error("occupiedCover: cells of " + std::to_string(cellBricks) + " bricks of " +
                    std::to_string(brickSize) + " voxels");
    const glm::ivec3 cells = (bricks + cellBricks - 1) / cellBricks;
    std::vector<std::uint8_t> full(brickCount(cells), 0);
    for (int z = 0; z < bricks.z; ++z)
        for (int y = 0; y < bricks.y; ++y)
            for (int x = 0; x < bricks.x; ++x)
                if (occupied[brickIndex(bricks, x, y, z)])
                    full[brickIndex(cells, x / cellBricks, y / cellBricks, z / cellBricks)] = 1;
    const auto at = [&](int x, int y, int z) {
        return x >= 0 && y >= 0 && z >= 0 && x < cells.x && y < cells.y && z < cells.z &&
               full[brickIndex(cells, x, y, z)] != 0;
    };
    const glm::vec3 cellExtent = glm::vec3(float(cellBricks * brickSize)) / glm::vec3(dims);
    std::vector<TextureBox> boxes;
    for (int z = 0; z < cells.z; ++z)
        for (int y = 0; y < cells.y; ++y)
            for (int x = 0; x < cells.x; ++x) {
                if (!at(x, y, z)) continue;
                bool inside = true;  // every 26-neighbour holds an occupied brick
                for (int k = -1; k <= 1 && inside; ++k)
                    for (int j = -1; j <= 1 && inside; ++j)
                        for (int i = -1; i <= 1 && inside; ++i)
                            inside = at(x + i, y + j, z + k);
                if (inside) continue;
                const glm::vec3 c{float(x), float(y), float(z)};
                boxes.push_back({glm::clamp(c * cellExtent, 0.0f, 1.0f),
                                 glm::clamp((c + 1.0f) * cellExtent, 0.0f, 1.0f)});
            }
    return boxes;
}

OccupancyCache::OccupancyCache(int brickSize, bool octants)
    : brickSize_(std::max(1, brickSize)), octants_(octants) {}
OccupancyCache::~OccupancyCache() = default;

void OccupancyCache::update(const std::shared_ptr<const Volume>& volume, const TransferFunction& tf,
                            double isoValue, double margin) {
    if (!ranges_ || volume_.lock() != volume) {
        if (brickSize_ % 2 == 0) {
            subRanges_ = std::make_unique<BrickRanges>(computeBrickRanges(*volume, brickSize_ / 2));
            ranges_ = std::make_unique<BrickRanges>(coarsenBrickRanges(*subRanges_));
        } else {
            subRanges_.reset();
            ranges_ = std::make_unique<BrickRanges>(computeBrickRanges(*volume, brickSize_));
        }
        volume_ = volume;
        texture_.reset();
    }
    if (texture_ && keys_ == tf.keys() && iso_ == isoValue && margin_ == margin) return;
    keys_ = tf.keys();
    iso_ = isoValue;
    margin_ = margin;
    const std::vector<std::uint8_t> occupied = brickOccupancy(*ranges_, tf, isoValue, margin);
    interiorEmpty_ = lucent::interiorEmptyFraction(occupied, ranges_->bricks);
    cover_ = occupiedCover(occupied, ranges_->bricks, ranges_->brickSize, volume->dims());
    coverReady_ = cover_.size() <= kMaxCoverBoxes;
    if (!coverReady_) cover_.clear();
    std::vector<std::uint8_t> masks(occupied.size(), 0xff);
    if (subRanges_)
        masks = subBrickMasks(brickOccupancy(*subRanges_, tf, isoValue, margin), subRanges_->bricks,
                              ranges_->bricks);
    glm::ivec3 size = ranges_->bricks;
    GLenum internal = GL_RG8, format = GL_RG;
    std::vector<std::uint8_t> texels;
    if (octants_) {
        // Two RGBA8 texels per brick along x (octantTexels).
        texels = octantTexels(octantDistances(occupied, ranges_->bricks), masks);
        size.x *= 2;
        internal = GL_RGBA8;
        format = GL_RGBA;
    } else {
        const std::vector<std::uint8_t> distance = emptyDistance(occupied, ranges_->bricks);
        texels.resize(2 * occupied.size());
        for (std::size_t k = 0; k < occupied.size(); ++k) {
            texels[2 * k] = distance[k];
            texels[2 * k + 1] = masks[k];
        }
    }
    if (!texture_) {
        texture_ = std::make_shared<Texture3D>(size, internal, format, GL_UNSIGNED_BYTE, texels.data());
        texture_->setFilter(GL_NEAREST, GL_NEAREST);
    } else {
        texture_->upload(format, GL_UNSIGNED_BYTE, texels.data());
    }
}

bool OccupancyCache::skipEndsOnly(const std::string& mode) const {
    if (mode == "auto") return interiorEmpty_ <= kEndsOnlyInteriorEmpty;
    return mode == "ends";
}

void OccupancyCache::bind(Program& program) const {
    if (!texture_) return;
    program.setUniform("brickSize", float(ranges_->brickSize));
    texture_->bind(octants_ ? 14 : 15);
}

}  // namespace lucent
