// NIfTI-1 (.nii, .nii.gz) through niftiio: the header comes from nifti_image_read(path, 0)
// and is validated first; the voxel data is then read by our own raw/gzip helpers at
// iname_offset, so a short file reports expected vs found bytes and the data is allocated once
// (niftiio would allocate its own copy). Types: uint8, int16, uint16, float32 as stored;
// int8 -> int16 (exact); uint32/int32/float64 -> float32 (nearest). A non-trivial
// scl_slope/scl_inter (slope not 0 and not (1, 0)) converts to float32: v * slope + inter.
// Spacing is |pixdim[1..3]| (1 where it is 0 or not finite); orientation (qform/sform) is not
// applied.
#include <cmath>

#include <nifti1_io.h>

#include "core/io/readerutil.h"

namespace lucent::io {

namespace {

struct NiftiFree {
    void operator()(nifti_image* n) const { nifti_image_free(n); }
};

DiskType niftiType(const Where& w, int datatype) {
    switch (datatype) {
        case DT_UINT8: return DiskType::UInt8;
        case DT_INT8: return DiskType::Int8;
        case DT_INT16: return DiskType::Int16;
        case DT_UINT16: return DiskType::UInt16;
        case DT_INT32: return DiskType::Int32;
        case DT_UINT32: return DiskType::UInt32;
        case DT_FLOAT32: return DiskType::Float32;
        case DT_FLOAT64: return DiskType::Float64;
        default: break;
    }
    fail(w, std::string("unsupported datatype ") + std::to_string(datatype) + " (" +
                nifti_datatype_string(datatype) + "); supported: UINT8, INT8, INT16, UINT16, INT32, UINT32, "
                "FLOAT32, FLOAT64");
}

template <class T>
void applyScale(const T* src, float* dst, std::size_t n, double slope, double inter) {
    for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<float>(static_cast<double>(src[i]) * slope + inter);
}

}  // namespace

std::shared_ptr<Volume> readNifti(const std::string& path, const VolumeReadOptions& opts) {
    std::unique_ptr<nifti_image, NiftiFree> nim(nifti_image_read(path.c_str(), 0));
    if (!nim) fail(path, "not a readable NIfTI-1 file (header missing, short or invalid)");

    Where dimW(path, 0, "dim");
    int ndim = nim->dim[0];
    if (ndim < 3 || ndim > 7) fail(dimW, "dim[0] = " + std::to_string(ndim) + " not supported (3)");
    for (int d = 4; d <= ndim; ++d)
        if (nim->dim[d] != 1)
            fail(dimW, "dim[" + std::to_string(d) + "] = " + std::to_string(nim->dim[d]) +
                           ": only single 3-D volumes are supported");
    std::vector<long long> dims = {nim->dim[1], nim->dim[2], nim->dim[3]};

    DiskType type = niftiType(Where(path, 0, "datatype"), nim->datatype);

    glm::vec3 spacing(1.0f);
    for (int a = 0; a < 3; ++a) {
        float s = std::fabs(nim->pixdim[a + 1]);
        if (s > 0.0f && std::isfinite(s)) spacing[a] = s;
    }

    double slope = nim->scl_slope, inter = nim->scl_inter;
    bool scaled = std::isfinite(slope) && std::isfinite(inter) && slope != 0.0 && !(slope == 1.0 && inter == 0.0);
    if (scaled) checkedVolumeBytes(dimW, dims, sizeof(float), opts.maxBytes);

    if (!nim->iname) fail(path, "NIfTI header names no image file");
    const std::string dataFile = nim->iname;
    const bool gz = nifti_is_gzfile(nim->iname) != 0;
    if (nim->iname_offset < 0) fail(Where(path, 0, "vox_offset"), "negative data offset");
    const auto offset = static_cast<std::uint64_t>(nim->iname_offset);
    // nifti_image::byteorder is 1 (LSB_FIRST) or 2 (MSB_FIRST); the macros are private to niftiio.
    const bool little = nim->byteorder != 2;

    auto vol = loadVolume(
        dimW, dims, type, little, spacing, opts.maxBytes,
        [&](std::size_t bytes) {
            // The gzip stream holds the header and the data: both must inflate from it.
            if (gz) checkCompressedCapacity(path, dataFile, 0, bytes + offset < offset ? ~std::uint64_t(0) : bytes + offset);
            else checkRaw(path, dataFile, offset, bytes);
        },
        [&](void* dst, std::size_t bytes) {
            // The gzip stream covers header and data alike; skip the header inside it.
            if (gz) readGzip(path, dataFile, 0, offset, bytes, dst);
            else readRaw(path, dataFile, offset, bytes, dst);
        });
    if (!scaled) return vol;

    auto out = std::make_shared<Volume>(vol->dims(), VoxelType::Float32, spacing);
    out->setSource(path);
    std::size_t n = vol->voxelCount();
    float* dst = out->as<float>();
    switch (vol->type()) {
        case VoxelType::UInt8: applyScale(vol->as<std::uint8_t>(), dst, n, slope, inter); break;
        case VoxelType::UInt16: applyScale(vol->as<std::uint16_t>(), dst, n, slope, inter); break;
        case VoxelType::Int16: applyScale(vol->as<std::int16_t>(), dst, n, slope, inter); break;
        case VoxelType::Float32: applyScale(vol->as<float>(), dst, n, slope, inter); break;
    }
    return out;
}

}  // namespace lucent::io
