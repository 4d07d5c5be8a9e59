#version 430
// The compute rasteriser (evaluator.py, raster="compute"): the silhouettes of a chunk as
// coverage bitmasks, without llvmpipe's draw pipeline. llvmpipe sets up and bins every
// triangle of every view on the calling thread, about 100 ns each, which is most of a draw; a
// compute pass runs on all of its threads, 8 triangles to a SIMD row, and a body's triangles
// cover a few pixels each.
//
// One invocation per (triangle, instance): instance i = first_instance + gl_WorkGroupID.y
// (i = particle * n_cameras + camera, chunk-local), triangle t = gl_GlobalInvocationID.x of the
// `tri` list (indices into the particle's skinned vertices). The triangle is projected with the
// camera's P @ V, clipped against the near plane (w >= z_near, as silhouette.vert's clip
// distance 4), culled unless counter-clockwise in window coordinates (GL's front faces), and
// every pixel whose centre lies inside it or on its edge (GL window coordinates: pixel (x, y)
// has its centre at (x + 0.5, y + 0.5), y up from the bottom row) and inside the camera's image
// gets its bit set. Coverage is OR-ed, so a pixel that several triangles cover is set once and
// no fill rule is needed; only a pixel centre lying on an edge can differ from GL's raster.
//
// Bitmask layout (count_bits.comp reads it): instance i + tile_shift owns a tile of `rows`
// rows (the largest camera's height) of `words_per_row` uint words; a camera's image fills its
// top-left corner in OpenCV row order (row 0 = the top image row, GL row height - 1); bit k of
// word w of a row is pixel x = 32 w + k.
#include "glpose_common.glsl"

layout(local_size_x = 64) in;

layout(std430, binding = BINDING_SKINNED) readonly buffer Skinned { vec4 skinned[]; };
layout(std140, binding = BINDING_CAMERAS) uniform Cameras { CameraGL cameras[N_CAMERAS]; };
layout(std430, binding = BINDING_TRIANGLES) readonly buffer Triangles { uint tri[]; };
layout(std430, binding = BINDING_COVERAGE) buffer Coverage { uint coverage[]; };

uniform int n_vertices;      // K
uniform int n_cameras;       // C
uniform int n_triangles;     // of `tri`
uniform int first_instance;  // chunk-local instance of work group row 0
uniform int tile_shift;      // bitmask tile = instance + tile_shift (the fixed parts' slot)
uniform int words_per_row;
uniform int rows;            // rows per tile: the largest camera's height
uniform float z_near;        // metres along the optical axis

// Set the bits of the pixels of window triangle (a, b, c), counter-clockwise, in `base`'s
// tile of a camera image of `size` pixels.
void fill(vec2 a, vec2 b, vec2 c, ivec2 size, uint base) {
    vec2 lo = min(a, min(b, c));
    vec2 hi = max(a, max(b, c));
    // pixel centres x + 0.5 within [lo, hi], inside the image
    int x0 = max(int(ceil(lo.x - 0.5)), 0);
    int x1 = min(int(floor(hi.x - 0.5)), size.x - 1);
    int y0 = max(int(ceil(lo.y - 0.5)), 0);
    int y1 = min(int(floor(hi.y - 0.5)), size.y - 1);
    if (x0 > x1 || y0 > y1) {
        return;
    }
    vec2 q[3] = vec2[3](a, b, c);
    vec2 e[3] = vec2[3](b - a, c - b, a - c);
    for (int y = y0; y <= y1; ++y) {
        // Inside edge k (from q[k] along e[k]) is e.x (yc - q.y) - e.y (x - q.x) >= 0: a bound
        // on x on this row, from above where e.y > 0 and from below where e.y < 0.
        float yc = float(y) + 0.5;
        float left = float(x0) - 0.5;
        float right = float(x1) + 0.5;
        bool empty = false;
        for (int k = 0; k < 3; ++k) {
            float rhs = e[k].x * (yc - q[k].y);
            if (e[k].y > 0.0) {
                right = min(right, q[k].x + rhs / e[k].y);
            } else if (e[k].y < 0.0) {
                left = max(left, q[k].x + rhs / e[k].y);
            } else if (rhs < 0.0) {
                empty = true;
            }
        }
        int i0 = max(int(ceil(left - 0.5)), x0);
        int i1 = min(int(floor(right - 0.5)), x1);
        if (empty || i0 > i1) {
            continue;
        }
        uint row = base + uint((size.y - 1 - y) * words_per_row);  // OpenCV row
        for (int w = i0 >> 5; w <= (i1 >> 5); ++w) {
            int first = max(i0 - 32 * w, 0);
            int last = min(i1 - 32 * w, 31);
            uint upto = last == 31 ? 0xffffffffu : (1u << uint(last + 1)) - 1u;
            atomicOr(coverage[row + uint(w)], upto & ~((1u << uint(first)) - 1u));
        }
    }
}

vec2 window(vec4 clip, vec2 size) {
    return (clip.xy / clip.w * 0.5 + 0.5) * size;
}

void main() {
    int t = int(gl_GlobalInvocationID.x);
    if (t >= n_triangles) {
        return;
    }
    int instance = first_instance + int(gl_WorkGroupID.y);
    int particle = instance / n_cameras;
    int camera = instance - particle * n_cameras;
    mat4 clip_from_world = cameras[camera].clip_from_world;
    ivec2 size = cameras[camera].size.xy;
    vec2 fsize = vec2(size);
    vec4 v[3];
    int in_front = 0;
    for (int k = 0; k < 3; ++k) {
        v[k] = clip_from_world * skinned[particle * n_vertices + int(tri[3 * t + k])];
        in_front += v[k].w >= z_near ? 1 : 0;
    }
    if (in_front == 0) {
        return;
    }
    uint base = uint(instance + tile_shift) * uint(rows * words_per_row);
    // Clip against w = z_near (Sutherland-Hodgman, one plane): a triangle or a quadrilateral,
    // drawn as a fan, in the triangle's own winding.
    vec2 p[4];
    int n = 0;
    for (int k = 0; k < 3; ++k) {
        vec4 a = v[k];
        vec4 b = v[(k + 1) % 3];
        bool a_in = a.w >= z_near;
        if (a_in) {
            p[n++] = window(a, fsize);
        }
        if (a_in != (b.w >= z_near)) {
            p[n++] = window(mix(a, b, (z_near - a.w) / (b.w - a.w)), fsize);
        }
    }
    // GL culls by the sign of the clipped polygon's window area (counter-clockwise = front).
    float area = 0.0;
    for (int k = 0; k < n; ++k) {
        vec2 a = p[k];
        vec2 b = p[(k + 1) % n];
        area += a.x * b.y - a.y * b.x;
    }
    if (!(area > 0.0)) {
        return;
    }
    fill(p[0], p[1], p[2], size, base);
    if (n == 4) {
        fill(p[0], p[2], p[3], size, base);
    }
}
