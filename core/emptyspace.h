#pragma once
// Empty-space skipping (docs/performance.md): per brick of the volume the range of
// transfer-function coordinates its samples can take, and per transfer function which bricks
// hold anything visible. A ray caster jumps over the others without changing a pixel.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/screencover.h"
#include "core/transferfunction.h"

namespace lucent {

class Program;
class Texture3D;
class Volume;

/// Voxels per brick edge unless a processor asks for others: 4 (8 until the brick test's
/// uniforms were read once per ray; docs/performance.md, what was tried).
inline constexpr int kDefaultBrickSize = 4;

/// The TF-coordinate range of every brick of `brickSize`^3 voxels, with a one-voxel apron
/// on each side: a trilinear sample anywhere in brick b reads only voxels of b and its apron,
/// so its value lies in the brick's range (voxels as the GPU texture holds them: non-finite
/// float voxels count as 0).
struct BrickRanges {
    int brickSize = kDefaultBrickSize;
    glm::ivec3 bricks{0};               // ceil(dims / brickSize)
    std::vector<glm::vec2> range;       // (min, max) TF coordinate, x fastest
};
BrickRanges computeBrickRanges(const Volume& volume, int brickSize = kDefaultBrickSize);

/// The ranges of the bricks twice as large (2 x 2 x 2 of `fine`'s bricks each, fewer at the far
/// edges): the same as computeBrickRanges(volume, 2 fine.brickSize), whose aprons the fine
/// bricks' aprons cover exactly, without reading the voxels again.
BrickRanges coarsenBrickRanges(const BrickRanges& fine);

/// Per brick 1 where the transfer function's lookup table (TransferFunction::kTableSize
/// texels at their centres, linearly interpolated as the shaders read it) has a non-zero
/// opacity anywhere the brick's range reaches (widened by `margin` against rounding), else 0.
/// `isoValue` >= 0 also marks bricks whose maximum reaches it: a ray tracer's iso hit can lie
/// in transparent space.
std::vector<std::uint8_t> brickOccupancy(const BrickRanges& ranges, const TransferFunction& tf,
                                         double isoValue = -1.0, double margin = 1e-4);

/// Per brick of an occupancy grid (x fastest) 0 where it is occupied, else its Chebyshev
/// distance in bricks to the nearest occupied brick, capped at 255 (255 everywhere when none
/// is): an empty brick of distance d is the centre of (2d - 1)^3 empty bricks, which a ray
/// jumps over at once (lib/emptyspace.glsl, emptyRegion). This is what the occupancy texture
/// holds.
std::vector<std::uint8_t> emptyDistance(const std::vector<std::uint8_t>& occupied, glm::ivec3 bricks);

/// Per brick of an occupancy grid and per octant of directions the brick's anisotropic
/// Chebyshev distance (Deakin and Knackstedt 2020): the edge d of the largest cube of empty
/// bricks that has the brick in its corner and reaches into that octant from it, 0 for an
/// occupied brick, capped at 255; bricks beyond the grid count as empty. A ray moving into the
/// octant stays in the cube until it leaves by one of the cube's far faces, all ahead of it:
/// in front of an object the cube reaches further than the centred one of emptyDistance.
/// 8 bytes per brick, at 8 k + 4 sx + sy + 2 sz for brick k (x fastest) and the octant of
/// signs (sx, sy, sz), 1 for minus: the octant texture's order (octantTexels).
std::vector<std::uint8_t> octantDistances(const std::vector<std::uint8_t>& occupied, glm::ivec3 bricks);

/// The octant texture that the Raycaster's brick jumps read (lib/emptyspace.glsl,
/// octantCell, for skipEmptyEnds and emptyOctant): an RGBA8 grid of (2 bricks.x, bricks.y, bricks.z) texels, brick (x, y, z) at
/// texels 2x (the octants of +x) and 2x + 1 (-x), whose channels are the octants of +y+z,
/// -y+z, +y-z and -y-z. An empty brick's byte is 127 + its octant distance (capped at 128).
/// An occupied brick's distances are all 0, so its bytes hold its sub-brick bits instead
/// (subBrickMasks), in every channel: the low four bits in x and y, the high four in z and w,
/// each below 16. One fetch gives a ray both.
std::vector<std::uint8_t> octantTexels(const std::vector<std::uint8_t>& distances,
                                       const std::vector<std::uint8_t>& masks);

/// Per brick of `bricks` (x fastest) the occupancy of its 2 x 2 x 2 sub-bricks, one bit each
/// (bit x + 2y + 4z set where occupied; sub-bricks beyond `subBricks`, past the volume's far
/// edge, stay 0: lib/emptyspace.glsl clamps every point to the last voxel, whose sub-brick
/// exists). `subOccupied` is the brickOccupancy of the sub-bricks.
std::vector<std::uint8_t> subBrickMasks(const std::vector<std::uint8_t>& subOccupied,
                                        glm::ivec3 subBricks, glm::ivec3 bricks);

/// How much empty space lies inside the occupied part of the volume, view-independently: over
/// every row of bricks along x, y and z, the empty bricks between the row's first and last
/// occupied brick, as a fraction of the bricks from the first to the last (0 where no brick
/// is occupied). A ray caster that skips only the empty bricks before the first and after
/// the last occupied one (SKIP_ENDS) samples about this fraction of its samples for nothing.
double interiorEmptyFraction(const std::vector<std::uint8_t>& occupied, glm::ivec3 bricks);

/// Boxes (texture space) that every ray meeting an occupied brick also meets, where the ray
/// comes from outside the occupied region (from an eye outside it, or along parallel lines):
/// the cells of cellBricks^3 bricks that hold an occupied brick and have a 26-neighbour that
/// holds none, or lie on the grid's border. A ray from outside that reaches an occupied brick
/// crosses the region's boundary in such a cell, so the cells inside need no box. A ray caster
/// leaves out the pixels off their projection (ScreenCover::addBoxes). Each box is the whole
/// cell, clamped to [0,1]^3; `dims` are the volume's voxels.
std::vector<TextureBox> occupiedCover(const std::vector<std::uint8_t>& occupied, glm::ivec3 bricks,
                                      int brickSize, glm::ivec3 dims, int cellBricks = 2);
/// OccupancyCache keeps no cover beyond this many boxes (scattered occupancy, where the
/// projection costs the CPU more than it leaves out).
inline constexpr std::size_t kMaxCoverBoxes = 1 << 15;

/// emptySpaceMode auto skips at the rays' ends only up to this interiorEmptyFraction: beyond
/// it the samples in the empty bricks inside cost more than the test at every sample. On
/// the MRI with ever more of its inside made transparent the Phong frames crossed over at
/// 0.22 (ends 2.5 % faster at 0.18, bricks 7 % faster at 0.27; docs/performance.md).
inline constexpr double kEndsOnlyInteriorEmpty = 0.2;

/// What a processor that skips empty space keeps (lib/emptyspace.glsl, define SKIP_EMPTY):
/// the ranges of its volume's bricks and of their sub-bricks of half the edge (made once per
/// volume), and the RG8 occupancy texture, per brick its emptyDistance (r) and its
/// subBrickMasks (g), re-made only when the transfer function's keys or the iso value change
/// (a camera or light move re-uses it). A brick size of 1 has no sub-bricks (g: all set).
/// With `octants` it holds the octant texture (octantTexels, 8 bytes per brick) in place of
/// the RG8 one, for shaders whose jumps all read it (SKIP_OCTANTS: emptyOctant, emptyAhead,
/// skipEmptyEnds; the Raycaster and the RayTracer). Needs a current GL context.
class OccupancyCache {
public:
    explicit OccupancyCache(int brickSize = kDefaultBrickSize, bool octants = false);
    ~OccupancyCache();
    /// Brings the occupancy up to date for this volume, transfer function, iso value and
    /// margin (brickOccupancy's: widen it where samples read values less exactly than the
    /// volume texture holds them).
    void update(const std::shared_ptr<const Volume>& volume, const TransferFunction& tf,
                double isoValue = -1.0, double margin = 1e-4);
    /// Binds the occupancy to unit 15 (the octant texture to unit 14) and sets `brickSize`, as
    /// lib/emptyspace.glsl reads them.
    void bind(Program& program) const;
    /// Whether this cache makes the octant texture (the constructor's choice; define
    /// SKIP_OCTANTS) instead of the RG8 occupancy.
    bool octants() const { return octants_; }
    bool ready() const { return texture_ != nullptr; }
    /// interiorEmptyFraction of the current occupancy.
    double interiorEmptyFraction() const { return interiorEmpty_; }
    /// Whether a processor with emptySpaceMode `mode` (ends | bricks | auto) skips at the
    /// rays' ends only (SKIP_ENDS) for the current occupancy.
    bool skipEndsOnly(const std::string& mode) const;
    /// occupiedCover of the current occupancy, nothing where it would take more than
    /// kMaxCoverBoxes boxes (coverReady false).
    const std::vector<TextureBox>& cover() const { return cover_; }
    bool coverReady() const { return texture_ != nullptr && coverReady_; }

private:
    int brickSize_;
    std::weak_ptr<const Volume> volume_;
    std::unique_ptr<BrickRanges> ranges_;
    std::unique_ptr<BrickRanges> subRanges_;  // half the brick edge (even brick sizes)
    bool octants_;                       // texture_ is the octant texture, not the RG8 one
    std::shared_ptr<Texture3D> texture_;
    std::vector<TFKey> keys_;
    double iso_ = -1.0;
    double margin_ = 0.0;
    double interiorEmpty_ = 0.0;
    std::vector<TextureBox> cover_;
    bool coverReady_ = false;
};

}  // namespace lucent
