#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into tests/fuzz/corpus/<target>/.

Small valid inputs of each format and feature (the readers' own test cases, in miniature), a
few near misses, and the networks of networks/. Run it again after changing a format; the
fuzzers add what they find to their working corpora, not to these folders.
Usage: tests/fuzz/make-seeds.py
"""
import gzip
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CORPUS = os.path.join(HERE, "corpus")
MARK = b"@@DATA@@\n"


def put(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def ramp(n, size=1):
    return bytes((i * 7) & 0xFF for i in range(n * size))


# ---- Voreen .dat (+ .raw after the marker)
def dat(fmt, dims, size, extra=""):
    h = "ObjectFileName: v.raw\nResolution: %d %d %d\nSliceThickness: 1 1 2\nFormat: %s\nObjectModel: I\n%s" % (
        dims + (fmt, extra))
    return h.encode() + MARK + ramp(dims[0] * dims[1] * dims[2], size)


put("fuzz_dat", "uchar", dat("UCHAR", (4, 3, 2), 1))
put("fuzz_dat", "ushort", dat("USHORT", (3, 3, 3), 2))
put("fuzz_dat", "ushort12", dat("USHORT_12", (2, 2, 2), 2))
put("fuzz_dat", "short", dat("SHORT", (2, 3, 4), 2, "# a comment\nGridType: EQUIDISTANT\n"))
put("fuzz_dat", "char", dat("CHAR", (2, 2, 2), 1))
put("fuzz_dat", "float", dat("FLOAT", (2, 2, 1), 4))
put("fuzz_dat", "double", dat("DOUBLE", (1, 2, 2), 8))
put("fuzz_dat", "uint-int", dat("INT", (2, 2, 2), 4))
put("fuzz_dat", "truncated", dat("UCHAR", (8, 8, 8), 1)[:-300])
put("fuzz_dat", "crlf", dat("UCHAR", (2, 2, 2), 1).replace(b"\n", b"\r\n", 5))


# ---- NRRD
def nrrd(typ, dims, size, enc="raw", endian="little", extra="", detached=False, payload=None):
    n = dims[0] * dims[1] * dims[2]
    raw = payload if payload is not None else ramp(n, size)
    if enc == "gzip":
        raw = gzip.compress(raw)
    h = "NRRD0004\n# comment\ntype: %s\ndimension: 3\nsizes: %d %d %d\nspacings: 1 0.5 2\nencoding: %s\nendian: %s\n%s" % (
        (typ,) + dims + (enc, endian, extra))
    if detached:
        return (h + "data file: v.raw\n").encode() + MARK + raw
    return (h + "\n").encode() + raw


put("fuzz_nrrd", "uchar-attached", nrrd("uchar", (4, 3, 2), 1))
put("fuzz_nrrd", "short-big", nrrd("short", (2, 2, 2), 2, endian="big"))
put("fuzz_nrrd", "float-gzip", nrrd("float", (3, 2, 2), 4, enc="gzip"))
put("fuzz_nrrd", "ushort-detached", nrrd("unsigned short", (2, 3, 2), 2, detached=True))
put("fuzz_nrrd", "gzip-detached", nrrd("double", (2, 2, 2), 8, enc="gzip", detached=True))
put("fuzz_nrrd", "int8-skip", nrrd("signed char", (2, 2, 2), 1, extra="byte skip: 2\n",
                                   detached=True, payload=b"xx" + ramp(8)))
put("fuzz_nrrd", "lineskip", nrrd("uint8", (2, 2, 2), 1, extra="line skip: 1\n", detached=True,
                                  payload=b"text line\n" + ramp(8)))
put("fuzz_nrrd", "byteskip-end", nrrd("uchar", (2, 2, 2), 1, extra="byte skip: -1\n", detached=True,
                                      payload=b"junk" + ramp(8)))
put("fuzz_nrrd", "4d-directions",
    b"NRRD0005\ntype: int\ndimension: 4\nsizes: 1 2 2 2\nspace dimension: 3\n"
    b"space directions: none (1,0,0) (0,2,0) (0,0,0.5)\nencoding: raw\nkey:=value\n\n" + ramp(8, 4))
put("fuzz_nrrd", "uint-gz-skip", nrrd("uint", (2, 2, 1), 4, enc="gzip", extra="byte skip: 4\n",
                                      payload=b"head" + ramp(4, 4)))

# ---- MetaImage
def mhd(typ, dims, size, local=True, extra="", payload=None):
    n = dims[0] * dims[1] * dims[2]
    raw = payload if payload is not None else ramp(n, size)
    h = "ObjectType = Image\nNDims = 3\nDimSize = %d %d %d\nElementSpacing = 1 1 1.5\nElementType = %s\n%s" % (
        dims + (typ, extra))
    if local:
        return (h + "ElementDataFile = LOCAL\n").encode() + raw
    return (h + "ElementDataFile = v.raw\n").encode() + MARK + raw


put("fuzz_mhd", "uchar-local", mhd("MET_UCHAR", (4, 3, 2), 1))
put("fuzz_mhd", "short-msb", mhd("MET_SHORT", (2, 2, 2), 2, extra="ElementByteOrderMSB = True\n"))
put("fuzz_mhd", "float-detached", mhd("MET_FLOAT", (2, 2, 2), 4, local=False))
put("fuzz_mhd", "compressed", mhd("MET_USHORT", (3, 2, 2), 2, extra="CompressedData = True\n",
                                  payload=zlib.compress(ramp(12, 2))))
put("fuzz_mhd", "headersize", mhd("MET_CHAR", (2, 2, 2), 1, local=False, extra="HeaderSize = 3\n",
                                  payload=b"abc" + ramp(8)))
put("fuzz_mhd", "headersize-end", mhd("MET_DOUBLE", (1, 1, 2), 8, local=False, extra="HeaderSize = -1\n",
                                      payload=b"xyz" + ramp(2, 8)))
put("fuzz_mhd", "channels", mhd("MET_UINT", (2, 1, 1), 4, extra="ElementNumberOfChannels = 1\n"
                                "BinaryData = True\nBinaryDataByteOrderMSB = False\n"))


# ---- NIfTI-1
def nifti(datatype, bitpix, dims, slope=0.0, inter=0.0, magic=b"n+1\0", big=False, payload=None):
    e = ">" if big else "<"
    hdr = bytearray(348)
    struct.pack_into(e + "i", hdr, 0, 348)
    struct.pack_into(e + "8h", hdr, 40, 3, dims[0], dims[1], dims[2], 1, 1, 1, 1)
    struct.pack_into(e + "hh", hdr, 70, datatype, bitpix)
    struct.pack_into(e + "8f", hdr, 76, 1, 1.0, 2.0, 0.5, 1, 1, 1, 1)
    struct.pack_into(e + "fff", hdr, 108, 352.0 if magic == b"n+1\0" else 0.0, slope, inter)
    hdr[344:348] = magic
    n = dims[0] * dims[1] * dims[2]
    raw = payload if payload is not None else ramp(n, bitpix // 8)
    if magic == b"n+1\0":
        return bytes(hdr) + b"\0\0\0\0" + raw
    return bytes(hdr) + MARK + raw  # two-file pair: the image goes to v.img


put("fuzz_nifti", "uint8", nifti(2, 8, (4, 3, 2)))
put("fuzz_nifti", "int16-scaled", nifti(4, 16, (2, 2, 2), slope=0.5, inter=10.0))
put("fuzz_nifti", "float32-big", nifti(16, 32, (2, 2, 1), big=True))
put("fuzz_nifti", "float64", nifti(64, 64, (1, 2, 2)))
put("fuzz_nifti", "int8", nifti(256, 8, (2, 2, 2)))
put("fuzz_nifti", "uint16", nifti(512, 16, (2, 1, 2)))
put("fuzz_nifti", "pair-ni1", nifti(2, 8, (2, 2, 2), magic=b"ni1\0"))
put("fuzz_nifti", "gzip", gzip.compress(nifti(2, 8, (3, 3, 3))))

# ---- networks: the shipped examples and the test networks
for folder in ("networks", "networks/sweeps", "tests/data/networks", "tests/sdk"):
    for f in sorted(os.listdir(os.path.join(ROOT, folder))):
        if f.endswith(".xml"):
            with open(os.path.join(ROOT, folder, f), "rb") as src:
                put("fuzz_networkxml", folder.replace("/", "-") + "-" + f, src.read())
put("fuzz_networkxml", "fuzzall.xml", """<?xml version="1.0" encoding="UTF-8"?>
<LucentNetwork version="1">
    <Settings imageSize="64 32"/>
    <Processor type="FuzzAll" name="a">
        <Property id="flag" value="true"/>
        <Property id="count" value="-7"/>
        <Property id="amount" value="1e-3"/>
        <Property id="position" value="1 2 3"/>
        <Property id="color" value="#ff8000"/>
        <Property id="mode" value="b"/>
        <Property id="text" value="a &amp; b"/>
        <Property id="input" value="data/v.nrrd"/>
        <Property id="tf" value="0 0 0 0 0; 0.5 1 0.5 0 0.25; 1 1 1 1 1"/>
        <Property id="camera" value="eye=0 0 3;center=0 0 0;up=0 1 0;fovy=40;projection=orthographic;orthoHeight=2"/>
        <Property id="light" value="type=directional;position=1 1 1;ambient=0.1 0.1 0.1;attenuation=1 0 0"/>
        <MetaData x="10" y="20"/>
    </Processor>
    <Processor type="FuzzAll" name="b"/>
    <Connection from="a.out" to="b.in"/>
    <Link a="a.camera" b="b.camera"/>
    <Link a="b.tf" b="a.tf"/>
</LucentNetwork>
""")

# ---- --set lines
put("fuzz_setvalue", "floats", "raycaster.samplingRate=2\nraycaster.ertThreshold=0.95\nall.amount=-1.5e-7\n")
put("fuzz_setvalue", "camera", "eep.camera=eye=1 2 3;center=0 0 0;up=0 1 0;fovy=30\n"
    "all.camera=projection=orthographic;orthoHeight=3\n")
put("fuzz_setvalue", "light", "raycaster.light=type=point;position=2 2 2;diffuse=1 0.5 0.5;attenuation=1 0.1 0.01\n")
put("fuzz_setvalue", "tf", "tf.keys=0 0 0 0 0; 0.3 1 0 0 0.1; 1 1 1 1 1\n")
put("fuzz_setvalue", "misc", "all.flag=yes\nall.count=+12\nall.position=1,2,3\nall.color=0.5 0.5 0.5\n"
    "all.color=#11223344\nall.mode=c\nall.text=x=y\nwriter.file=out/x.png\nsource.generator=torus\n"
    "source.size=16\nraycaster.shading=phong\nall.input=\n")
put("fuzz_setvalue", "bad", "nobody.x=1\nraycaster.stepSize=1\nraycaster.samplingRate\nraycaster.samplingRate=abc\n")

# ---- transfer functions
put("fuzz_transferfunction", "inline.tf", "# x r g b a\n0 0 0 0 0\n0.25 1 0 0 0.1; 0.75 0 1 0 0.5\n1 1 1 1 1\n")
with open(os.path.join(ROOT, "networks/data/head.tfi"), "rb") as src:
    put("fuzz_transferfunction", "head.tfi", src.read())
put("fuzz_transferfunction", "split.tfi", """<?xml version="1.0" ?>
<VoreenData version="1">
    <TransFuncIntensity type="TransFuncIntensity">
        <domain x="0" y="255" />
        <threshold x="0" y="1" />
        <Keys>
            <key type="TransFuncMappingKey">
                <intensity value="0.2" />
                <split value="true" />
                <colorL r="0" g="0" b="0" a="0" />
                <colorR r="255" g="128" b="0" a="200" />
            </key>
            <key type="TransFuncMappingKey">
                <intensity value="200" />
                <split value="false" />
                <colorL r="255" g="255" b="255" a="255" />
            </key>
        </Keys>
    </TransFuncIntensity>
</VoreenData>
""")
