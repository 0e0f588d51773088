/* ao_reference: ray-traced ambient occlusion, the answer emerald's screen-space AO is
 * measured against (issue 13), and the error metrics of a measurement.
 *
 * Owns: the world-space triangles of a scene's [models] instances at one frame (the same
 * parser, Assimp import and instance matrices the renderer uses), a BVH over them, the
 * cosine-weighted visibility of a point within a distance R (any hit), the closed form
 * of that visibility on a floor beside a vertical face, and the metrics of an AO image
 * against the reference (MAE, RMSE, bias, Pearson r, crease bias, halo bias). No GL. */
#ifndef EM_AO_REFERENCE_H
#define EM_AO_REFERENCE_H

#include <stdbool.h>

typedef struct {
    float lo[3], hi[3];
    /* leaf: triangles [first, first + count); inner: count 0 and first the right child */
    int first, count;
} ao_bvh_node;

typedef struct {
    float (*triangles)[9]; /* world-space corners a, b, c */
    int triangle_count;
    ao_bvh_node *nodes;
    int node_count;
} ao_mesh;

/* Loads SCENE_PATH, imports its models and places every [models] instance as at frame
 * `frame`; [flat] instances are not in the G-buffer and are left out. 0 or -1 (message
 * printed). */
int ao_mesh_from_scene(const char *scene_path, long frame, ao_mesh *mesh);
void ao_mesh_free(ao_mesh *mesh);

/* Cosine-weighted visibility of the hemisphere around unit normal n at p: the fraction
 * of `rays` stratified cosine-distributed rays (rays is rounded down to a square) that
 * travel `radius` without hitting a triangle. seed decorrelates neighbouring pixels. */
double ao_visibility(const ao_mesh *mesh, const float p[3], const float n[3], float radius,
                     int rays, unsigned seed);

/* The answer on an infinite floor at distance d from an infinite vertical face. */
double ao_closed_form(double d, double radius);

/* A frame's G-buffer and AO as read back from emerald's EXR AOVs. */
typedef struct {
    int width, height;
    float *position, *normal; /* xyz per pixel */
    float *depth;             /* view distance along -z */
    bool *covered;
    float *ao, *ao_raw;
    float *lit; /* the beauty image's red (linear HDR) */
} ao_gbuffer;

/* Reads P, N, Z, AO, AO_raw and R of an EXR file written with --exr-float
 * --aov position,normal,depth,ssao,ssao-raw. 0 or -1 (message printed). */
int ao_gbuffer_read(const char *exr_path, ao_gbuffer *g);
void ao_gbuffer_free(ao_gbuffer *g);

/* The reference AO of every covered pixel (1 where not covered). */
void ao_reference_image(const ao_mesh *mesh, const ao_gbuffer *g, float radius, int rays,
                        float *reference);

typedef struct {
    int pixels;          /* covered pixels measured */
    double mae, rmse, bias, pearson_r;
    int crease_pixels;   /* reference < AO_CREASE_BELOW */
    double crease_bias;
    int halo_pixels;     /* open pixels beside a nearer silhouette */
    double halo_bias;
} ao_metrics;

#define AO_CREASE_BELOW 0.7
#define AO_OPEN_ABOVE 0.95
#define AO_HALO_PIXELS 4 /* how far from a nearer silhouette a halo is looked for */

/* Metrics of g's blurred AO (raw: its raw AO) against reference. An open pixel is
 * beside a nearer silhouette when a covered pixel within AO_HALO_PIXELS is nearer to
 * the camera by more than radius and off the pixel's tangent plane (another surface,
 * not its own further on); the reference says open, so any darkening is a halo. */
void ao_measure(const ao_gbuffer *g, const float *reference, bool raw, float radius,
                ao_metrics *m);

/* Whether pixel (x, y) of g is beside a nearer silhouette, as ao_measure decides it. */
bool ao_beside_nearer_silhouette(const ao_gbuffer *g, int x, int y, float radius);

#endif
