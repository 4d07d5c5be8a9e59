#version 430
// A pixel bounding box of every (particle, camera) silhouette, for count.comp to scan.
//
// Every subdivided vertex is a convex combination of the posed base-mesh (cage) vertices
// (Catmull-Clark weights are non-negative and sum to 1; skinning is linear, body.py), and a
// central projection maps the convex hull of points in front of the camera into the convex
// hull of their projections. So the box of the projected cage vertices holds every covered
// pixel; it is widened by one pixel and clamped to the image. If a cage vertex is nearer than
// z_near the clipped triangles can reach anywhere: the box is the whole image.
//
// One invocation per chunk-local instance i = particle * n_cameras + camera; it loops over
// the cage (a few hundred vertices), so no atomics are needed. Boxes are in tile-local GL
// pixels (x right, y up from the bottom row), inclusive.
#include "glpose_common.glsl"

layout(local_size_x = 64) in;

layout(std140, binding = BINDING_JOINTS) uniform Joints { mat4 joints[MAX_CHUNK * N_JOINTS]; };
layout(std140, binding = BINDING_CAMERAS) uniform Cameras { CameraGL cameras[N_CAMERAS]; };
layout(std430, binding = BINDING_BOXES) writeonly buffer Boxes { ivec4 boxes[]; };
layout(std430, binding = BINDING_CAGE_JOINT) readonly buffer CageJoint { int cage_joint[]; };
layout(std430, binding = BINDING_CAGE) readonly buffer Cage { vec4 cage[]; };

uniform int n_instances;
uniform int n_cameras;
uniform int n_cage;
uniform float z_near;  // metres

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= n_instances) {
        return;
    }
    int p = i / n_cameras;
    CameraGL camera = cameras[i - p * n_cameras];
    vec2 size = vec2(camera.size.xy);
    vec2 lo = vec2(1e30);
    vec2 hi = vec2(-1e30);
    bool behind = false;
    for (int v = 0; v < n_cage; ++v) {
        vec4 clip = camera.clip_from_world * (joints[p * N_JOINTS + cage_joint[v]] * cage[v]);
        behind = behind || clip.w < z_near;
        vec2 px = (clip.xy / max(clip.w, z_near) * 0.5 + 0.5) * size;  // window pixels
        lo = min(lo, px);
        hi = max(hi, px);
    }
    vec2 last = size - 1.0;
    if (behind) {
        boxes[i] = ivec4(0, 0, ivec2(last));
    } else {
        boxes[i] = ivec4(clamp(floor(lo - 0.5) - 1.0, vec2(0.0), last),
                         clamp(ceil(hi - 0.5) + 1.0, vec2(0.0), last));
    }
}
