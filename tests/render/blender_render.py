# Renders glTF files with Blender's Workbench as an independent check of goldbridge render:
#   blender -b --factory-startup --python-exit-code 1 --python blender_render.py -- JOBS
# JOBS holds one JSON object a line: glb, png, width, height, right/up/toward/centre (Blender
# axes, metres), ortho_scale, animation ("" = bind pose), frame, fps. Each picture is flat
# texture colour (no lighting, nearest texels, no anti-aliasing, "Standard" colours) on a
# pure blue background, with back faces culled as the engine culls them.
import json
import sys

import numpy

# Blender 3.4's glTF importer uses numpy.bool, which numpy 1.24 (Debian 12) removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy
from mathutils import Matrix, Vector


def setup_scene(job):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    # Keyframes land on whole frames when the scene runs at the sequence's rate.
    scene.render.fps = max(1, round(job["fps"]))
    scene.render.fps_base = scene.render.fps / job["fps"]
    return scene


def choose_pose(job, scene):
    for obj in bpy.data.objects:
        data = obj.animation_data
        if obj.type != "ARMATURE" or data is None:
            continue
        for track in data.nla_tracks:
            track.mute = True
        wanted = job["animation"]
        names = sorted((a.name for a in bpy.data.actions if a.name.startswith(wanted)), key=len)
        data.action = bpy.data.actions[names[0]] if wanted and names else None
        if not wanted:
            for bone in obj.pose.bones:
                bone.matrix_basis = Matrix.Identity(4)
    scene.frame_set(job["frame"])


def show_default_submodels():
    for obj in bpy.data.objects:
        if obj.type == "MESH" and "default" in obj.keys() and not obj["default"]:
            obj.hide_render = True


def flat_texture_look(scene, job):
    scene.render.engine = "BLENDER_WORKBENCH"
    shading = scene.display.shading
    shading.light = "FLAT"
    shading.color_type = "TEXTURE"
    shading.show_backface_culling = True
    scene.display.render_aa = "OFF"
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.render.dither_intensity = 0.0
    world = bpy.data.worlds.new("blue")
    world.color = (0.0, 0.0, 1.0)
    scene.world = world
    for image in bpy.data.images:
        image.alpha_mode = "STRAIGHT"
    for material in bpy.data.materials:
        if material.node_tree:
            for node in material.node_tree.nodes:
                if node.type == "TEX_IMAGE":
                    node.interpolation = "Closest"  # the engine's software renderer samples so
    scene.render.resolution_x = job["width"]
    scene.render.resolution_y = job["height"]
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGB"


def add_camera(scene, job):
    data = bpy.data.cameras.new("view")
    data.type = "ORTHO"
    data.ortho_scale = job["ortho_scale"]
    data.clip_start = 0.001
    data.clip_end = 10000.0
    camera = bpy.data.objects.new("view", data)
    scene.collection.objects.link(camera)
    right, up, toward = (Vector(job[k]) for k in ("right", "up", "toward"))
    basis = Matrix((right, up, toward)).transposed()  # columns: camera X, Y, Z (looks down -Z)
    camera.matrix_world = Matrix.Translation(Vector(job["centre"]) + toward * 100.0) @ \
        basis.to_4x4()
    scene.camera = camera


def main():
    jobs_file = sys.argv[sys.argv.index("--") + 1]
    with open(jobs_file, encoding="utf-8") as lines:
        jobs = [json.loads(line) for line in lines if line.strip()]
    for job in jobs:
        scene = setup_scene(job)
        outcome = bpy.ops.import_scene.gltf(filepath=job["glb"])
        if "FINISHED" not in outcome:
            raise RuntimeError(job["glb"] + ": the importer returned " + str(outcome))
        choose_pose(job, scene)
        show_default_submodels()
        flat_texture_look(scene, job)
        add_camera(scene, job)
        scene.render.filepath = job["png"]
        bpy.ops.render.render(write_still=True)


main()
