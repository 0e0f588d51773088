/* ao_reference: the scene's triangles, a BVH, cosine-weighted visibility rays, the
 * closed form and the metrics (ao_reference.h). */
#include "ao_reference.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assets.h"
#include "emerald.h"
#include "frame.h"
#include "options.h"
#include "scene.h"

/* ---------------------------------------------------------------- scene triangles */

static void transform_point(const mat4 m, const float in[3], float out[3])
{
    vec4 p = {in[0], in[1], in[2], 1.0f}, r;
    glm_mat4_mulv((vec4 *)m, p, r);
    memcpy(out, r, 3 * sizeof(float));
}

static int count_triangles(const em_scene *scene, const em_assets *assets)
{
    long total = 0;
    for (int i = 0; i < scene->instance_count; i++) {
        if (scene->instances[i].flat)
            continue;
        const em_model *model = &assets->models[assets->instance_model[i]];
        for (int m = 0; m < model->mesh_count; m++)
            total += model->meshes[m].index_count / 3;
    }
    return (int)total;
}

static void place_triangles(const em_scene *scene, const em_assets *assets,
                            const em_frame_state *state, ao_mesh *mesh)
{
    int t = 0;
    for (int i = 0; i < scene->instance_count; i++) {
        if (scene->instances[i].flat)
            continue;
        const em_model *model = &assets->models[assets->instance_model[i]];
        for (int m = 0; m < model->mesh_count; m++) {
            const em_mesh *em = &model->meshes[m];
            for (int k = 0; k + 2 < em->index_count; k += 3, t++)
                for (int c = 0; c < 3; c++)
                    transform_point(state->instance_matrices[i],
                                    em->vertices[em->indices[k + c]].position,
                                    &mesh->triangles[t][3 * c]);
        }
    }
}

static int build_bvh(ao_mesh *mesh);

int ao_mesh_from_scene(const char *scene_path, long frame, ao_mesh *mesh)
{
    memset(mesh, 0, sizeof *mesh);
    em_scene scene;
    em_assets assets;
    em_frame_state state;
    em_error err = {0};
    memset(&assets, 0, sizeof assets);
    memset(&state, 0, sizeof state);
    int rc = -1;
    if (em_scene_load(scene_path, &scene, &err) || em_scene_resolve_paths(&scene, NULL, 0, &err)) {
        em_error_print(&err);
        return -1;
    }
    if (em_assets_load(&scene, &assets, &err) ||
        em_frame_state_init(&state, &scene, &assets, &err)) {
        em_error_print(&err);
        goto done;
    }
    em_render_options options;
    em_render_options_defaults(&options);
    em_render_options_apply_camera(&options, &scene);
    em_camera_source source;
    em_camera_source_from_scene(&scene, &source);
    em_frame_evaluate(&state, &scene, &assets, &source, &options, frame);
    mesh->triangle_count = count_triangles(&scene, &assets);
    mesh->triangles = malloc(sizeof *mesh->triangles * (size_t)(mesh->triangle_count + 1));
    if (!mesh->triangles)
        goto done;
    place_triangles(&scene, &assets, &state, mesh);
    rc = build_bvh(mesh);
done:
    em_frame_state_free(&state);
    em_assets_free(&assets);
    em_scene_free(&scene);
    if (rc)
        ao_mesh_free(mesh);
    return rc;
}

void ao_mesh_free(ao_mesh *mesh)
{
    free(mesh->triangles);
    free(mesh->nodes);
    memset(mesh, 0, sizeof *mesh);
}

/* ---------------------------------------------------------------- BVH */

enum { LEAF_SIZE = 4 };

static int sort_axis; /* qsort has no context argument */

static float centroid(const float *t, int axis)
{
    return t[axis] + t[3 + axis] + t[6 + axis];
}

static int by_centroid(const void *a, const void *b)
{
    float ca = centroid(*(const float (*)[9])a, sort_axis);
    float cb = centroid(*(const float (*)[9])b, sort_axis);
    return (ca > cb) - (ca < cb);
}

static void bounds_of(const ao_mesh *mesh, int first, int count, float lo[3], float hi[3])
{
    for (int a = 0; a < 3; a++) {
        lo[a] = INFINITY;
        hi[a] = -INFINITY;
    }
    for (int t = first; t < first + count; t++)
        for (int c = 0; c < 9; c++) {
            lo[c % 3] = fminf(lo[c % 3], mesh->triangles[t][c]);
            hi[c % 3] = fmaxf(hi[c % 3], mesh->triangles[t][c]);
        }
}

/* Median split on the longest axis of the node's box. Returns the node index. */
static int build_node(ao_mesh *mesh, int first, int count)
{
    int index = mesh->node_count++;
    ao_bvh_node *node = &mesh->nodes[index];
    bounds_of(mesh, first, count, node->lo, node->hi);
    if (count <= LEAF_SIZE) {
        node->first = first;
        node->count = count;
        return index;
    }
    int axis = 0;
    for (int a = 1; a < 3; a++)
        if (node->hi[a] - node->lo[a] > node->hi[axis] - node->lo[axis])
            axis = a;
    sort_axis = axis;
    qsort(mesh->triangles + first, (size_t)count, sizeof *mesh->triangles, by_centroid);
    int half = count / 2;
    build_node(mesh, first, half); /* the left child follows its parent */
    int right = build_node(mesh, first + half, count - half);
    mesh->nodes[index].first = right;
    mesh->nodes[index].count = 0;
    return index;
}

static int build_bvh(ao_mesh *mesh)
{
    mesh->nodes = malloc(sizeof *mesh->nodes * (size_t)(2 * mesh->triangle_count + 1));
    if (!mesh->nodes)
        return -1;
    if (mesh->triangle_count == 0) {
        mesh->nodes[0] = (ao_bvh_node){{0, 0, 0}, {0, 0, 0}, 0, 0};
        mesh->node_count = 1;
        return 0;
    }
    build_node(mesh, 0, mesh->triangle_count);
    return 0;
}

static bool box_hit(const ao_bvh_node *n, const float o[3], const float inv[3], float t_max)
{
    float t0 = 0.0f, t1 = t_max;
    for (int a = 0; a < 3; a++) {
        float near = (n->lo[a] - o[a]) * inv[a], far = (n->hi[a] - o[a]) * inv[a];
        if (near > far) {
            float s = near;
            near = far;
            far = s;
        }
        t0 = near > t0 ? near : t0;
        t1 = far < t1 ? far : t1;
        if (t0 > t1)
            return false;
    }
    return true;
}

/* Moller-Trumbore, both sides. */
static bool triangle_hit(const float *t, const float o[3], const float d[3], float t_max)
{
    float e1[3], e2[3], s[3], p[3], q[3];
    for (int a = 0; a < 3; a++) {
        e1[a] = t[3 + a] - t[a];
        e2[a] = t[6 + a] - t[a];
        s[a] = o[a] - t[a];
    }
    glm_vec3_cross((float *)d, e2, p);
    float det = glm_vec3_dot(e1, p);
    if (fabsf(det) < 1e-12f)
        return false;
    float inv = 1.0f / det;
    float u = glm_vec3_dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f)
        return false;
    glm_vec3_cross(s, e1, q);
    float v = glm_vec3_dot((float *)d, q) * inv;
    if (v < 0.0f || u + v > 1.0f)
        return false;
    float distance = glm_vec3_dot(e2, q) * inv;
    return distance > 0.0f && distance < t_max;
}

static bool any_hit(const ao_mesh *mesh, const float o[3], const float d[3], float t_max)
{
    float inv[3];
    for (int a = 0; a < 3; a++)
        inv[a] = 1.0f / (fabsf(d[a]) > 1e-20f ? d[a] : copysignf(1e-20f, d[a]));
    int stack[128], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const ao_bvh_node *n = &mesh->nodes[stack[--top]];
        if (!box_hit(n, o, inv, t_max))
            continue;
        if (n->count > 0) {
            for (int t = n->first; t < n->first + n->count; t++)
                if (triangle_hit(mesh->triangles[t], o, d, t_max))
                    return true;
        } else if (top + 2 <= 128) {
            stack[top++] = n->first;                      /* right */
            stack[top++] = (int)(n - mesh->nodes) + 1;    /* left */
        }
    }
    return false;
}

/* ---------------------------------------------------------------- visibility */

static float random01(unsigned *state)
{
    /* xorshift32: enough for jittering strata */
    unsigned x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    return (float)(x >> 8) / 16777216.0f;
}

static void tangent_frame(const float n[3], float t[3], float b[3])
{
    float up[3] = {0, 1, 0};
    if (fabsf(n[1]) > 0.9f)
        memcpy(up, (float[3]){1, 0, 0}, sizeof up);
    glm_vec3_cross(up, (float *)n, t);
    glm_vec3_normalize(t);
    glm_vec3_cross((float *)n, t, b);
}

double ao_visibility(const ao_mesh *mesh, const float p[3], const float n[3], float radius,
                     int rays, unsigned seed)
{
    int side = (int)sqrt((double)rays);
    if (side < 1)
        side = 1;
    float t[3], b[3], origin[3];
    tangent_frame(n, t, b);
    /* off the surface, so that the ray does not hit the triangle it starts on */
    float offset = 1e-3f * radius;
    for (int a = 0; a < 3; a++)
        origin[a] = p[a] + n[a] * offset;
    unsigned state = seed * 2654435761u + 1u;
    int open = 0;
    for (int i = 0; i < side; i++)
        for (int j = 0; j < side; j++) {
            float u1 = ((float)i + random01(&state)) / (float)side;
            float u2 = ((float)j + random01(&state)) / (float)side;
            float r = sqrtf(u1), phi = 2.0f * (float)M_PI * u2;
            float x = r * cosf(phi), y = r * sinf(phi), z = sqrtf(fmaxf(0.0f, 1.0f - u1));
            float d[3];
            for (int a = 0; a < 3; a++)
                d[a] = x * t[a] + y * b[a] + z * n[a];
            open += !any_hit(mesh, origin, d, radius - offset);
        }
    return (double)open / (double)(side * side);
}

double ao_closed_form(double d, double radius)
{
    double a = d / radius;
    if (a >= 1.0)
        return 1.0;
    return 1.0 - (acos(a) - a * sqrt(1.0 - a * a)) / M_PI;
}

void ao_reference_image(const ao_mesh *mesh, const ao_gbuffer *g, float radius, int rays,
                        float *reference)
{
    for (int i = 0; i < g->width * g->height; i++)
        reference[i] = g->covered[i] ? (float)ao_visibility(mesh, &g->position[3 * i],
                                                            &g->normal[3 * i], radius, rays,
                                                            (unsigned)i)
                                     : 1.0f;
}

/* ---------------------------------------------------------------- G-buffer */

static float *copy_channel(const em_image *image, const char *name, int stride, int offset,
                           float *into)
{
    int c = em_image_find_channel(image, name);
    if (c < 0)
        return NULL;
    for (int i = 0; i < image->width * image->height; i++)
        into[i * stride + offset] = image->channels[c].values[i];
    return into;
}

int ao_gbuffer_read(const char *exr_path, ao_gbuffer *g)
{
    memset(g, 0, sizeof *g);
    em_image image;
    em_error err = {0};
    if (em_image_load(exr_path, &image, &err)) {
        em_error_print(&err);
        return -1;
    }
    size_t n = (size_t)image.width * (size_t)image.height;
    g->width = image.width;
    g->height = image.height;
    g->position = malloc(3 * n * sizeof(float));
    g->normal = malloc(3 * n * sizeof(float));
    g->depth = malloc(n * sizeof(float));
    g->ao = malloc(n * sizeof(float));
    g->ao_raw = malloc(n * sizeof(float));
    g->covered = malloc(n * sizeof(bool));
    g->lit = malloc(n * sizeof(float));
    static const char *const axes[3] = {"X", "Y", "Z"};
    bool ok = g->position && g->normal && g->depth && g->ao && g->ao_raw && g->covered && g->lit;
    for (int a = 0; ok && a < 3; a++) {
        char name[8];
        snprintf(name, sizeof name, "P.%s", axes[a]);
        ok = copy_channel(&image, name, 3, a, g->position) != NULL;
        snprintf(name, sizeof name, "N.%s", axes[a]);
        ok = ok && copy_channel(&image, name, 3, a, g->normal) != NULL;
    }
    ok = ok && copy_channel(&image, "Z", 1, 0, g->depth) &&
         copy_channel(&image, "AO.Y", 1, 0, g->ao) &&
         copy_channel(&image, "AO_raw.Y", 1, 0, g->ao_raw) &&
         copy_channel(&image, "R", 1, 0, g->lit);
    em_image_free(&image);
    if (!ok) {
        fprintf(stderr, "ao_reference: %s lacks P, N, Z, AO, AO_raw or R\n", exr_path);
        ao_gbuffer_free(g);
        return -1;
    }
    for (size_t i = 0; i < n; i++) {
        float *nv = &g->normal[3 * i];
        float length = sqrtf(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
        g->covered[i] = length > 0.5f; /* the background's normal is cleared to 0 */
        if (g->covered[i])
            for (int a = 0; a < 3; a++)
                nv[a] /= length;
    }
    return 0;
}

void ao_gbuffer_free(ao_gbuffer *g)
{
    free(g->position);
    free(g->normal);
    free(g->depth);
    free(g->covered);
    free(g->ao);
    free(g->ao_raw);
    free(g->lit);
    memset(g, 0, sizeof *g);
}

/* ---------------------------------------------------------------- metrics */

bool ao_beside_nearer_silhouette(const ao_gbuffer *g, int x, int y, float radius)
{
    int i = y * g->width + x;
    float depth = g->depth[i];
    const float *p = &g->position[3 * i], *n = &g->normal[3 * i];
    for (int dy = -AO_HALO_PIXELS; dy <= AO_HALO_PIXELS; dy++)
        for (int dx = -AO_HALO_PIXELS; dx <= AO_HALO_PIXELS; dx++) {
            int qx = x + dx, qy = y + dy;
            if (qx < 0 || qy < 0 || qx >= g->width || qy >= g->height)
                continue;
            int q = qy * g->width + qx;
            if (!g->covered[q] || g->depth[q] >= depth - radius)
                continue;
            const float *o = &g->position[3 * q];
            float plane = n[0] * (o[0] - p[0]) + n[1] * (o[1] - p[1]) + n[2] * (o[2] - p[2]);
            if (fabsf(plane) > 0.25f * radius) /* not the pixel's own surface further on */
                return true;
        }
    return false;
}

void ao_measure(const ao_gbuffer *g, const float *reference, bool raw, float radius,
                ao_metrics *m)
{
    memset(m, 0, sizeof *m);
    const float *ao = raw ? g->ao_raw : g->ao;
    double sum_a = 0, sum_r = 0, sum_aa = 0, sum_rr = 0, sum_ar = 0, abs_sum = 0, sq_sum = 0;
    double crease_sum = 0, halo_sum = 0;
    for (int y = 0; y < g->height; y++)
        for (int x = 0; x < g->width; x++) {
            int i = y * g->width + x;
            if (!g->covered[i])
                continue;
            double a = ao[i], r = reference[i], e = a - r;
            m->pixels++;
            sum_a += a;
            sum_r += r;
            sum_aa += a * a;
            sum_rr += r * r;
            sum_ar += a * r;
            abs_sum += fabs(e);
            sq_sum += e * e;
            if (r < AO_CREASE_BELOW) {
                m->crease_pixels++;
                crease_sum += e;
            }
            if (r > AO_OPEN_ABOVE && ao_beside_nearer_silhouette(g, x, y, radius)) {
                m->halo_pixels++;
                halo_sum += e;
            }
        }
    if (m->pixels == 0)
        return;
    double n = m->pixels;
    m->mae = abs_sum / n;
    m->rmse = sqrt(sq_sum / n);
    m->bias = (sum_a - sum_r) / n;
    double cov = sum_ar / n - (sum_a / n) * (sum_r / n);
    double var_a = sum_aa / n - (sum_a / n) * (sum_a / n);
    double var_r = sum_rr / n - (sum_r / n) * (sum_r / n);
    m->pearson_r = var_a > 0 && var_r > 0 ? cov / sqrt(var_a * var_r) : 0;
    m->crease_bias = m->crease_pixels ? crease_sum / m->crease_pixels : 0;
    m->halo_bias = m->halo_pixels ? halo_sum / m->halo_pixels : 0;
}
