#version 430
// Exact pixel counts of one chunk, each pixel once however many triangles covered it: a pixel
// of instance i's tile belongs to its silhouette exactly when the draw left depth d there
// (silhouette.frag), i.e. when depth < d + step / 2 = `covered_below`, since all older draws
// left larger depths. One invocation per (pair of tile rows, instance) scans its rows inside
// the instance's bounding box (bounds.comp), 2 x 2 pixels per textureGather, and counts model
// pixels and, where the observed silhouette is set, overlap pixels.
//
// A particle with a fixed-part slot (evaluator.py, "Drawing only what moves") had only its
// moving triangles drawn; its fixed ones were drawn once for its group into tile
// slot * n_cameras + camera of the fixed-part atlas, at a depth below `fixed_covered_below`
// on a cleared (depth 1) tile. A pixel is covered when either raster covers it.
//
// The observed texture holds 1 (silhouette), 0 (background) or, with `has_ignored`, 128/255
// (ignored: evaluator.set_ignored, IGNORED_TEXEL); an ignored pixel counts in neither the
// model nor the overlap.
#include "glpose_common.glsl"

layout(local_size_x = 64) in;

layout(std140, binding = BINDING_CAMERAS) uniform Cameras { CameraGL cameras[N_CAMERAS]; };
layout(std430, binding = BINDING_COUNTS) buffer Counts { uint counts[]; };
layout(std430, binding = BINDING_BOXES) readonly buffer Boxes { ivec4 boxes[]; };
layout(std430, binding = BINDING_FIXED_SLOT) readonly buffer FixedSlot { int fixed_slot[]; };

uniform sampler2D depth;          // the atlas depth buffer, no comparison, NEAREST
uniform sampler2DArray observed;  // R8, layer = camera, row 0 = top image row (OpenCV)
uniform bool has_observed;
uniform bool has_ignored;
uniform float covered_below;
uniform int n_cameras;
uniform int count_offset;  // global instance number of the chunk's first instance
uniform sampler2D fixed_depth;  // the fixed-part atlas depth buffer, no comparison, NEAREST
uniform bool has_fixed;   // some particle of the chunk has a slot (else fixed_slot is unset)
uniform int fixed_tiles_per_row;
uniform float fixed_covered_below;

// textureGather returns the texels (x, y + 1), (x + 1, y + 1), (x + 1, y), (x, y) of the
// 2 x 2 block whose lower-left texel is (x, y).
const ivec4 GATHER_DX = ivec4(0, 1, 1, 0);
const ivec4 GATHER_DY = ivec4(1, 1, 0, 0);

void main() {
    int i = int(gl_WorkGroupID.y);
    ivec4 box = boxes[i];
    int y = box.y + 2 * int(gl_GlobalInvocationID.x);  // tile-local GL row, 0 = bottom
    if (y > box.w) {
        return;
    }
    int camera = i % n_cameras;
    int height = cameras[camera].size.y;
    vec2 atlas = vec2(textureSize(depth, 0));
    vec2 obs_size = vec2(textureSize(observed, 0).xy);
    vec2 origin = vec2(tile_origin(i));
    int slot = has_fixed ? fixed_slot[i / n_cameras] : -1;
    vec2 fixed_atlas = vec2(textureSize(fixed_depth, 0));
    vec2 fixed_origin = vec2(tile_origin_in(max(slot, 0) * n_cameras + camera,
                                            fixed_tiles_per_row));
    // Texels past the box (odd widths or heights) are not counted.
    bvec4 row_in = lessThanEqual(ivec4(y) + GATHER_DY, ivec4(box.w));
    uint model = 0u;
    uint overlap = 0u;
    for (int x = box.x; x <= box.z; x += 2) {
        bvec4 inside = bvec4(uvec4(row_in) & uvec4(lessThanEqual(ivec4(x) + GATHER_DX,
                                                                 ivec4(box.z))));
        // The corner shared by the four texels, in normalised coordinates.
        vec4 z = textureGather(depth, (origin + vec2(x + 1, y + 1)) / atlas);
        bvec4 drawn = lessThan(z, vec4(covered_below));
        if (slot >= 0) {
            vec2 at = (fixed_origin + vec2(x + 1, y + 1)) / fixed_atlas;
            vec4 f = textureGather(fixed_depth, at);
            drawn = bvec4(uvec4(drawn) | uvec4(lessThan(f, vec4(fixed_covered_below))));
        }
        uvec4 covered = uvec4(inside) & uvec4(drawn);
        if (has_observed && any(bvec4(covered))) {
            // OpenCV rows run top-down: GL rows y, y + 1 are rows height - 1 - y, height - 2 - y;
            // the 2 x 2 block with lower-left texel (x, height - 2 - y) holds them, flipped.
            vec2 corner = vec2(x + 1, height - 1 - y) / obs_size;
            vec4 o = textureGather(observed, vec3(corner, camera)).wzyx;
            // Mask gather order: (x, r0), (x + 1, r0), (x + 1, r1), (x, r1) with OpenCV rows
            // r0 = GL row y and r1 = GL row y + 1; reversed it is the depth gather's order.
            if (has_ignored) {  // ignored texels (about 0.5) are neither 0 nor 1
                covered &= uvec4(not(lessThan(abs(o - vec4(0.5)), vec4(0.25))));
            }
            uvec4 both = covered & uvec4(greaterThan(o, vec4(0.75)));
            overlap += both.x + both.y + both.z + both.w;
        }
        model += covered.x + covered.y + covered.z + covered.w;
    }
    int counter = 2 * (count_offset + i);
    if (model > 0u) {
        atomicAdd(counts[counter], model);
    }
    if (overlap > 0u) {
        atomicAdd(counts[counter + 1], overlap);
    }
}
