#!/usr/bin/env python3
"""Independent header/field dump of GoldSrc .mdl files (struct.unpack only), used to derive the
values asserted in test_mdl_corpus.cpp. Usage: mdl_header_dump.py file.mdl ..."""
import struct, sys

HDR = ("id version name length eye min max bbmin bbmax flags numbones boneindex "
       "numbonecontrollers bonecontrollerindex numhitboxes hitboxindex numseq seqindex "
       "numseqgroups seqgroupindex numtextures textureindex texturedataindex numskinref "
       "numskinfamilies skinindex numbodyparts bodypartindex numattachments attachmentindex "
       "soundtable soundindex soundgroups soundgroupindex numtransitions transitionindex").split()

def header(b):
    v = struct.unpack_from("<ii64si3f3f3f3f3f27i", b, 0)
    out = dict(id=b[0:4], version=v[1], name=v[2].split(b"\0")[0], length=v[3])
    names = HDR[9:]
    for n, x in zip(names, v[19:]):
        out[n] = x
    out["eye"] = v[4:7]; out["min"] = v[7:10]; out["max"] = v[10:13]
    out["bbmin"] = v[13:16]; out["bbmax"] = v[16:19]
    return out

for path in sys.argv[1:]:
    b = open(path, "rb").read()
    ident = b[0:4]
    if ident == b"IDSQ":
        print(path, "IDSQ", struct.unpack_from("<i64si", b, 4), "size", len(b)); continue
    if ident != b"IDST":
        print(path, "ident", ident, "version", struct.unpack_from("<i", b, 4)[0]); continue
    h = header(b)
    print(path, "size", len(b), {k: h[k] for k in h})
    nb, bi = h["numbones"], h["boneindex"]
    for i in range(nb):
        name, parent, flags = struct.unpack_from("<32sii", b, bi + i * 112)
        ctl = struct.unpack_from("<6i", b, bi + i * 112 + 40)
        if i < 3 or parent >= i or any(c >= h["numbonecontrollers"] for c in ctl):
            print("  bone", i, name.split(b"\0")[0], parent, flags, ctl)
    for s in range(min(h["numseq"], 3)):
        o = h["seqindex"] + s * 176
        lab = b[o:o+32].split(b"\0")[0]
        fps, fl, act, aw, ne, ei, nf, npv, pvi = struct.unpack_from("<fiiiiiiii", b, o + 32)
        nbl, ai = struct.unpack_from("<ii", b, o + 120)
        grp = struct.unpack_from("<i", b, o + 156)[0]
        print("  seq", s, lab, "fps", fps, "flags", fl, "act", act, "events", ne, "frames", nf,
              "pivots", npv, "blends", nbl, "animindex", ai, "group", grp)
    for t in range(h["numtextures"]):
        o = h["textureindex"] + t * 80
        name = b[o:o+64].split(b"\0")[0]
        fl, w, hh, idx = struct.unpack_from("<4i", b, o + 64)
        print("  tex", t, name, fl, w, hh, idx)
    bp = h["bodypartindex"]
    for p in range(h["numbodyparts"]):
        name = b[bp + p*76: bp + p*76 + 64].split(b"\0")[0]
        nm, base, mi = struct.unpack_from("<3i", b, bp + p*76 + 64)
        for m in range(nm):
            o = mi + m * 112
            mname = b[o:o+64].split(b"\0")[0]
            nmesh, meshi, nv, vii, vi, nn, nii, ni = struct.unpack_from("<8i", b, o + 72)
            print("  part", p, name, "base", base, "model", m, mname, "meshes", nmesh, "verts", nv, "norms", nn)
            if nv:
                x, y, z = struct.unpack_from("<3f", b, vi)
                print("    vert0", x, y, z, "bone", b[vii])
