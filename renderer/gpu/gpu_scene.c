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

/* What each image is used as: image_roles, then pair_maps. */
typedef struct {
    bool *srgb;
    unsigned *data_channels;
    int *partner;     /* pair_maps' candidate: the one image it is read beside */
    int *pair_normal; /* the normal map whose texture holds it (itself for that one), or
                         EM_NO_IMAGE */
} image_uses;

enum { PARTNER_UNSET = -2 }; /* read beside nothing yet; EM_NO_IMAGE: alone, or beside several */

/* One material reads `image` beside `beside` (EM_NO_IMAGE: alone). */
static void propose_partner(int *partner, int image, int beside)
{
    if (image == EM_NO_IMAGE)
        return;
    if (partner[image] == PARTNER_UNSET)
        partner[image] = beside;
    else if (partner[image] != beside)
        partner[image] = EM_NO_IMAGE;
}

/* Whether normal map `normal` and its partner can share a texture: read only together,
 * each for just the channels the pair keeps, of one size. */
static bool packs_pair(const image_uses *u, const em_texture *images, int normal)
{
    int mr = u->partner[normal];
    return mr >= 0 && mr != normal && u->partner[mr] == normal &&
           u->data_channels[normal] == (RED | GREEN) && u->data_channels[mr] == (GREEN | BLUE) &&
           !u->srgb[normal] && !u->srgb[mr] && images[normal].width == images[mr].width &&
           images[normal].height == images[mr].height;
}

/* Most glTF materials read a normal map (R, G) and a metallic-roughness map (G, B) at
 * the same texel. Where two images of the same size are read only as that pair, one
 * RGBA8 texture holds both (the normal map's R, G, then the other's G, B), fetched once
 * a pixel: the same texel values and mipmaps (GL makes them per channel) in the same
 * memory as their two RG8 textures, and a trilinear fetch fewer (bench/sponza.txt's
 * geometry pass at 1280x720 on llvmpipe 87.6 -> 70.6 ms, side by side; bench/README.md). */
static void pair_maps(const em_assets *assets, image_uses *u)
{
    for (int i = 0; i < assets->image_count; i++)
        u->partner[i] = PARTNER_UNSET;
    for (int m = 0; m < assets->model_count; m++)
        for (int i = 0; i < assets->models[m].material_count; i++) {
            const em_material *material = &assets->models[m].materials[i];
            int normal = material->normal_image, mr = material->metallic_roughness_image;
            normal = normal == EM_NO_IMAGE ? EM_NO_IMAGE : em_stored_image(assets->images, normal);
            mr = mr == EM_NO_IMAGE || !material->metallic_roughness
                     ? EM_NO_IMAGE
                     : em_stored_image(assets->images, mr);
            propose_partner(u->partner, normal, mr);
            propose_partner(u->partner, mr, normal);
        }
    for (int i = 0; i < assets->image_count; i++)
        u->pair_normal[i] = EM_NO_IMAGE;
    for (int i = 0; i < assets->image_count; i++)
        if (packs_pair(u, assets->images, i))
            u->pair_normal[i] = u->pair_normal[u->partner[i]] = i;
}

/* A normal map's R, G and a metallic-roughness map's G, B in one RGBA8 texture
 * (pair_maps); in_place as upload_data_map's, in the normal map's pixels. */
static GLuint upload_pair(const em_texture *normal, const em_texture *mr, bool in_place)
{
    size_t texels = (size_t)normal->width * (size_t)normal->height;
    unsigned char *packed = in_place ? normal->pixels : malloc(texels * 4);
    if (!packed)
        return 0;
    for (size_t t = 0; t < texels; t++) {
        packed[t * 4] = normal->pixels[t * 4];
        packed[t * 4 + 1] = normal->pixels[t * 4 + 1];
        packed[t * 4 + 2] = mr->pixels[t * 4 + 1];
        packed[t * 4 + 3] = mr->pixels[t * 4 + 2];
    }
    GLuint texture = upload_pixels(normal, packed, GL_RGBA8, GL_RGBA);
    if (!in_place)
        free(packed);
    return texture;
}

/* Whether stored image i has a data texture made now: its own, or its pair's, made with
 * the later of the two (both decoded by then). */
static bool makes_data_texture(const image_uses *u, int i)
{
    int normal = u->pair_normal[i];
    if (normal == EM_NO_IMAGE)
        return u->data_channels[i] != 0;
    int mr = u->partner[normal];
    return i == (normal > mr ? normal : mr);
}

/* makes_data_texture's texture; false when it cannot be made */
static bool upload_data(em_gpu_scene *gpu, em_assets *assets, const image_uses *u, int i,
                        bool release)
{
    int normal = u->pair_normal[i];
    if (normal == EM_NO_IMAGE)
        return (gpu->linear_textures[i] =
                    upload_data_map(&assets->images[i], u->data_channels[i], release)) != 0;
    gpu->linear_textures[normal] =
        upload_pair(&assets->images[normal], &assets->images[u->partner[normal]], release);
    gpu->metallic_roughness_in_normal[normal] = true;
    return gpu->linear_textures[normal] != 0;
}

/* Image by image, each freed right after its upload when release (a pair after the later
 * of its two): the GL's copy (with its mipmaps, in main memory on llvmpipe) and the
 * decoded one never all coexist. */
static int upload_stored_images(em_gpu_scene *gpu, em_assets *assets, const image_uses *u,
                                bool release)
{
    size_t freed = 0;
    for (int i = 0; i < assets->image_count; i++) {
        em_texture *image = &assets->images[i];
        if (image->same_as != EM_NO_IMAGE)
            continue;
        if (u->srgb[i])
            gpu->srgb_textures[i] = upload_pixels(image, image->pixels, GL_SRGB8_ALPHA8, GL_RGBA);
        int normal = u->pair_normal[i];
        bool makes = makes_data_texture(u, i);
        if (makes && !upload_data(gpu, assets, u, i, release))
            return -1;
        if (!release)
            continue;
        if (normal == EM_NO_IMAGE)
            free_pixels(image, &freed);
        else if (makes) { /* the pair is uploaded: both go */
            free_pixels(&assets->images[normal], &freed);
            free_pixels(&assets->images[u->partner[normal]], &freed);
        }
    }
    if (release)
        malloc_trim(0);
    return 0;
}

static int upload_textures(em_gpu_scene *gpu, em_assets *assets, bool release)
{
    size_t images = (size_t)(assets->image_count ? assets->image_count : 1);
    image_uses u = {calloc(images, sizeof *u.srgb), calloc(images, sizeof *u.data_channels),
                    calloc(images, sizeof *u.partner), calloc(images, sizeof *u.pair_normal)};
    int status = u.srgb && u.data_channels && u.partner && u.pair_normal ? 0 : -1;
    if (status == 0) {
        image_roles(assets, u.srgb, u.data_channels);
        pair_maps(assets, &u);
        status = upload_stored_images(gpu, assets, &u, release);
    }
    for (int i = 0; i < assets->image_count && status == 0; i++) {
        const em_texture *image = &assets->images[i];
        gpu->opacity_has_alpha[i] = image->has_alpha;
        int stored = em_stored_image(assets->images, i); /* its textures serve both */
        gpu->srgb_textures[i] = gpu->srgb_textures[stored];
        gpu->linear_textures[i] = gpu->linear_textures[stored];
        gpu->metallic_roughness_in_normal[i] = gpu->metallic_roughness_in_normal[stored];
    }
    free(u.srgb);
    free(u.data_channels);
    free(u.partner);
    free(u.pair_normal);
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
    gpu->metallic_roughness_in_normal = calloc(images, sizeof(bool));
    gpu->image_count = assets->image_count;
    gpu->has_emission = scene_has_emission(assets);
    if (!gpu->models || !gpu->srgb_textures || !gpu->linear_textures ||
        !gpu->opacity_has_alpha || !gpu->metallic_roughness_in_normal)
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
    /* sRGB colour maps and a normal map with its metallic-roughness map (pair_maps): glTF's */
    static const struct {
        GLenum internal_format, format;
    } formats[] = {{GL_SRGB8_ALPHA8, GL_RGBA}, {GL_RGBA8, GL_RGBA}};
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
    free(gpu->metallic_roughness_in_normal);
    memset(gpu, 0, sizeof *gpu);
}
