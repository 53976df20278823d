# Imports glTF files into Blender, one after another in one Blender process, and writes what
# each became: run as
#   blender -b --factory-startup --python-exit-code 1 --python import_all.py -- LIST RESULTS
# LIST holds one glTF path a line; RESULTS gets one line per file, tab-separated:
#   path  ok  bones  actions  meshes  triangles
#   path  error  message
# bones: bones of the armatures; actions: Blender actions made; meshes: mesh objects;
# triangles: faces of those meshes split into triangles.
import re
import sys
import traceback

import numpy

# Blender 3.4's glTF importer uses numpy.bool, which numpy 1.24 (Debian 12) removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy


def empty_file():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def counts():
    bones = sum(len(o.data.bones) for o in bpy.data.objects if o.type == "ARMATURE")
    meshes = [o for o in bpy.data.objects if o.type == "MESH"]
    triangles = sum(len(p.vertices) - 2 for o in meshes for p in o.data.polygons)
    return bones, len(bpy.data.actions), len(meshes), triangles


def error_line(text):
    """The importer's own exception ("TypeError: ..."), which bpy.ops wraps in its message."""
    lines = [line.strip() for line in text.strip().splitlines()]
    named = [line for line in lines if re.match(r"^[A-Za-z_.]*(Error|Exception): ", line)]
    return named[-1] if named else lines[-1]


def main():
    arguments = sys.argv[sys.argv.index("--") + 1:]
    with open(arguments[0], encoding="utf-8") as listing:
        files = [line.strip() for line in listing if line.strip()]
    with open(arguments[1], "w", encoding="utf-8") as results:
        for path in files:
            empty_file()
            try:
                outcome = bpy.ops.import_scene.gltf(filepath=path)
                if "FINISHED" not in outcome:
                    raise RuntimeError("the importer returned " + str(outcome))
                fields = ["ok"] + [str(n) for n in counts()]
            except Exception:
                fields = ["error", error_line(traceback.format_exc()).replace("\t", " ")]
            results.write("\t".join([path] + fields) + "\n")
            results.flush()


main()
