#version 430
// One instance per (particle, camera) of the chunk: instance i = particle * n_cameras + camera
// = first_instance + gl_InstanceID (a chunk is drawn in a few instanced draws). Its tile is
// i + tile_shift: 0 in the atlas; for the fixed parts of a group, drawn once per camera into
// the fixed-part atlas, the shift puts them into the group's slot.
// The vertex is fetched from the skinned buffer (no vertex attributes; gl_VertexID is the
// index-buffer value), projected with the camera's P @ V and mapped into the instance's tile
// of the atlas. Clip distances 0-3 are the camera's frustum sides (they become the tile's
// edges, so nothing spills into a neighbour), 4 is the near plane. z = 0 for every vertex:
// with depth clamping to the range [d, d] every fragment's depth is then exactly d
// (see glpose/evaluator.py), whatever the interpolation.
#include "glpose_common.glsl"

layout(std430, binding = BINDING_SKINNED) readonly buffer Skinned { vec4 skinned[]; };
layout(std140, binding = BINDING_CAMERAS) uniform Cameras { CameraGL cameras[N_CAMERAS]; };

uniform int n_vertices;  // K
uniform int n_cameras;   // C
uniform vec2 atlas_size; // pixels: the viewport, the batch's tile layout (not the texture)
uniform float z_near;    // metres: the near clipping distance along the optical axis
uniform int first_instance;  // chunk-local instance of this draw's gl_InstanceID 0
uniform int tile_shift;  // tile = instance + tile_shift (0; the fixed-part atlas: its slot)

out gl_PerVertex {
    vec4 gl_Position;
    float gl_ClipDistance[5];
};

void main() {
    int instance = first_instance + gl_InstanceID;
    int particle = instance / n_cameras;
    vec4 world = skinned[particle * n_vertices + gl_VertexID];
    int camera = instance - particle * n_cameras;
    vec4 clip = cameras[camera].clip_from_world * world;

    gl_ClipDistance[0] = clip.w + clip.x;
    gl_ClipDistance[1] = clip.w - clip.x;
    gl_ClipDistance[2] = clip.w + clip.y;
    gl_ClipDistance[3] = clip.w - clip.y;
    gl_ClipDistance[4] = clip.w - z_near;  // clip.w is the depth along the optical axis

    // Camera NDC [-1, 1] -> atlas pixels [origin, origin + size], still homogeneous.
    vec2 origin = vec2(tile_origin(instance + tile_shift));
    vec2 size = vec2(cameras[camera].size.xy);
    vec2 a = size / atlas_size;
    vec2 b = (2.0 * origin + size) / atlas_size - 1.0;
    gl_Position = vec4(clip.xy * a + clip.w * b, 0.0, clip.w);
}
