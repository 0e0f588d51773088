/* gbuffer: the camera block of gbuffer.glsl (gbuffer.h). */
#include "gbuffer.h"

#include <string.h>

#include "shader_shared.h"

void em_gbuffer_camera_block(const em_camera *camera, int width, int height,
                             em_camera_block *block)
{
    memset(block, 0, sizeof *block);
    memcpy(block->view, camera->view, sizeof block->view);
    memcpy(block->projection, camera->projection, sizeof block->projection);
    memcpy(block->position, camera->position, sizeof(float) * 3);
    /* the axes are the rows of the view matrix (cglm: [column][row]) */
    for (int i = 0; i < 3; i++) {
        block->right[i] = camera->view[i][0];
        block->up[i] = camera->view[i][1];
        block->forward[i] = -camera->view[i][2];
    }
    block->focal_size[0] = camera->projection[0][0];
    block->focal_size[1] = camera->projection[1][1];
    block->focal_size[2] = (float)width;
    block->focal_size[3] = (float)height;
}

void em_gbuffer_upload_camera(GLuint buffer, const em_camera *camera, int width, int height)
{
    em_camera_block block;
    em_gbuffer_camera_block(camera, width, height, &block);
    glNamedBufferSubData(buffer, 0, sizeof block, &block);
    glBindBufferBase(GL_UNIFORM_BUFFER, EM_CAMERA_BLOCK_BINDING, buffer);
}
