# bake_blender_smoke.py: bakes a small Mantaflow fire-and-smoke simulation with Blender's
# own defaults for an OpenVDB cache (Blosc compression, half floats), headless:
#
#   blender -b --factory-startup -P bake_blender_smoke.py -- OUTDIR [RES [FRAMES
#       [BLOSC|ZIP|NONE [16|32 [NOISE]]]]]
#
# OUTDIR receives Blender's cache (OUTDIR/data/fluid_data_NNNN.vdb, one file per frame;
# with NOISE > 0 also OUTDIR/noise/fluid_noise_NNNN.vdb at NOISE times the resolution).
# Used to make tests/data/volume/blender_smoke.vdb (see README): Blender 3.4.1, RES 32,
# FRAMES 24 and the defaults, the last frame's file.
import os
import sys

import bpy

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
out = os.path.abspath(argv[0] if argv else "blender_cache")
res = int(argv[1]) if len(argv) > 1 else 32
frames = int(argv[2]) if len(argv) > 2 else 24
compress = argv[3] if len(argv) > 3 else 'BLOSC'
depth = argv[4] if len(argv) > 4 else '16'
noise = int(argv[5]) if len(argv) > 5 else 0

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.frame_start = 1
scene.frame_end = frames

# The domain: a 2 x 2 x 3 box standing on z = 0 (Blender's z is up).
bpy.ops.mesh.primitive_cube_add(size=1, location=(0, 0, 1.5))
domain = bpy.context.active_object
domain.scale = (2, 2, 3)
mod = domain.modifiers.new("Fluid", 'FLUID')
mod.fluid_type = 'DOMAIN'
ds = mod.domain_settings
ds.domain_type = 'GAS'
ds.resolution_max = res
ds.cache_data_format = 'OPENVDB'
ds.cache_directory = out
ds.cache_frame_start = 1
ds.cache_frame_end = frames
ds.use_adaptive_domain = False
ds.openvdb_cache_compress_type = compress
ds.openvdb_data_depth = depth
if noise > 0:
    ds.use_noise = True
    ds.noise_scale = noise
    ds.cache_frame_pause_noise = frames

# The flow: a small sphere near the floor emitting fire and smoke.
bpy.ops.mesh.primitive_uv_sphere_add(radius=0.25, location=(0, 0, 0.4))
flow = bpy.context.active_object
fm = flow.modifiers.new("Fluid", 'FLUID')
fm.fluid_type = 'FLOW'
fs = fm.flow_settings
fs.flow_type = 'BOTH'
fs.flow_behavior = 'INFLOW'
fs.flow_source = 'MESH'
fs.fuel_amount = 1.0
fs.smoke_color = (0.8, 0.5, 0.3)

print("nimbus-bake: compression", ds.openvdb_cache_compress_type,
      "depth", ds.openvdb_data_depth, "res", res, "frames", frames, "into", out)
# Set last: with cache type MODULAR or ALL set before the flow object exists, Debian's
# Blender 3.4.1 fails on the next scene update ("'NoneType' object has no attribute
# 'getDataPointer'").
ds.cache_type = 'MODULAR'
bpy.context.view_layer.objects.active = domain
domain.select_set(True)
bpy.ops.fluid.bake_all()
print("nimbus-bake: done")
