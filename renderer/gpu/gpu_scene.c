/* gpu_scene: one-time upload of meshes and textures. */
#include "gpu_scene.h"

#include <malloc.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "gl_util.h"

static int mip_levels(int width, int height)
{
    int levels = 1, size = width > height ? width : height;
    while (size > 1) {
        size >>= 1;
        levels++;
    }
    return levels;
}

/* pixels: width x height texels of `format` (GL_RGBA, GL_RG or GL_RED) bytes */
static GLuint upload_pixels(const em_texture *image, const unsigned char *pixels,
                            GLenum internal_format, GLenum format)
{
    GLuint texture;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, mip_levels(image->width, image->height), internal_format,
                       image->width, image->height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture, 0, 0, 0, image->width, image->height, format,
                        GL_UNSIGNED_BYTE, pixels);
    glGenerateTextureMipmap(texture);
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return texture;
}

enum { RED = 1, GREEN = 2, BLUE = 4, ALPHA = 8 };

/* How each image is used: diffuse and emissive maps are sRGB colour; the other maps are
 * linear data, of which shaders/material.glsl reads only some channels (an image may
 * be both, and data of several roles). */
static void image_roles(const em_assets *assets, bool *srgb, unsigned *data_channels)
{
    for (int m = 0; m < assets->model_count; m++) {
        const em_model *model = &assets->models[m];
        for (int i = 0; i < model->material_count; i++) {
            const em_material *material = &model->materials[i];
            int srgb_images[] = {material->diffuse_image, material->emissive_image};
            int opacity = material->opacity_image;
            struct {
                int image;
                unsigned channels;
            } data[] = {
                {material->specular_image, RED},
                {material->normal_image, RED | GREEN}, /* blue is rebuilt from them */
                {material->occlusion_image, RED},
                {material->metallic_roughness_image, GREEN | BLUE},
                {opacity, opacity != EM_NO_IMAGE && assets->images[opacity].has_alpha ? ALPHA
                                                                                      : RED},
            };
            for (size_t k = 0; k < sizeof srgb_images / sizeof srgb_images[0]; k++)
                if (srgb_images[k] != EM_NO_IMAGE)
                    srgb[em_stored_image(assets->images, srgb_images[k])] = true;
            for (size_t k = 0; k < sizeof data / sizeof data[0]; k++)
                if (data[k].image != EM_NO_IMAGE)
                    data_channels[em_stored_image(assets->images, data[k].image)] |=
                        data[k].channels;
        }
    }
}

/* A data map with one or two channels read is stored as R8 or RG8 holding just those,
 * and a swizzle puts each back where the shader reads it: the same texel values (and
 * mipmaps, which GL makes per channel) in a quarter or half of RGBA8's memory (Sponza's
 * 44 normal and metallic-roughness maps: about 120 MB of llvmpipe's texture memory).
 * in_place: the decoded pixels are freed after this, so they are packed where they are
 * (each texel moves down, never over one not yet read), which spares touching a buffer
 * of its own: on this VM fresh memory costs about 3.6 ms a megabyte in page faults. */
static GLuint upload_data_map(const em_texture *image, unsigned channels, bool in_place)
{
    int count = 0, packed_at[4] = {0};
    for (int c = 0; c < 4; c++)
        if (channels & (1u << c))
            packed_at[c] = count++;
    if (count > 2)
        return upload_pixels(image, image->pixels, GL_RGBA8, GL_RGBA);
    size_t texels = (size_t)image->width * (size_t)image->height;
    unsigned char *packed = in_place ? image->pixels : malloc(texels * (size_t)count);
    if (!packed)
        return 0;
    for (size_t t = 0; t < texels; t++)
        for (int c = 0; c < 4; c++)
            if (channels & (1u << c))
                packed[t * (size_t)count + (size_t)packed_at[c]] = image->pixels[t * 4 + (size_t)c];
    GLuint texture = upload_pixels(image, packed, count == 1 ? GL_R8 : GL_RG8,
                                   count == 1 ? GL_RED : GL_RG);
    if (!in_place)
        free(packed);
    GLint swizzle[4] = {GL_ZERO, GL_ZERO, GL_ZERO, GL_ONE};
    for (int c = 0; c < 4; c++)
        if (channels & (1u << c))
            swizzle[c] = packed_at[c] == 0 ? GL_RED : GL_GREEN;
    glTextureParameteriv(texture, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    return texture;
}

/* Decoded pixels come from the decoders' per-thread malloc arenas, whose freed pages
 * glibc keeps resident (no later allocation of this thread reuses them); malloc_trim
 * hands them back. Once per TRIM_BYTES freed: on Sponza every 16 MB peaks 25 MB lower
 * than every 64 MB for the same upload time (436 / 461 MB at 64x36), every 4 MB costs
 * 0.35 s more (the trimmed main arena's pages fault in again). A fixed mmap threshold
 * would do it too, but re-maps (and faults in) stb_image's big temporaries at every
 * decode: measured 64k more page faults on Sponza. */
#define TRIM_BYTES ((size_t)16 << 20)

static void free_pixels(em_texture *image, size_t *freed)
{
    em_texture_release(image);
    *freed += (size_t)image->width * (size_t)image->height * 4;
    if (*freed >= TRIM_BYTES) {
        malloc_trim(0);
        *freed = 0;
    }
}

/* Image by image, each freed right after its upload when release: the GL's copy (with
 * its mipmaps, in main memory on llvmpipe) and the decoded one never all coexist. */
static int upload_textures(em_gpu_scene *gpu, em_assets *assets, bool release)
{
    int images = assets->image_count ? assets->image_count : 1;
    bool *srgb = calloc((size_t)images, sizeof *srgb);
    unsigned *data_channels = calloc((size_t)images, sizeof *data_channels);
    int status = srgb && data_channels ? 0 : -1;
    if (status == 0)
        image_roles(assets, srgb, data_channels);
    size_t freed = 0;
    for (int i = 0; i < assets->image_count && status == 0; i++) {
        em_texture *image = &assets->images[i];
        gpu->opacity_has_alpha[i] = image->has_alpha;
        if (image->same_as != EM_NO_IMAGE) { /* stored before: its textures serve both */
            gpu->srgb_textures[i] = gpu->srgb_textures[image->same_as];
            gpu->linear_textures[i] = gpu->linear_textures[image->same_as];
            continue;
        }
        if (srgb[i])
            gpu->srgb_textures[i] = upload_pixels(image, image->pixels, GL_SRGB8_ALPHA8, GL_RGBA);
        if (data_channels[i] && !(gpu->linear_textures[i] = upload_data_map(image, data_channels[i], release)))
            status = -1;
        if (release)
            free_pixels(image, &freed);
    }
    if (release)
        malloc_trim(0);
    free(srgb);
    free(data_channels);
    return status;
}

static void describe_vertex_layout(GLuint vertex_array)
{
    static const struct {
        GLuint location;
        GLint size;
        size_t offset;
    } attributes[] = {
        {0, 3, offsetof(em_vertex, position)},
        {1, 3, offsetof(em_vertex, normal)},
        {2, 2, offsetof(em_vertex, uv)},
        {3, 4, offsetof(em_vertex, tangent)},
    };
    for (size_t a = 0; a < sizeof attributes / sizeof attributes[0]; a++) {
        glEnableVertexArrayAttrib(vertex_array, attributes[a].location);
        glVertexArrayAttribFormat(vertex_array, attributes[a].location, attributes[a].size,
                                  GL_FLOAT, GL_FALSE, (GLuint)attributes[a].offset);
        glVertexArrayAttribBinding(vertex_array, attributes[a].location, 0);
    }
}

static int upload_model(em_gpu_model *gpu_model, em_model *model, bool release)
{
    long vertices = 0, indices = 0;
    for (int i = 0; i < model->mesh_count; i++) {
        vertices += model->meshes[i].vertex_count;
        indices += model->meshes[i].index_count;
    }
    gpu_model->meshes = calloc(model->mesh_count ? model->mesh_count : 1, sizeof *gpu_model->meshes);
    if (!gpu_model->meshes)
        return -1;
    gpu_model->mesh_count = model->mesh_count;
    glCreateBuffers(1, &gpu_model->vertex_buffer);
    glCreateBuffers(1, &gpu_model->index_buffer);
    glNamedBufferStorage(gpu_model->vertex_buffer, (GLsizeiptr)(vertices ? vertices : 1) * (GLsizeiptr)sizeof(em_vertex), NULL, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(gpu_model->index_buffer, (GLsizeiptr)(indices ? indices : 1) * (GLsizeiptr)sizeof(unsigned), NULL, GL_DYNAMIC_STORAGE_BIT);
    long vertex_at = 0, index_at = 0;
    for (int i = 0; i < model->mesh_count; i++) {
        const em_mesh *mesh = &model->meshes[i];
        glNamedBufferSubData(gpu_model->vertex_buffer, vertex_at * (GLintptr)sizeof(em_vertex),
                             mesh->vertex_count * (GLsizeiptr)sizeof(em_vertex), mesh->vertices);
        glNamedBufferSubData(gpu_model->index_buffer, index_at * (GLintptr)sizeof(unsigned),
                             mesh->index_count * (GLsizeiptr)sizeof(unsigned), mesh->indices);
        gpu_model->meshes[i] = (em_gpu_mesh){(GLint)index_at, mesh->index_count, (GLint)vertex_at};
        vertex_at += mesh->vertex_count;
        index_at += mesh->index_count;
        if (release) {
            em_mesh_release(&model->meshes[i]);
        }
    }
    glCreateVertexArrays(1, &gpu_model->vertex_array);
    glVertexArrayVertexBuffer(gpu_model->vertex_array, 0, gpu_model->vertex_buffer, 0,
                              sizeof(em_vertex));
    glVertexArrayElementBuffer(gpu_model->vertex_array, gpu_model->index_buffer);
    describe_vertex_layout(gpu_model->vertex_array);
    return 0;
}

static bool material_emits(const em_material *m)
{
    return m->emissive_color[0] > 0 || m->emissive_color[1] > 0 || m->emissive_color[2] > 0 ||
           m->emissive_image != EM_NO_IMAGE || m->occlusion_image != EM_NO_IMAGE;
}

static bool scene_has_emission(const em_assets *assets)
{
    for (int m = 0; m < assets->model_count; m++)
        for (int i = 0; i < assets->models[m].material_count; i++)
            if (material_emits(&assets->models[m].materials[i]))
                return true;
    return false;
}

int em_gpu_scene_upload(em_gpu_scene *gpu, em_assets *assets, bool release, em_error *err)
{
    memset(gpu, 0, sizeof *gpu);
    int images = assets->image_count ? assets->image_count : 1;
    gpu->models = calloc(assets->model_count ? assets->model_count : 1, sizeof *gpu->models);
    gpu->srgb_textures = calloc(images, sizeof(GLuint));
    gpu->linear_textures = calloc(images, sizeof(GLuint));
    gpu->opacity_has_alpha = calloc(images, sizeof(bool));
    gpu->image_count = assets->image_count;
    gpu->has_emission = scene_has_emission(assets);
    if (!gpu->models || !gpu->srgb_textures || !gpu->linear_textures || !gpu->opacity_has_alpha)
        return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0, "out of memory uploading the scene");
    for (int m = 0; m < assets->model_count; m++) {
        if (upload_model(&gpu->models[m], &assets->models[m], release))
            return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0, "out of memory uploading %s",
                                assets->models[m].path);
        gpu->model_count = m + 1;
    }
    if (upload_textures(gpu, assets, release))
        return em_error_set(err, EM_EXIT_CONTEXT, NULL, 0, 0, "out of memory uploading the scene");
    if (release)
        em_assets_release(assets); /* the world marked released (each item is freed already) */
    glFinish(); /* the mipmaps are made by then: the upload stage's time is theirs too */
    return em_gl_check_errors("scene upload", err);
}

void em_gpu_scene_warm_up(void)
{
    /* sRGB colour maps and two-channel data maps (normal, metallic-roughness): glTF's */
    static const struct {
        GLenum internal_format, format;
    } formats[] = {{GL_SRGB8_ALPHA8, GL_RGBA}, {GL_RG8, GL_RG}};
    static const unsigned char texels[4 * 4 * 4] = {0};
    for (size_t f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        em_texture image = {.width = 4, .height = 4};
        GLuint texture = upload_pixels(&image, texels, formats[f].internal_format,
                                       formats[f].format);
        glDeleteTextures(1, &texture);
    }
    glFinish();
}

void em_gpu_scene_free(em_gpu_scene *gpu)
{
    for (int m = 0; m < gpu->model_count; m++) {
        em_gpu_model *model = &gpu->models[m];
        glDeleteVertexArrays(1, &model->vertex_array);
        glDeleteBuffers(1, &model->vertex_buffer);
        glDeleteBuffers(1, &model->index_buffer);
        free(model->meshes);
    }
    if (gpu->srgb_textures)
        glDeleteTextures(gpu->image_count, gpu->srgb_textures);
    if (gpu->linear_textures)
        glDeleteTextures(gpu->image_count, gpu->linear_textures);
    free(gpu->models);
    free(gpu->srgb_textures);
    free(gpu->linear_textures);
    free(gpu->opacity_has_alpha);
    memset(gpu, 0, sizeof *gpu);
}
