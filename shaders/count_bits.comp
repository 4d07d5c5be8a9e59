#version 430
// Exact pixel counts of one chunk from the compute rasteriser's coverage bitmasks
// (raster.comp; evaluator.py, raster="compute"): count.comp's job, 32 pixels per word.
// One invocation per (OpenCV row, instance) within the instance's bounding box (bounds.comp,
// which holds every pixel the raster can set): the model pixels, and those of them inside the
// observed silhouette, are the set bits of its row's words, OR-ed with the fixed parts' tile
// of the particle's slot when it has one. An ignored pixel (evaluator.set_ignored) counts in
// neither. The words are zeroed once counted, so the next chunk starts from an empty bitmask
// without clearing the whole buffer.
#include "glpose_common.glsl"

layout(local_size_x = 64) in;

layout(std140, binding = BINDING_CAMERAS) uniform Cameras { CameraGL cameras[N_CAMERAS]; };
layout(std430, binding = BINDING_COUNTS) buffer Counts { uint counts[]; };
layout(std430, binding = BINDING_BOXES) readonly buffer Boxes { ivec4 boxes[]; };
layout(std430, binding = BINDING_FIXED_SLOT) readonly buffer FixedSlot { int fixed_slot[]; };
layout(std430, binding = BINDING_COVERAGE) buffer Coverage { uint coverage[]; };
layout(std430, binding = BINDING_FIXED_COVERAGE) readonly buffer FixedCoverage {
    uint fixed_coverage[];
};
// 2 C tiles of `rows` x `words_per_row` words, OpenCV rows: camera c's observed silhouette
// (set = inside, never where ignored) in tile c, its ignored pixels in tile C + c
layout(std430, binding = BINDING_OBSERVED_BITS) readonly buffer ObservedBits { uint observed[]; };

uniform bool has_observed;
uniform bool has_ignored;
uniform bool has_fixed;  // some particle of the chunk has a slot (else fixed_slot is unset)
uniform int n_cameras;
uniform int count_offset;  // global instance number of the chunk's first instance
uniform int words_per_row;
uniform int rows;

void main() {
    int i = int(gl_WorkGroupID.y);
    ivec4 box = boxes[i];  // tile-local GL pixels, y up, inclusive
    int camera = i % n_cameras;
    int height = cameras[camera].size.y;
    int r = height - 1 - box.w + int(gl_GlobalInvocationID.x);  // OpenCV row
    if (r > height - 1 - box.y) {
        return;
    }
    int slot = has_fixed ? fixed_slot[i / n_cameras] : -1;
    uint tile_words = uint(rows * words_per_row);
    uint row = uint(i) * tile_words + uint(r * words_per_row);
    uint fixed_row = uint(max(slot, 0) * n_cameras + camera) * tile_words
                     + uint(r * words_per_row);
    uint camera_row = uint(camera) * tile_words + uint(r * words_per_row);
    uint ignored_row = camera_row + uint(n_cameras) * tile_words;
    uint model = 0u;
    uint overlap = 0u;
    for (int w = box.x >> 5; w <= (box.z >> 5); ++w) {
        uint bits = coverage[row + uint(w)];
        coverage[row + uint(w)] = 0u;
        if (slot >= 0) {
            bits |= fixed_coverage[fixed_row + uint(w)];
        }
        if (has_ignored) {
            bits &= ~observed[ignored_row + uint(w)];
        }
        model += uint(bitCount(bits));
        if (has_observed) {
            overlap += uint(bitCount(bits & observed[camera_row + uint(w)]));
        }
    }
    int counter = 2 * (count_offset + i);
    if (model > 0u) {
        atomicAdd(counts[counter], model);
    }
    if (overlap > 0u) {
        atomicAdd(counts[counter + 1], overlap);
    }
}
