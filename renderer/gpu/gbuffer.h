/* gbuffer: the C side of shaders/gbuffer.glsl: the formats of the G-buffer's geometry
 * targets (view depth with shininess, octahedral normal) and the per-frame camera block
 * from which the shaders reconstruct world positions. The layout itself is written in
 * pipeline.h's table and in gbuffer.glsl, nowhere else.
 *
 * A colour target of linear view depth, not the hardware depth buffer: float32 window
 * depth steps by 2^-24 near 1, which at view depth z is z^2 / near * 2^-24 in z: with
 * near 0.1 a surface 900 units away (far 1000) would be placed to ~0.5 units, 5e-4 of
 * its distance, over the 1e-4 that EXR P must keep. Linear float32 depth keeps 6e-8.
 * Shininess shares the target (RG32F) rather than a seventh R16F attachment: measured,
 * the extra attachment cost the geometry pass more than the wider texel (bench/README.md).
 *
 * Octahedral normals in RG16_SNORM: 16 bits per axis, the finest two-channel format
 * every reader can fetch unfiltered (RG16F would step by 2^-11 near 1). Over 4 million
 * random unit normals, encoded, rounded to 16-bit SNORM and decoded as gbuffer.glsl
 * does, the largest angle to the original was 0.0037 degrees; the RGBA16F normal it
 * replaces (half floats, not renormalised) was off by up to 0.023 degrees. */
#ifndef EM_GBUFFER_H
#define EM_GBUFFER_H

#include <epoxy/gl.h>

#include "camera.h"

#define EM_GBUFFER_VIEW_DEPTH_FORMAT GL_RG32F /* view depth (0 = background), shininess */
#define EM_GBUFFER_NORMAL_FORMAT GL_RG16_SNORM

/* std140 mirror of gbuffer.glsl's EmCamera block. */
typedef struct {
    float view[16];
    float projection[16];
    float position[4];
    float right[4], up[4], forward[4]; /* world axes of the view */
    float focal_size[4];               /* projection[0][0], [1][1], target width, height */
} em_camera_block;

/* Fills the block for a camera and render-target size. */
void em_gbuffer_camera_block(const em_camera *camera, int width, int height,
                             em_camera_block *block);

/* Uploads the block into buffer (at least sizeof(em_camera_block) bytes) and binds it
 * at EM_CAMERA_BLOCK_BINDING. */
void em_gbuffer_upload_camera(GLuint buffer, const em_camera *camera, int width, int height);

#endif
