#!/usr/bin/env python3
"""Renders the MRI of networks/mri-phong.xml with Lucent and with VTK's fastest CPU mapper
(vtkFixedPointVolumeRayCastMapper: precomputed, quantised normals and space leaping) at the
same volume, transfer function, light, camera, sample distance and image size, and prints
the frame-time ratio per mode with both images and their difference.

Run it with Debian's python3-vtk9 under Xvfb (VTK's render window needs an X display):

    apt-get install -y python3-vtk9 xvfb
    xvfb-run -a -s "-screen 0 1024x1024x24" /usr/bin/python3 scripts/vtk_compare.py

Modes: unshaded DVR and Blinn-Phong DVR (Lucent with central differences per sample, and
with precomputed gradients as VTK's precomputed normals, in float16 and in 8 bits as VTK's
quantised ones, both lit exactly; then with VTK's own approximations too: 8-bit normals,
light and viewer at infinity). Shadows: VTK 9.1 (Debian 12) has no volumetric
shadows, so that row quotes the frame time of Lucent's cached shadow volume alone.
Rounds alternate VTK's frames of every mode with a Lucent bench of every mode, so both see
the same load. Both sides time the same views: from the network's camera, one untimed frame
and then three timed ones, the camera turned by 10° before each; a round's time is their
median, and the table takes the median over the rounds.

--volume FILE renders an 8-bit NIfTI volume of the same head in place of the networks'
MRI on both sides (scripts/resample_nifti.py makes the 256^3 one of issue #10's figures).

usage: scripts/vtk_compare.py [--lucent build/bin/lucent] [--size 512] [--rounds 5]
                              [--out out/vtk-compare] [--markdown FILE] [--volume FILE]
"""
import argparse
import os
import statistics
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import benchlib

ROOT = benchlib.ROOT
NETWORK = os.path.join(ROOT, "networks", "mri-phong.xml")
SHADOWED = os.path.join(ROOT, "networks", "shadows-volume.xml")
PRECOMPUTED = os.path.join(ROOT, "networks", "mri-precomputed.xml")
SAMPLING_RATE = 2.0  # samples per voxel: sample distance 0.5 voxel


def network_settings(path):
    """TF keys, camera, light and material of the network's Raycaster."""
    root = ET.parse(path).getroot()
    props = {}
    for proc in root.iter("Processor"):
        for p in proc.iter("Property"):
            props[proc.get("name") + "." + p.get("id")] = p.get("value")
    keys = [[float(v) for v in k.split()] for k in props["tf.keys"].split(";") if k.strip()]
    cam = dict(kv.split("=") for kv in props["eep.camera"].split(";"))
    light = dict(kv.split("=") for kv in props["raycaster.light"].split(";"))
    return {
        "keys": keys,
        "eye": [float(v) for v in cam["eye"].split()],
        "center": [float(v) for v in cam["center"].split()],
        "up": [float(v) for v in cam["up"].split()],
        "fovy": float(cam.get("fovy", "30")),
        "light": [float(v) for v in light["position"].split()],
        "ambient": float(light.get("ambient", "0.3 0.3 0.3").split()[0]),
        "diffuse": float(light.get("diffuse", "1 1 1").split()[0]),
        "specular": float(light.get("specular", "1 1 1").split()[0]),
        "ks": float(props.get("raycaster.ks", "1")),
        "shininess": float(props.get("raycaster.shininess", "20")),
        "background": [float(v) for v in props.get("raycaster.background", "0 0 0 1").split()][:3],
        "file": props["source.file"],
    }


class VtkScene:
    """The same scene in VTK. Lucent's world is the volume's box scaled so that its longest
    side spans 2 (centre at 0); VTK's is the image data's, in millimetres, voxel centres at
    origin + i spacing. A Lucent point p maps to origin - spacing / 2 + (p + half) * s with
    s = max extent / 2 and half the box's half size in Lucent units."""

    def __init__(self, settings, size):
        import vtk
        self.vtk = vtk
        reader = vtk.vtkNIFTIImageReader()
        reader.SetFileName(settings["file"])
        reader.Update()
        image = reader.GetOutput()
        dims = image.GetDimensions()
        spacing = image.GetSpacing()
        origin = image.GetOrigin()
        extent = [d * sp for d, sp in zip(dims, spacing)]
        self.scale = max(extent) / 2.0
        half = [e / max(extent) for e in extent]
        self.to_vtk = lambda p: [o - sp / 2 + (x + h) * self.scale
                                 for o, sp, x, h in zip(origin, spacing, p, half)]

        # uint8: the TF coordinate s is value / 255 (Volume::dataRange, full type range).
        color = vtk.vtkColorTransferFunction()
        opacity = vtk.vtkPiecewiseFunction()
        for x, r, g, b, a in settings["keys"]:
            color.AddRGBPoint(x * 255.0, r, g, b)
            opacity.AddPoint(x * 255.0, a)
        prop = vtk.vtkVolumeProperty()
        prop.SetColor(color)
        prop.SetScalarOpacity(opacity)
        prop.SetInterpolationTypeToLinear()
        # Lucent's opacities are per voxel length, like VTK's unit distance.
        prop.SetScalarOpacityUnitDistance(min(spacing))
        prop.SetAmbient(settings["ambient"])
        prop.SetDiffuse(settings["diffuse"])
        prop.SetSpecular(settings["ks"] * settings["specular"])
        prop.SetSpecularPower(settings["shininess"])
        self.prop = prop

        mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        mapper.SetInputConnection(reader.GetOutputPort())
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(min(spacing) / SAMPLING_RATE)
        mapper.SetImageSampleDistance(1.0)
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)

        ren = vtk.vtkRenderer()
        ren.AddVolume(volume)
        ren.SetBackground(*settings["background"])
        ren.AutomaticLightCreationOff()
        light = vtk.vtkLight()
        light.SetPositional(True)
        light.SetConeAngle(180)
        light.SetPosition(*self.to_vtk(settings["light"]))
        light.SetFocalPoint(*self.to_vtk([0.0, 0.0, 0.0]))
        light.SetIntensity(1.0)
        ren.AddLight(light)
        cam = ren.GetActiveCamera()
        cam.SetPosition(*self.to_vtk(settings["eye"]))
        cam.SetFocalPoint(*self.to_vtk(settings["center"]))
        cam.SetViewUp(*settings["up"])
        cam.SetViewAngle(settings["fovy"])
        ren.ResetCameraClippingRange()
        win = vtk.vtkRenderWindow()
        win.SetOffScreenRendering(1)
        win.AddRenderer(ren)
        win.SetSize(size, size)
        self.ren, self.win, self.cam = ren, win, cam
        self.home = (cam.GetPosition(), cam.GetFocalPoint(), cam.GetViewUp())

    def frames(self, shaded, frames, orbit):
        """Median frame time over the views Lucent's `lucent_bench` times: from the network's
        camera, one untimed frame turned by `orbit`, then `frames` timed ones, each turned by
        `orbit` again (bench --warmup 1 --orbit)."""
        self.cam.SetPosition(*self.home[0])
        self.cam.SetFocalPoint(*self.home[1])
        self.cam.SetViewUp(*self.home[2])
        self.render(shaded, orbit)
        return statistics.median(self.render(shaded, orbit) for _ in range(frames))

    def render(self, shaded, orbit=0.0):
        self.prop.SetShade(1 if shaded else 0)
        if orbit:
            self.cam.Azimuth(orbit)
            self.ren.ResetCameraClippingRange()
        t0 = time.perf_counter()
        self.win.Render()
        return (time.perf_counter() - t0) * 1000.0

    def save(self, path):
        vtk = self.vtk
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(self.win)
        grab.ReadFrontBufferOff()
        grab.Update()
        w = vtk.vtkPNGWriter()
        w.SetFileName(path)
        w.SetInputConnection(grab.GetOutputPort())
        w.Write()


FRAMES = 3    # timed frames per mode and round, on both sides
ORBIT = 10.0  # degrees the camera turns before every frame


def lucent_bench(lucent, size, volume, network, *varies):
    extra = [arg for v in varies for arg in ("--vary", v)] + benchlib.volume_set(volume)
    configs, renderer = benchlib.bench(lucent, network, f"{size}x{size}", FRAMES, "--orbit", str(ORBIT),
                                       *extra)
    return [c["frame_ms_median"] for c in configs], renderer


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lucent", default=os.path.join(ROOT, "build", "bin", "lucent"))
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "vtk-compare"))
    ap.add_argument("--markdown", help="also write the table as Markdown to this file")
    benchlib.add_volume_option(ap, "an 8-bit NIfTI volume of the same head")
    a = ap.parse_args()
    volume = benchlib.volume_of(a, "vtk_compare")
    os.makedirs(a.out, exist_ok=True)
    try:
        import vtk  # noqa: F401
    except ImportError:
        sys.exit("vtk_compare: needs Debian's python3-vtk9 (apt-get install -y python3-vtk9) "
                 "and /usr/bin/python3")

    s = network_settings(NETWORK)
    if volume:
        s["file"] = volume
    scene = VtkScene(s, a.size)
    load = os.getloadavg()[0]

    # Images first, at the network's camera: VTK's, Lucent's, their difference.
    for mode, shaded in (("unshaded", False), ("phong", True)):
        scene.render(shaded)
        scene.render(shaded)
        scene.save(os.path.join(a.out, f"vtk-{mode}.png"))
        subprocess.run([a.lucent, "run", NETWORK, "--size", f"{a.size}x{a.size}", "--output", a.out,
                        "--set", f"raycaster.shading={'phong' if shaded else 'none'}",
                        "--set", f"writer.file=lucent-{mode}.png", *benchlib.volume_set(volume)], check=True,
                       capture_output=True)
        cmp = subprocess.run([a.lucent, "compare", os.path.join(a.out, f"lucent-{mode}.png"),
                              os.path.join(a.out, f"vtk-{mode}.png"), "--diff",
                              os.path.join(a.out, f"diff-{mode}.png")],
                             capture_output=True, text=True)
        print(f"{mode}: " + cmp.stdout.strip().replace("\n", "; "), file=sys.stderr)

    vtk_ms = {"unshaded": [], "phong": []}
    lucent_ms = {"unshaded": [], "phong": [], "precomputed": [], "quantised": [], "approximated": [],
                 "shadowVolume": []}
    renderer = ""
    for r in range(a.rounds):
        for mode, shaded in (("unshaded", False), ("phong", True)):
            vtk_ms[mode].append(scene.frames(shaded, FRAMES, ORBIT))
        (none_ms, phong_ms), renderer = lucent_bench(a.lucent, a.size, volume, NETWORK,
                                                     "raycaster.shading=none,phong")
        lucent_ms["unshaded"].append(none_ms)
        lucent_ms["phong"].append(phong_ms)
        # The product runs (float16, exact), (float16, distant), (unorm8, exact), (unorm8,
        # distant): the first is the exact shader, the last VTK's approximations.
        pre, _ = lucent_bench(a.lucent, a.size, volume, PRECOMPUTED, "gradients.format=float16,unorm8",
                              "raycaster.lighting=exact,distant")
        pre_ms, quantised_ms, approx_ms = pre[0], pre[2], pre[3]
        lucent_ms["precomputed"].append(pre_ms)
        lucent_ms["quantised"].append(quantised_ms)
        lucent_ms["approximated"].append(approx_ms)
        (sv_ms,), _ = lucent_bench(a.lucent, a.size, volume, SHADOWED, "raycaster.shadows=shadowVolume")
        lucent_ms["shadowVolume"].append(sv_ms)
        print(f"round {r + 1}/{a.rounds}: VTK {vtk_ms['unshaded'][-1]:.0f}/{vtk_ms['phong'][-1]:.0f} ms, "
              f"Lucent {none_ms:.0f}/{phong_ms:.0f}/{pre_ms:.0f}/{approx_ms:.0f}/{sv_ms:.0f} ms",
              file=sys.stderr)

    med = {k: statistics.median(v) for k, v in list(vtk_ms.items())}
    lmed = {k: statistics.median(v) for k, v in lucent_ms.items()}
    rows = [
        ("unshaded DVR", med["unshaded"], lmed["unshaded"]),
        ("Blinn-Phong DVR, central differences per sample", med["phong"], lmed["phong"]),
        ("Blinn-Phong DVR, precomputed gradients (VTK: precomputed normals)", med["phong"],
         lmed["precomputed"]),
        ("Blinn-Phong DVR, 8-bit precomputed gradients as VTK's quantised normals, exact lighting "
         "(`gradients.format=unorm8`)", med["phong"], lmed["quantised"]),
        ("Blinn-Phong DVR with VTK's approximations: 8-bit precomputed normals, light and viewer "
         "at infinity (`gradients.format=unorm8`, `raycaster.lighting=distant`)", med["phong"],
         lmed["approximated"]),
        ("Phong + shadows (Lucent: cached shadow volume)", None, lmed["shadowVolume"]),
    ]
    lines = [
        f"| mode | VTK 9.1 fixed-point, ms | Lucent, ms | Lucent / VTK |",
        "|---|---|---|---|",
    ]
    for label, v, l in rows:
        if v is None:
            lines.append(f"| {label} | no volumetric shadows in VTK 9.1 | {l:.0f} | - |")
        else:
            lines.append(f"| {label} | {v:.0f} | {l:.0f} | {l / v:.2f}× |")
    head = (benchlib.machine(renderer, load, f"VTK {__import__('vtk').vtkVersion.GetVTKVersion()}; ") +
            f"; {a.size}², sample distance 0.5 voxel, "
            f"median of {a.rounds} rounds of {FRAMES} frames each, the camera turned {ORBIT:g}° before "
            "every frame, the same views on both sides.")
    print(head)
    print("\n".join(lines))
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(head + "\n\n" + "\n".join(lines) + "\n")
    print(f"images in {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
