#!/usr/bin/python3
"""Resamples a NIfTI volume to other dimensions (trilinear, VTK's vtkImageReslice), keeping
its first and last voxel centres (so its box to within a voxel) and its voxel type: e.g. the Colin27 MRI (181x217x181) to 256^3, the size
of issue #10's head CT, for scripts/floor_compare.py and scripts/vtk_compare.py --volume.
Needs Debian's python3-vtk9 (/usr/bin/python3).

usage: scripts/resample_nifti.py IN.nii[.gz] OUT.nii[.gz] NX NY NZ
"""
import sys


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__.strip())
    src, dst = sys.argv[1], sys.argv[2]
    try:
        dims = [int(v) for v in sys.argv[3:6]]
    except ValueError:
        sys.exit(f"resample_nifti: dimensions must be integers, not {' '.join(sys.argv[3:6])}")
    if not all(2 <= d <= 2048 for d in dims):
        sys.exit(f"resample_nifti: dimensions {dims} outside [2, 2048]")
    import vtk
    reader = vtk.vtkNIFTIImageReader()
    reader.SetFileName(src)
    reader.Update()
    image = reader.GetOutput()
    old = image.GetDimensions()
    if min(old) < 1 or image.GetNumberOfPoints() == 0:
        sys.exit(f"resample_nifti: could not read {src}")
    spacing = image.GetSpacing()
    # The first and last voxel centres stay where they are: the new spacing divides their
    # distance into one step fewer than the new count.
    resample = vtk.vtkImageReslice()
    resample.SetInputConnection(reader.GetOutputPort())
    resample.SetInterpolationModeToLinear()
    resample.SetOutputOrigin(image.GetOrigin())
    resample.SetOutputSpacing([spacing[a] * (old[a] - 1) / (dims[a] - 1) if old[a] > 1 else spacing[a]
                               for a in range(3)])
    resample.SetOutputExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
    resample.Update()
    out = resample.GetOutput()
    got = out.GetDimensions()
    if list(got) != dims:
        sys.exit(f"resample_nifti: got {got} instead of {dims}")
    writer = vtk.vtkNIFTIImageWriter()
    writer.SetFileName(dst)
    writer.SetInputData(out)
    writer.Write()
    print(f"{src} {old[0]}x{old[1]}x{old[2]} -> {dst} {got[0]}x{got[1]}x{got[2]}, "
          f"spacing {', '.join(f'{s:.4f}' for s in out.GetSpacing())}")


if __name__ == "__main__":
    main()
