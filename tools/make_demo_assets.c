/* make_demo_assets: writes the small models and textures of scenes/demo.txt.
 *
 *   cc -std=c11 -Wall -Wextra -Werror -O2 -o /tmp/mkdemo tools/make_demo_assets.c -lpng -lm
 *   mkdir -p scenes/demo && /tmp/mkdemo scenes/demo
 *
 * Everything is procedural and deterministic: the OBJ files are text with fixed "%.6f"
 * numbers, the PNG files are 8-bit RGB written by libpng without a time chunk, and the only
 * "randomness" is an integer hash of pixel and brick coordinates. Running the program twice
 * gives byte-identical files (for the same libpng/zlib build).
 *
 * Conventions of the output:
 *  - OBJ texture coordinates follow the usual OBJ/OpenGL rule: v = 0 is the bottom row of
 *    the image, v grows upwards.
 *  - every triangle winds counter-clockwise seen from the side its normals point to (the
 *    mesh builder orients each triangle against its vertex normals);
 *  - the normal map is tangent space, OpenGL convention: red = +U (image right),
 *    green = +V (image up), blue = out of the surface; flat = (128, 128, 255).
 *
 * Files written into the folder given as the only argument:
 *   floor.obj floor.mtl floor_diffuse.png
 *   crate.obj crate.mtl crate_diffuse.png crate_specular.png
 *   column.obj column.mtl
 *   wall.obj wall.mtl brick_diffuse.png brick_normal.png
 *   marker.obj
 * Exit status: 0 on success, 1 on any I/O error (the message names the file), 2 on usage. */
#include <errno.h>
#include <math.h>
#include <png.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static const char *g_dir;

/* ------------------------------------------------------------------------ helpers */

static void die(const char *path, const char *what)
{
    fprintf(stderr, "make_demo_assets: %s: %s\n", path, what);
    exit(1);
}

/* The same, with the system's reason (errno) appended. */
static void die_errno(const char *path, const char *what)
{
    fprintf(stderr, "make_demo_assets: %s: %s: %s\n", path, what, strerror(errno));
    exit(1);
}

static void join(char *out, size_t size, const char *name)
{
    int n = snprintf(out, size, "%s/%s", g_dir, name);
    if (n < 0 || (size_t)n >= size)
        die(name, "output path too long");
}

static double clampd(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

static double smoothstep(double e0, double e1, double x)
{
    double t = clampd((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

/* Integer hash (a variant of the "lowbias32" mixer): deterministic noise. */
static unsigned hash3(unsigned a, unsigned b, unsigned c)
{
    unsigned x = a * 0x9E3779B1u ^ (b + 0x7F4A7C15u) * 0x85EBCA77u ^ (c + 0x165667B1u) * 0xC2B2AE3Du;
    x ^= x >> 16;
    x *= 0x7FEB352Du;
    x ^= x >> 15;
    x *= 0x846CA68Bu;
    x ^= x >> 16;
    return x;
}

/* Uniform in [0, 1). */
static double rnd(unsigned a, unsigned b, unsigned c)
{
    return (double)(hash3(a, b, c) >> 8) / 16777216.0;
}

/* Smooth value noise on a periodic lattice (period in cells), in [0, 1). */
static double vnoise(double x, double y, int period, unsigned seed)
{
    int xi = (int)floor(x), yi = (int)floor(y);
    double fx = x - xi, fy = y - yi;
    fx = fx * fx * (3.0 - 2.0 * fx);
    fy = fy * fy * (3.0 - 2.0 * fy);
    int x0 = ((xi % period) + period) % period, y0 = ((yi % period) + period) % period;
    int x1 = (x0 + 1) % period, y1 = (y0 + 1) % period;
    double a = rnd((unsigned)x0, (unsigned)y0, seed), b = rnd((unsigned)x1, (unsigned)y0, seed);
    double c = rnd((unsigned)x0, (unsigned)y1, seed), d = rnd((unsigned)x1, (unsigned)y1, seed);
    return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
}

/* ------------------------------------------------------------------------ text files */

typedef struct {
    FILE *f;
    char path[4096];
} textfile;

static void tf_open(textfile *t, const char *name)
{
    join(t->path, sizeof t->path, name);
    t->f = fopen(t->path, "wb");
    if (!t->f)
        die_errno(t->path, "cannot open for writing");
}

static void tf_printf(textfile *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vfprintf(t->f, fmt, ap);
    va_end(ap);
    if (n < 0)
        die_errno(t->path, "write failed");
}

static void tf_close(textfile *t)
{
    if (fflush(t->f) != 0 || ferror(t->f)) {
        int e = errno;
        fclose(t->f);
        errno = e;
        die_errno(t->path, "write failed");
    }
    if (fclose(t->f) != 0)
        die_errno(t->path, "close failed");
    t->f = NULL;
}

/* "%.6f" without a "-0.000000". */
static double tidy(double x)
{
    return fabs(x) < 5e-7 ? 0.0 : x;
}

/* ------------------------------------------------------------------------ meshes */

enum { MAX_VERTS = 1024, MAX_TRIS = 2048 };

typedef struct {
    double p[MAX_VERTS][3], n[MAX_VERTS][3], uv[MAX_VERTS][2];
    int tri[MAX_TRIS][3];
    int nv, nt;
} mesh;

static mesh g_mesh;

static int add_vertex(mesh *m, double x, double y, double z, double nx, double ny, double nz,
                      double u, double v)
{
    if (m->nv >= MAX_VERTS) {
        fprintf(stderr, "make_demo_assets: internal error: too many vertices\n");
        exit(1);
    }
    double len = sqrt(nx * nx + ny * ny + nz * nz);
    int i = m->nv++;
    m->p[i][0] = x, m->p[i][1] = y, m->p[i][2] = z;
    m->n[i][0] = nx / len, m->n[i][1] = ny / len, m->n[i][2] = nz / len;
    m->uv[i][0] = u, m->uv[i][1] = v;
    return i;
}

/* Adds a triangle, wound counter-clockwise seen from the side its vertex normals point to. */
static void add_tri(mesh *m, int a, int b, int c)
{
    if (m->nt >= MAX_TRIS) {
        fprintf(stderr, "make_demo_assets: internal error: too many triangles\n");
        exit(1);
    }
    double e1[3], e2[3], cr[3], ns[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = m->p[b][k] - m->p[a][k];
        e2[k] = m->p[c][k] - m->p[a][k];
        ns[k] = m->n[a][k] + m->n[b][k] + m->n[c][k];
    }
    cr[0] = e1[1] * e2[2] - e1[2] * e2[1];
    cr[1] = e1[2] * e2[0] - e1[0] * e2[2];
    cr[2] = e1[0] * e2[1] - e1[1] * e2[0];
    int t = m->nt++;
    m->tri[t][0] = a;
    if (cr[0] * ns[0] + cr[1] * ns[1] + cr[2] * ns[2] >= 0.0) {
        m->tri[t][1] = b, m->tri[t][2] = c;
    } else {
        m->tri[t][1] = c, m->tri[t][2] = b;
    }
}

/* A quad a-b-c-d (in order around its edge) as two triangles. */
static void add_quad(mesh *m, int a, int b, int c, int d)
{
    add_tri(m, a, b, c);
    add_tri(m, a, c, d);
}

static void write_obj(const mesh *m, const char *name, const char *mtl_file, const char *mtl,
                      int with_uv, const char *comment)
{
    textfile t;
    tf_open(&t, name);
    tf_printf(&t, "# %s\n# generated by tools/make_demo_assets.c (emerald demo scene)\n", comment);
    tf_printf(&t, "# %d vertices, %d triangles\n", m->nv, m->nt);
    if (mtl_file)
        tf_printf(&t, "mtllib %s\n", mtl_file);
    tf_printf(&t, "o %s\n", mtl ? mtl : "marker");
    for (int i = 0; i < m->nv; i++)
        tf_printf(&t, "v %.6f %.6f %.6f\n", tidy(m->p[i][0]), tidy(m->p[i][1]), tidy(m->p[i][2]));
    if (with_uv)
        for (int i = 0; i < m->nv; i++)
            tf_printf(&t, "vt %.6f %.6f\n", tidy(m->uv[i][0]), tidy(m->uv[i][1]));
    for (int i = 0; i < m->nv; i++)
        tf_printf(&t, "vn %.6f %.6f %.6f\n", tidy(m->n[i][0]), tidy(m->n[i][1]), tidy(m->n[i][2]));
    if (mtl)
        tf_printf(&t, "usemtl %s\n", mtl);
    tf_printf(&t, "s off\n");
    for (int i = 0; i < m->nt; i++) {
        int a = m->tri[i][0] + 1, b = m->tri[i][1] + 1, c = m->tri[i][2] + 1;
        if (with_uv)
            tf_printf(&t, "f %d/%d/%d %d/%d/%d %d/%d/%d\n", a, a, a, b, b, b, c, c, c);
        else
            tf_printf(&t, "f %d//%d %d//%d %d//%d\n", a, a, b, b, c, c);
    }
    tf_close(&t);
}

static void write_text(const char *name, const char *text)
{
    textfile t;
    tf_open(&t, name);
    tf_printf(&t, "%s", text);
    tf_close(&t);
}

/* A grid on a plane: origin o, axes U (width w, nu cells) and V (height h, nv cells),
 * normal n; texture coordinates (s/w * tu, t/h * tv). */
static void grid(mesh *m, const double o[3], const double U[3], const double V[3],
                 const double n[3], double w, double h, int nu, int nvv, double tu, double tv)
{
    int base = m->nv;
    for (int j = 0; j <= nvv; j++)
        for (int i = 0; i <= nu; i++) {
            double s = w * i / nu, t = h * j / nvv;
            add_vertex(m, o[0] + U[0] * s + V[0] * t, o[1] + U[1] * s + V[1] * t,
                       o[2] + U[2] * s + V[2] * t, n[0], n[1], n[2], tu * i / nu, tv * j / nvv);
        }
    for (int j = 0; j < nvv; j++)
        for (int i = 0; i < nu; i++) {
            int a = base + j * (nu + 1) + i;
            add_quad(m, a, a + 1, a + nu + 2, a + nu + 1);
        }
}

static void make_floor(void)
{
    mesh *m = &g_mesh;
    memset(m, 0, sizeof *m);
    /* 60 x 60 at y = 0, U = +X, V = -Z (so the texture's up points away from +Z). */
    const double o[3] = {-30, 0, 30}, U[3] = {1, 0, 0}, V[3] = {0, 0, -1}, n[3] = {0, 1, 0};
    grid(m, o, U, V, n, 60, 60, 8, 8, 6, 6);
    write_obj(m, "floor.obj", "floor.mtl", "floor", 1,
              "floor: 60 x 60 plane at y = 0 facing +Y, 8 x 8 quads, texture tiled 6 x 6");
    write_text("floor.mtl",
               "# floor material, generated by tools/make_demo_assets.c\n"
               "newmtl floor\n"
               "Ka 0.000000 0.000000 0.000000\n"
               "Kd 1.000000 1.000000 1.000000\n"
               "Ks 1.000000 1.000000 1.000000\n"
               "Ns 30\n"
               "illum 2\n"
               "map_Kd floor_diffuse.png\n");
}

static void make_crate(void)
{
    mesh *m = &g_mesh;
    memset(m, 0, sizeof *m);
    /* Per face: normal N, texture axes U (right) and V (up) with U x V = N. */
    static const double face[6][3][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  /* +X */
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},  /* -X */
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  /* +Y */
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},  /* -Y */
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   /* +Z */
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}, /* -Z */
    };
    static const double corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int f = 0; f < 6; f++) {
        const double *N = face[f][0], *U = face[f][1], *V = face[f][2];
        int idx[4];
        for (int c = 0; c < 4; c++) {
            double s = 2 * corner[c][0] - 1, t = 2 * corner[c][1] - 1;
            idx[c] = add_vertex(m, N[0] + U[0] * s + V[0] * t, N[1] + U[1] * s + V[1] * t,
                                N[2] + U[2] * s + V[2] * t, N[0], N[1], N[2], corner[c][0],
                                corner[c][1]);
        }
        add_quad(m, idx[0], idx[1], idx[2], idx[3]);
    }
    write_obj(m, "crate.obj", "crate.mtl", "crate", 1,
              "crate: cube from -1 to 1, 24 vertices, per-face normals, full texture per face");
    write_text("crate.mtl",
               "# crate material, generated by tools/make_demo_assets.c\n"
               "newmtl crate\n"
               "Ka 0.000000 0.000000 0.000000\n"
               "Kd 1.000000 1.000000 1.000000\n"
               "Ks 1.000000 1.000000 1.000000\n"
               "Ns 60\n"
               "illum 2\n"
               "map_Kd crate_diffuse.png\n"
               "map_Ks crate_specular.png\n");
}

static void make_column(void)
{
    mesh *m = &g_mesh;
    memset(m, 0, sizeof *m);
    const int seg = 24;
    const double h = 6.0;
    /* Side: seg + 1 columns of two vertices (the seam is doubled for the texture). */
    int side = m->nv;
    for (int i = 0; i <= seg; i++) {
        double a = 2 * PI * (i % seg) / seg;
        double x = cos(a), z = -sin(a);
        add_vertex(m, x, 0, z, x, 0, z, (double)i / seg, 0);
        add_vertex(m, x, h, z, x, 0, z, (double)i / seg, 1);
    }
    for (int i = 0; i < seg; i++) {
        int a = side + 2 * i;
        add_quad(m, a, a + 2, a + 3, a + 1);
    }
    /* Caps: a centre and a rim of their own, with a flat normal. */
    for (int cap = 0; cap < 2; cap++) {
        double y = cap ? h : 0, ny = cap ? 1 : -1;
        int centre = add_vertex(m, 0, y, 0, 0, ny, 0, 0.5, 0.5);
        int rim = m->nv;
        for (int i = 0; i < seg; i++) {
            double a = 2 * PI * i / seg;
            double x = cos(a), z = -sin(a);
            add_vertex(m, x, y, z, 0, ny, 0, 0.5 + 0.5 * x, 0.5 - 0.5 * z * ny);
        }
        for (int i = 0; i < seg; i++)
            add_tri(m, centre, rim + i, rim + (i + 1) % seg);
    }
    write_obj(m, "column.obj", "column.mtl", "column", 1,
              "column: cylinder radius 1, y from 0 to 6, 24 segments, smooth sides, flat caps");
    write_text("column.mtl",
               "# column material (no texture: the default-map path), "
               "generated by tools/make_demo_assets.c\n"
               "newmtl column\n"
               "Ka 0.000000 0.000000 0.000000\n"
               "Kd 0.420000 0.400000 0.370000\n"
               "Ks 1.000000 1.000000 1.000000\n"
               "Ns 90\n"
               "illum 2\n");
}

static void make_wall(void)
{
    mesh *m = &g_mesh;
    memset(m, 0, sizeof *m);
    /* 12 x 6 at z = 0 facing +Z, U = +X, V = +Y: tangent +X, bitangent +Y. */
    const double o[3] = {-6, 0, 0}, U[3] = {1, 0, 0}, V[3] = {0, 1, 0}, n[3] = {0, 0, 1};
    grid(m, o, U, V, n, 12, 6, 4, 2, 3, 1.5);
    write_obj(m, "wall.obj", "wall.mtl", "wall", 1,
              "wall: 12 x 6 quad facing +Z, x -6..6, y 0..6, 4 x 2 quads, texture tiled 3 x 1.5");
    write_text("wall.mtl",
               "# brick wall material, generated by tools/make_demo_assets.c\n"
               "# map_bump is a tangent-space normal map (OpenGL convention, green = up)\n"
               "newmtl wall\n"
               "Ka 0.000000 0.000000 0.000000\n"
               "Kd 1.000000 1.000000 1.000000\n"
               "Ks 1.000000 1.000000 1.000000\n"
               "Ns 10\n"
               "illum 2\n"
               "map_Kd brick_diffuse.png\n"
               "map_bump brick_normal.png\n");
}

static void make_marker(void)
{
    mesh *m = &g_mesh;
    memset(m, 0, sizeof *m);
    const int slices = 12, stacks = 8;
    int top = add_vertex(m, 0, 1, 0, 0, 1, 0, 0, 0);
    int ring0 = m->nv;
    for (int j = 1; j < stacks; j++) {
        double th = PI * j / stacks;
        for (int i = 0; i < slices; i++) {
            double ph = 2 * PI * i / slices;
            double x = sin(th) * cos(ph), y = cos(th), z = -sin(th) * sin(ph);
            add_vertex(m, x, y, z, x, y, z, 0, 0);
        }
    }
    int bottom = add_vertex(m, 0, -1, 0, 0, -1, 0, 0, 0);
    for (int i = 0; i < slices; i++)
        add_tri(m, top, ring0 + i, ring0 + (i + 1) % slices);
    for (int j = 0; j < stacks - 2; j++)
        for (int i = 0; i < slices; i++) {
            int a = ring0 + j * slices + i, b = ring0 + j * slices + (i + 1) % slices;
            add_quad(m, a, a + slices, b + slices, b);
        }
    int last = ring0 + (stacks - 2) * slices;
    for (int i = 0; i < slices; i++)
        add_tri(m, bottom, last + (i + 1) % slices, last + i);
    write_obj(m, "marker.obj", NULL, NULL, 0,
              "marker: low-poly sphere of radius 1 (12 x 8), normals, no material");
}

/* ------------------------------------------------------------------------ images */

typedef struct {
    int w, h;
    unsigned char *rgb; /* top row first, as in the PNG file */
} image;

static void img_init(image *im, int w, int h)
{
    im->w = w, im->h = h;
    im->rgb = calloc((size_t)w * h * 3, 1);
    if (!im->rgb) {
        fprintf(stderr, "make_demo_assets: out of memory\n");
        exit(1);
    }
}

static void img_set(image *im, int x, int y, double r, double g, double b)
{
    unsigned char *p = im->rgb + ((size_t)y * im->w + x) * 3;
    p[0] = (unsigned char)lround(clampd(r, 0, 1) * 255.0);
    p[1] = (unsigned char)lround(clampd(g, 0, 1) * 255.0);
    p[2] = (unsigned char)lround(clampd(b, 0, 1) * 255.0);
}

static void png_fail(png_structp png, png_const_charp msg)
{
    const char *path = png_get_error_ptr(png);
    fprintf(stderr, "make_demo_assets: %s: libpng: %s\n", path, msg);
    png_longjmp(png, 1);
}

static void png_warn(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static void write_png(image *im, const char *name)
{
    static char path[4096];
    join(path, sizeof path, name);
    FILE *f = fopen(path, "wb");
    if (!f)
        die_errno(path, "cannot open for writing");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, path, png_fail, png_warn);
    if (!png) {
        fclose(f);
        die(path, "png_create_write_struct failed");
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        fclose(f);
        die(path, "png_create_info_struct failed");
    }
    png_bytep *rows = malloc(sizeof *rows * (size_t)im->h);
    if (!rows) {
        png_destroy_write_struct(&png, &info);
        fclose(f);
        die(path, "out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(f);
        free(rows);
        die(path, "write failed");
    }
    for (int y = 0; y < im->h; y++)
        rows[y] = im->rgb + (size_t)y * im->w * 3;
    png_init_io(png, f);
    png_set_compression_level(png, 9);
    png_set_IHDR(png, info, (png_uint_32)im->w, (png_uint_32)im->h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    free(rows);
    if (fflush(f) != 0 || ferror(f)) {
        int e = errno;
        fclose(f);
        errno = e;
        die_errno(path, "write failed");
    }
    if (fclose(f) != 0)
        die_errno(path, "close failed");
    free(im->rgb);
    im->rgb = NULL;
}

/* Floor: 4 x 4 tiles of 64 px (checker of beige and grey stone), dark grout lines. */
static void make_floor_texture(void)
{
    image im;
    img_init(&im, 256, 256);
    for (int y = 0; y < 256; y++)
        for (int x = 0; x < 256; x++) {
            int tx = x / 64, ty = y / 64;
            int lx = x % 64, ly = y % 64;
            /* distance to the nearest tile edge, in pixels (grout is centred on edges) */
            double dx = fmin(lx + 0.5, 64 - (lx + 0.5)), dy = fmin(ly + 0.5, 64 - (ly + 0.5));
            double d = fmin(dx, dy);
            double r, g, b;
            if ((tx + ty) % 2 == 0)
                r = 0.50, g = 0.46, b = 0.39; /* beige */
            else
                r = 0.38, g = 0.38, b = 0.37; /* grey */
            double tile = 0.93 + 0.14 * rnd((unsigned)tx, (unsigned)ty, 11); /* per-tile shade */
            double cloud = 0.85 + 0.3 * vnoise(x / 16.0, y / 16.0, 16, 12);
            double grain = 0.94 + 0.12 * rnd((unsigned)x, (unsigned)y, 13);
            double k = tile * cloud * grain;
            r *= k, g *= k, b *= k;
            double edge = smoothstep(1.5, 3.0, d); /* 0 in the grout, 1 on the tile */
            double gr = 0.22 + 0.04 * rnd((unsigned)x, (unsigned)y, 14);
            r = gr + (r - gr) * edge;
            g = gr * 0.97 + (g - gr * 0.97) * edge;
            b = gr * 0.92 + (b - gr * 0.92) * edge;
            img_set(&im, x, y, r, g, b);
        }
    write_png(&im, "floor_diffuse.png");
}

/* Crate: a metal frame (10 px) around vertical wooden planks, with rivets. */
enum { CRATE = 128, FRAME = 11 };

static int crate_frame(int x, int y)
{
    return x < FRAME || y < FRAME || x >= CRATE - FRAME || y >= CRATE - FRAME;
}

static int crate_rivet(int x, int y)
{
    static const int pos[] = {5, 64, 122};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            if (i == 1 && j == 1)
                continue;
            double dx = x + 0.5 - (pos[i] + 0.5), dy = y + 0.5 - (pos[j] + 0.5);
            if (dx * dx + dy * dy <= 5.0)
                return 1;
        }
    return 0;
}

static void make_crate_textures(void)
{
    image dif, spec;
    img_init(&dif, CRATE, CRATE);
    img_init(&spec, CRATE, CRATE);
    const int planks = 5;
    const double pw = (double)(CRATE - 2 * FRAME) / planks;
    for (int y = 0; y < CRATE; y++)
        for (int x = 0; x < CRATE; x++) {
            double r, g, b, s;
            if (crate_frame(x, y)) {
                /* brushed grey-blue metal, darker towards its inner and outer edges */
                int ex = x < FRAME ? x : (x >= CRATE - FRAME ? CRATE - 1 - x : 99);
                int ey = y < FRAME ? y : (y >= CRATE - FRAME ? CRATE - 1 - y : 99);
                int e = ex < ey ? ex : ey; /* 0 at the outer edge, FRAME-1 at the inner */
                double bevel = (e == 0 || e == FRAME - 1) ? 0.7 : (e == 1 ? 1.15 : 1.0);
                double brush = 0.9 + 0.2 * rnd((unsigned)(x < FRAME || x >= CRATE - FRAME ? x : y),
                                               0, 21);
                double k = bevel * brush;
                r = 0.42 * k, g = 0.44 * k, b = 0.48 * k;
                s = (0.75 + 0.2 * rnd((unsigned)x, (unsigned)y, 22)) * (bevel > 0.8 ? 1.0 : 0.6);
                if (crate_rivet(x, y)) {
                    r = g = b = 0.68;
                    s = 1.0;
                }
            } else {
                double lx = x - FRAME + 0.5;
                int p = (int)(lx / pw);
                double px = lx - p * pw; /* position across the plank */
                double shade = 0.85 + 0.25 * rnd((unsigned)p, 0, 23);
                double grain = 0.5 + 0.5 * sin(px * 1.7 + 6.0 * vnoise(px / 6.0 + p * 7.0,
                                                                        y / 24.0, 64, 24) +
                                               p * 1.3);
                double fine = 0.92 + 0.16 * rnd((unsigned)x, (unsigned)y, 25);
                double k = shade * (0.82 + 0.22 * grain) * fine;
                r = 0.62 * k, g = 0.42 * k, b = 0.22 * k;
                double gap = fmin(px, pw - px); /* dark gaps between planks */
                double gk = 0.35 + 0.65 * smoothstep(0.3, 1.4, gap);
                r *= gk, g *= gk, b *= gk;
                /* nails where the planks meet the frame */
                double nx = px - pw * 0.5, ny1 = y - (FRAME + 5.5), ny2 = y - (CRATE - FRAME - 5.5);
                int nail = nx * nx + ny1 * ny1 <= 2.5 || nx * nx + ny2 * ny2 <= 2.5;
                s = 0.08 + 0.06 * grain;
                if (nail) {
                    r = g = b = 0.55;
                    s = 0.85;
                }
            }
            img_set(&dif, x, y, r, g, b);
            img_set(&spec, x, y, s, s, s);
        }
    write_png(&dif, "crate_diffuse.png");
    write_png(&spec, "crate_specular.png");
}

/* Bricks: 256 x 256, 4 bricks of 64 px across, 8 courses of 32 px, running bond (every
 * other course shifted by half a brick), mortar joints 5 px wide. The same height field
 * gives the diffuse colour's mortar and the normal map. */
enum { BR = 256, BW = 64, BH = 32 };
static double g_height[BR][BR];
static int g_brick[BR][BR]; /* brick id per pixel, -1 in mortar */

static void brick_height(void)
{
    for (int y = 0; y < BR; y++)
        for (int x = 0; x < BR; x++) {
            int row = y / BH;
            double fy = y % BH + 0.5;
            double sx = x + 0.5 + (row % 2 ? BW / 2.0 : 0.0);
            sx = fmod(sx, BR);
            int col = (int)(sx / BW);
            double fx = sx - col * BW;
            double dx = fmin(fx, BW - fx), dy = fmin(fy, BH - fy);
            double d = fmin(dx, dy); /* distance to the brick cell edge */
            /* mortar half-width 2.5 px; bevel from there over 3 px; a little surface relief */
            double h = smoothstep(2.5, 5.5, d);
            double id = row * 4 + col;
            double relief = 0.08 * vnoise(x / 8.0, y / 8.0, 32, 31) +
                            0.04 * rnd((unsigned)x, (unsigned)y, 32);
            double mortar = 0.06 * vnoise(x / 3.0, y / 3.0, 86, 33);
            g_height[y][x] = h > 0.0 ? h * (0.9 + relief) : mortar;
            g_brick[y][x] = d >= 2.5 ? (int)id : -1;
        }
}

static void make_brick_textures(void)
{
    brick_height();
    image dif, nrm;
    img_init(&dif, BR, BR);
    img_init(&nrm, BR, BR);
    for (int y = 0; y < BR; y++)
        for (int x = 0; x < BR; x++) {
            int id = g_brick[y][x];
            double r, g, b;
            if (id < 0) {
                double k = 0.9 + 0.1 * rnd((unsigned)x, (unsigned)y, 41);
                r = 0.62 * k, g = 0.60 * k, b = 0.54 * k; /* light mortar */
            } else {
                double v = rnd((unsigned)id, 0, 42), w = rnd((unsigned)id, 1, 43);
                r = 0.44 + 0.14 * v, g = 0.17 + 0.07 * v + 0.04 * w, b = 0.11 + 0.05 * w;
                double spot = 0.85 + 0.25 * vnoise(x / 5.0, y / 5.0, 52, 44);
                double fine = 0.93 + 0.14 * rnd((unsigned)x, (unsigned)y, 45);
                /* slightly darker, burnt rims */
                double rim = 0.85 + 0.15 * smoothstep(0.55, 0.95, g_height[y][x]);
                double k = spot * fine * rim;
                r *= k, g *= k, b *= k;
            }
            img_set(&dif, x, y, r, g, b);

            /* Normal from the height field by central differences (wrapping: the texture
             * tiles). U = image right, V = image up (row index grows downwards). */
            const double strength = 6.0;
            double hl = g_height[y][(x + BR - 1) % BR], hr = g_height[y][(x + 1) % BR];
            double hu = g_height[(y + BR - 1) % BR][x], hd = g_height[(y + 1) % BR][x];
            double dhdu = (hr - hl) * 0.5, dhdv = (hu - hd) * 0.5;
            double nx = -strength * dhdu, ny = -strength * dhdv, nz = 1.0;
            double len = sqrt(nx * nx + ny * ny + nz * nz);
            nx /= len, ny /= len, nz /= len;
            /* encode so that (0, 0, 1) is exactly (128, 128, 255) */
            unsigned char *p = nrm.rgb + ((size_t)y * BR + x) * 3;
            p[0] = (unsigned char)clampd(floor(128.0 + nx * 127.0 + 0.5), 0, 255);
            p[1] = (unsigned char)clampd(floor(128.0 + ny * 127.0 + 0.5), 0, 255);
            p[2] = (unsigned char)clampd(floor(128.0 + nz * 127.0 + 0.5), 0, 255);
        }
    write_png(&dif, "brick_diffuse.png");
    write_png(&nrm, "brick_normal.png");
}

/* ------------------------------------------------------------------------ main */

int main(int argc, char **argv)
{
    if (argc != 2 || argv[1][0] == '\0') {
        fprintf(stderr, "usage: make_demo_assets OUTPUT_FOLDER\n");
        return 2;
    }
    g_dir = argv[1];
    make_floor();
    make_crate();
    make_column();
    make_wall();
    make_marker();
    make_floor_texture();
    make_crate_textures();
    make_brick_textures();
    return 0;
}
