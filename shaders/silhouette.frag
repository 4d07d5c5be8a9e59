#version 430
// The model silhouette is recorded in the depth buffer only: every fragment of a draw has
// the same depth d, the depth test is LESS with writes on and runs before this shader
// (early_fragment_tests), so a pixel covered in this draw holds d and every other pixel an
// older, larger depth. count.comp then counts the pixels at depth d. The shader itself does
// nothing in the fitting path; with WRITE_MASK (tests, debug dumps) it also writes the R8
// model mask, which is read back and compared with the counts.
layout(early_fragment_tests) in;

#ifdef WRITE_MASK
layout(location = 0) out float mask;
#endif

void main() {
#ifdef WRITE_MASK
    mask = 1.0;
#endif
}
