#!/usr/bin/env python3
"""Prints the values test_mdl_corpus.cpp asserts, extracted with struct.unpack only (no project
code), so the C++ reader is checked against an independent reading of the bytes.
Usage: mdl_expected_values.py <corpus dir>"""
import struct, sys, os

C = sys.argv[1]

def hdr(b):
    f = struct.unpack_from("<27i", b, 136)
    keys = ("flags numbones boneindex numbonecontrollers bonecontrollerindex numhitboxes "
            "hitboxindex numseq seqindex numseqgroups seqgroupindex numtextures textureindex "
            "texturedataindex numskinref numskinfamilies skinindex numbodyparts bodypartindex "
            "numattachments attachmentindex soundtable soundindex soundgroups soundgroupindex "
            "numtransitions transitionindex").split()
    h = dict(zip(keys, f))
    h["name"] = b[8:72].split(b"\0")[0]
    h["length"] = struct.unpack_from("<i", b, 72)[0]
    h["eye"] = struct.unpack_from("<3f", b, 76)
    h["bbox"] = struct.unpack_from("<6f", b, 88)
    h["cbox"] = struct.unpack_from("<6f", b, 112)
    return h

def rle(b, at, frames):
    """Per-frame stored values of the stream at byte `at` (engine integer-frame walk)."""
    out = []
    for k0 in range(frames):
        p, k = at, k0
        while True:
            valid, total = b[p], b[p + 1]
            if total > k: break
            k -= total; p += 2 * (valid + 1)
            if b[p + 1] < b[p]: k = 0
        valid = b[p]
        idx = p + 2 * (k + 1) if valid > k else p + 2 * valid
        out.append(struct.unpack_from("<h", b, idx)[0])
    return out

def describe(rel):
    b = open(os.path.join(C, rel), "rb").read()
    h = hdr(b)
    print("==", rel, "size", len(b))
    for k in ("name length flags numbones numbonecontrollers numhitboxes numseq numseqgroups "
              "numtextures textureindex numskinref numskinfamilies numbodyparts numattachments "
              "numtransitions").split():
        print("  ", k, h[k])
    print("   eye", h["eye"], "bbox", h["bbox"], "cbox", h["cbox"])
    for i in range(h["numbones"]):
        o = h["boneindex"] + 112 * i
        print("   bone", i, b[o:o + 32].split(b"\0")[0], "parent", struct.unpack_from("<i", b, o + 32)[0],
              "value", ["%.6f" % x for x in struct.unpack_from("<6f", b, o + 64)],
              "scale", ["%.9g" % x for x in struct.unpack_from("<6f", b, o + 88)])
    for i in range(h["numbonecontrollers"]):
        print("   controller", i, struct.unpack_from("<iiffii", b, h["bonecontrollerindex"] + 24 * i))
    for i in range(h["numattachments"]):
        o = h["attachmentindex"] + 88 * i
        print("   attachment", i, struct.unpack_from("<ii3f", b, o + 32))
    for s in range(h["numseq"]):
        o = h["seqindex"] + 176 * s
        lab = b[o:o + 32].split(b"\0")[0]
        fps, fl, act, aw, ne, ei, nf = struct.unpack_from("<fiiiiii", b, o + 32)
        nbl, ai = struct.unpack_from("<ii", b, o + 120)
        grp, en, ex, nfl = struct.unpack_from("<4i", b, o + 156)
        lm = struct.unpack_from("<3f", b, o + 76)
        print("   seq", s, lab, "fps", fps, "flags", fl, "act", act, "frames", nf, "blends", nbl,
              "group", grp, "nodes", en, ex, nfl, "linear", lm)
        for e in range(ne):
            fr, ev, ty = struct.unpack_from("<3i", b, ei + 76 * e)
            print("     event", fr, ev, b[ei + 76 * e + 12: ei + 76 * e + 76].split(b"\0")[0])
        if grp == 0 and h["numbones"] and s < 2:
            for c in range(6):
                off = struct.unpack_from("<6H", b, ai)[c]
                if off: print("     bone0 ch", c, "values", rle(b, ai + off, nf))
    for p in range(h["numbodyparts"]):
        o = h["bodypartindex"] + 76 * p
        nm, base, mi = struct.unpack_from("<3i", b, o + 64)
        for m in range(nm):
            mo = mi + 112 * m
            nmesh, meshi, nv, vii, vi, nn = struct.unpack_from("<6i", b, mo + 72)
            tris = 0
            for me in range(nmesh):
                numtris, triindex, skinref, mnn, _ = struct.unpack_from("<5i", b, meshi + 20 * me)
                q = triindex; cnt = 0
                while True:
                    n = struct.unpack_from("<h", b, q)[0]
                    if n == 0: break
                    cnt += abs(n) - 2; q += 2 + 8 * abs(n)
                tris += cnt
            print("   part", p, b[o:o + 64].split(b"\0")[0], "base", base, "model", m,
                  b[mo:mo + 64].split(b"\0")[0], "meshes", nmesh, "verts", nv, "norms", nn,
                  "decoded triangles", tris)
    for t in range(h["numtextures"] if h["textureindex"] else 0):
        o = h["textureindex"] + 80 * t
        fl, w, hh, idx = struct.unpack_from("<4i", b, o + 64)
        print("   tex", t, b[o:o + 64].split(b"\0")[0], "flags", fl, w, "x", hh,
              "pixel0", b[idx], "palette0", tuple(b[idx + w * hh: idx + w * hh + 3]),
              "last byte", b[idx + w * hh + 767])
    if h["numskinfamilies"]:
        n = h["numskinfamilies"] * h["numskinref"]
        print("   skins", struct.unpack_from("<%dh" % n, b, h["skinindex"]))

for rel in ("mdl/assimp-hl1/man.mdl", "mdl/assimp-hl1/manT.mdl", "mdl/assimp-hl1/chrome_sphere.mdl",
            "mdl/ns/b_sentry.mdl", "mdl/ns/b_sentryt.mdl", "mdl/ns/null.mdl"):
    describe(rel)
b = open(os.path.join(C, "mdl/assimp-hl1/man01.mdl"), "rb").read()
print("== man01.mdl", b[:4], struct.unpack_from("<i", b, 4), b[8:72].split(b"\0")[0], struct.unpack_from("<i", b, 72))
