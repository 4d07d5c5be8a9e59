#version 430
// Skin every subdivided vertex of every particle once (body.py: p_k = sum_j T_j u_kj), for
// all cameras to share. One invocation per (vertex, particle); a work group holds 64 vertices
// of one particle. BLEND_SLOTS, the most joints of any vertex, is set by the loader.
#include "glpose_common.glsl"

layout(local_size_x = 64) in;

// A uniform block, not a storage buffer: llvmpipe reads dynamically indexed storage buffers
// several times slower (measured: skinning 3x faster). MAX_CHUNK (the most particles per
// chunk) is set by the loader so that the block fits GL_MAX_UNIFORM_BLOCK_SIZE.
layout(std140, binding = BINDING_JOINTS) uniform Joints { mat4 joints[MAX_CHUNK * N_JOINTS]; };
layout(std430, binding = BINDING_BLEND_JOINT) readonly buffer BlendJoint { int blend_joint[]; };
layout(std430, binding = BINDING_BLEND_U) readonly buffer BlendU { vec4 blend_u[]; };
layout(std430, binding = BINDING_SKINNED) writeonly buffer Skinned { vec4 skinned[]; };

uniform int n_vertices;  // K

void main() {
    int k = int(gl_GlobalInvocationID.x);
    int p = int(gl_WorkGroupID.y);
    if (k >= n_vertices) {
        return;
    }
    vec4 position = vec4(0.0);
    for (int m = 0; m < BLEND_SLOTS; ++m) {
        int slot = k * BLEND_SLOTS + m;
        position += joints[p * N_JOINTS + blend_joint[slot]] * blend_u[slot];
    }
    skinned[p * n_vertices + k] = vec4(position.xyz, 1.0);
}
