// Shared by the silhouette evaluator's shaders (glpose/evaluator.py): buffer binding points,
// the per-camera record and the tile layout of the atlas framebuffer.
//
// Units: world positions in metres; pixel positions in atlas window coordinates (GL: origin
// bottom-left, pixel centres at half-integers). Instances are numbered within a chunk as
// i = particle * n_cameras + camera.

#define BINDING_JOINTS 0       // uniform block, (P, N_JOINTS) mat4: the chunk's world joint transforms
#define BINDING_BLEND_JOINT 1  // (K * BLEND_SLOTS) int: joint of each blend slot
#define BINDING_BLEND_U 2      // (K * BLEND_SLOTS) vec4: blend vector u_kj of each slot
#define BINDING_SKINNED 3      // (P * K) vec4: posed subdivided vertices, world, w = 1
#define BINDING_CAMERAS 4      // uniform block, (C) CameraGL; N_CAMERAS is set by the loader
#define BINDING_COUNTS 5       // (P * C * 2) uint: model pixels, overlap pixels
#define BINDING_BOXES 6        // (P * C) ivec4: pixel bounding box of each instance
#define BINDING_CAGE_JOINT 7   // (N) int: joint of each base-mesh vertex
#define BINDING_CAGE 8         // (N) vec4: base-mesh vertex in its joint's frame, w = 1
#define BINDING_FIXED_SLOT 9   // (P) int: fixed-part slot of each particle of the chunk, -1 none
// the compute rasteriser (raster.comp, count_bits.comp; evaluator.py, raster="compute")
#define BINDING_TRIANGLES 10   // (3 T) uint: vertex indices of the triangles to rasterise
#define BINDING_COVERAGE 11    // coverage bitmask tiles of the chunk's instances (raster.comp)
#define BINDING_FIXED_COVERAGE 12  // coverage bitmask tiles of the fixed parts' slots
#define BINDING_OBSERVED_BITS 13   // (2 C) bitmask tiles: observed silhouettes, ignored pixels

#ifndef N_JOINTS  // joints of the body model (12: the paper's; 18 with legs), set by the loader
#define N_JOINTS 12
#endif

// Per-camera and per-particle records that every invocation reads are uniform blocks, not
// storage buffers: llvmpipe reads dynamically indexed storage buffers several times slower.
struct CameraGL {
    mat4 clip_from_world;  // projection_matrix_gl @ view_matrix_gl of the scaled camera
    ivec4 size;            // x, y: image width and height in pixels; z, w unused
};

uniform ivec2 tile_size;   // pixels: the largest camera image; one tile per instance
uniform int tiles_per_row; // tiles side by side in the atlas

// Bottom-left corner (pixels) of tile `i` of an atlas with `per_row` tiles side by side.
ivec2 tile_origin_in(int i, int per_row) {
    return ivec2(i % per_row, i / per_row) * tile_size;
}

// Bottom-left corner (pixels) of the atlas tile of chunk-local instance `i`.
ivec2 tile_origin(int i) {
    return tile_origin_in(i, tiles_per_row);
}
