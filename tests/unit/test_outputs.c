/* Every buffer out, through the real binary: the forward mode agrees with deferred, the
 * buffer views and PNG AOVs show their documented visualisations, EXR files carry the
 * raw values and the header, PNG bit depth / transfer / text chunks, tone mapping and
 * exposure, and the contact sheet. Known answers come from a plane facing one light. */
#include <math.h>

#include "exr.h"
#include "render_util.h"
#include "tap.h"

#define SIZE 65 /* odd: the centre pixel sits on the optical axis, on the plane's origin */

static const char *folder;

static const char PLANE_OBJ[] =
    "mtllib plane.mtl\n"
    "v -50 -50 0\nv 50 -50 0\nv 50 50 0\nv -50 50 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
    "usemtl surface\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";

/* Camera 10 units in front of the plane, light straight ahead of the centre. */
static const char PLANE_SCENE[] =
    "[camera]\nposition 0 0 10\nlook_at 0 0 0\n"
    "[lights]\n0 0 4 | %s\n"
    "[models]\nplane.obj 0 0 0 | 0 0 0 | 1 | -1 0 | 0\n";

static void write_plane_scene(const char *name, const char *light_color)
{
    char scene[512];
    snprintf(scene, sizeof scene, PLANE_SCENE, light_color);
    write_text_file(folder, name, scene);
}

/* Linear value of the centre pixel: ambient + attenuated diffuse + specular (N.L = V.R = 1),
 * Kd 0.5 as the G-buffer stores it, specular = the sRGB code of Kd's red (188). */
static double centre_linear(double light)
{
    double albedo = stored_albedo(0.5);
    double specular = stored_specular(srgb_encode(0.5));
    double attenuation = 1.0 / (1.0 + 0.001 * 4 + 0.0008 * 16);
    return 0.05 * albedo + attenuation * (1.0 + specular) * light * albedo;
}

static int render(const char *arguments)
{
    return run_emerald("render %s/plane.txt -s %dx%d --ssao off -q %s", folder, SIZE, SIZE, arguments);
}

static const unsigned char *centre_of(const char *name, test_image *image)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    if (read_png_rgb(path, image))
        return NULL;
    return pixel_at(image, SIZE / 2, SIZE / 2);
}

/* ---------------------------------------------------------------- modes and PNG AOVs */

static void test_views(void)
{
    test_image image;
    const unsigned char *p;
    TAP_OK(render("--mode normal -o ${T}/view_normal.png") == 0, "--mode normal renders");
    p = centre_of("view_normal.png", &image);
    TAP_OK(p && p[0] == 128 && p[1] == 128 && p[2] == 255,
           "--mode normal: the plane's +Z normal is (128, 128, 255)");
    if (p)
        free(image.rgb);
    TAP_OK(render("--aov normal,depth,albedo --depth-range 0,20 -o ${T}/aov.png") == 0,
           "--aov writes PNG AOVs");
    p = centre_of("aov.depth.png", &image);
    TAP_NEAR(p ? p[0] : -1, 127.5, 1.0, "depth 10 over --depth-range 0,20 is mid-grey");
    if (p)
        free(image.rgb);
    p = centre_of("aov.normal.png", &image);
    TAP_OK(p && p[2] == 255, "frame_NNNN.normal.png sits beside the frame");
    if (p)
        free(image.rgb);
    p = centre_of("aov.albedo.png", &image);
    TAP_NEAR(p ? p[1] : -1, round(srgb_encode(stored_albedo(0.5)) * 255), 0.5,
             "the albedo AOV shows the sRGB-encoded albedo");
    if (p)
        free(image.rgb);
}

/* ---------------------------------------------------------------- forward */

static double psnr(const test_image *a, const test_image *b)
{
    double squared = 0;
    size_t samples = (size_t)a->width * a->height * 3;
    for (size_t i = 0; i < samples; i++) {
        double d = (double)a->rgb[i] - b->rgb[i];
        squared += d * d;
    }
    double mse = squared / samples;
    return mse == 0 ? INFINITY : 10 * log10(255.0 * 255.0 / mse);
}

static void test_forward_matches_deferred(void)
{
    const char *demo_args = "scenes/demo.txt -f 0,60,150 -s 320x180 --ssao off -q";
    int rc = run_emerald("render %s -o %s/deferred_####.png", demo_args, folder) |
             run_emerald("render %s --mode forward -o %s/forward_####.png", demo_args, folder);
    TAP_OK(rc == 0, "the demo renders deferred and forward");
    static const char *const frames[] = {"0000", "0060", "0150"};
    for (int f = 0; f < 3 && rc == 0; f++) {
        char a[1024], b[1024];
        snprintf(a, sizeof a, "%s/deferred_%s.png", folder, frames[f]);
        snprintf(b, sizeof b, "%s/forward_%s.png", folder, frames[f]);
        test_image deferred, forward;
        if (read_png_rgb(a, &deferred) || read_png_rgb(b, &forward)) {
            TAP_OK(0, "frame %s read back", frames[f]);
            continue;
        }
        double db = psnr(&deferred, &forward);
        TAP_OK(db >= 45.0, "demo frame %s: forward and deferred agree to %.1f dB (>= 45)", frames[f], db);
        free(deferred.rgb);
        free(forward.rgb);
    }
}

/* ---------------------------------------------------------------- EXR */

static float exr_centre(const em_image *image, const char *channel)
{
    return em_image_value(image, channel, SIZE / 2, SIZE / 2);
}

static int exrheader_says(const char *file, const char *words)
{
    char command[1024];
    snprintf(command, sizeof command, "exrheader %s/%s | grep -q -- '%s'", folder, file, words);
    return system(command) == 0;
}

/* exrheader lists channels as "    NAME, 16-bit floating-point, sampling 1 1". */
static int exrheader_says_channel(const char *file, const char *channel, const char *type)
{
    char command[1024];
    snprintf(command, sizeof command, "exrheader %s/%s | grep -q -- '^ *%s, %s'", folder, file,
             channel, type);
    return system(command) == 0;
}

static void test_exr(void)
{
    TAP_OK(render("--aov all -f 3 -o ${T}/frame_####.exr") == 0, "EXR output with every AOV");
    em_image image;
    em_error err = {0};
    char path[1024];
    snprintf(path, sizeof path, "%s/frame_0003.exr", folder);
    int rc = em_exr_read(path, &image, &err);
    /* issue 14: "all" has the ids (3) and motion (2) too */
    /* issue 14: "all" has the ids (3) and motion (2) too; issue 11 emission (3) */
    TAP_OK(rc == 0 && image.channel_count == 4 + 3 + 3 + 3 + 5 + 3 + 2 + 3,
           "the file reads back with 26 channels: %s",
           rc ? err.message : "ok");
    /* a file that did not read is an empty image: every channel check below fails (NaN)
     * rather than vanishing */
    TAP_NEAR(exr_centre(&image, "N.Z"), 1.0, 1e-3, "N.Z of the plane is 1 (raw unit normal)");
    TAP_NEAR(exr_centre(&image, "Z"), 10.0, 0.01, "Z is the linear view depth: 10");
    TAP_NEAR(exr_centre(&image, "P.X"), 0.0, 0.01, "P is the world position: the origin");
    TAP_NEAR(exr_centre(&image, "AO.Y"), 1.0, 1e-3, "AO.Y is 1 with SSAO off");
    /* 0.001: two steps of the half float it is stored in */
    TAP_NEAR(exr_centre(&image, "G"), centre_linear(0.5), 0.001, "G keeps the linear lit value");
    TAP_NEAR(exr_centre(&image, "A"), 1.0, 1e-6, "A is coverage");
    em_image_free(&image);
    /* issue 14: data channels (P, Z) float by default, colour and the others half */
    TAP_OK(exrheader_says_channel("frame_0003.exr", "P.X", "32-bit floating-point") &&
               exrheader_says_channel("frame_0003.exr", "Z", "32-bit floating-point"),
           "data channels (P, Z) are 32-bit float by default");
    TAP_OK(exrheader_says_channel("frame_0003.exr", "R", "16-bit floating-point") &&
               exrheader_says_channel("frame_0003.exr", "N.X", "16-bit floating-point") &&
               exrheader_says_channel("frame_0003.exr", "AO.Y", "16-bit floating-point"),
           "colour and other channels (R, N, AO) are half by default");
    TAP_OK(render("--aov position,normal --exr-half -o ${T}/half.exr") == 0 &&
               exrheader_says_channel("half.exr", "P.X", "16-bit floating-point") &&
               !exrheader_says("half.exr", "32-bit floating-point"),
           "--exr-half makes every channel half, P included");
    TAP_OK(render("--aov position,normal --exr-float -o ${T}/allfloat.exr") == 0 &&
               exrheader_says_channel("allfloat.exr", "N.X", "32-bit floating-point") &&
               !exrheader_says("allfloat.exr", "16-bit floating-point"),
           "--exr-float makes every channel float");
    /* OpenEXRCore 3.1 (Debian 12) declares DWA but cannot encode it: then the option
     * must be refused before rendering, with a usage error that says why. */
    if (em_exr_can_compress(EM_EXR_DWAA) && em_exr_can_compress(EM_EXR_DWAB))
        TAP_OK(render("--exr-compression dwaa -o ${T}/dwaa.exr") == 0 &&
                   exrheader_says("dwaa.exr", "compression (type compression): dwa, small scanline blocks") &&
                   render("--exr-compression dwab -o ${T}/dwab.exr") == 0 &&
                   exrheader_says("dwab.exr", "compression (type compression): dwa, medium scanline blocks"),
               "--exr-compression dwaa and dwab");
    else
        TAP_OK(render("--exr-compression dwaa -o ${T}/dwaa.exr") == 2,
               "--exr-compression dwaa: refused (exit 2) by an OpenEXRCore that cannot write it");
    TAP_OK(em_exr_can_compress(EM_EXR_ZIP) && em_exr_can_compress(EM_EXR_PIZ),
           "zip and piz can be written");
    TAP_OK(exrheader_says("frame_0003.exr", "worldToCamera (type m44f)") &&
               exrheader_says("frame_0003.exr", "worldToNDC (type m44f)"),
           "the header carries the camera matrices");
    TAP_OK(exrheader_says("frame_0003.exr", "emerald:frame (type int): 3") &&
               exrheader_says("frame_0003.exr", "emerald:time (type double): 0.3") &&
               exrheader_says("frame_0003.exr", "software (type string): \"emerald"),
           "the header carries frame, time and software");
    TAP_OK(render("--exr-float --exr-compression piz -o ${T}/float.exr") == 0 &&
               exrheader_says("float.exr", "32-bit floating-point") && exrheader_says("float.exr", "piz"),
           "--exr-float and --exr-compression piz");
    TAP_OK(render("--exr-compression none -o ${T}/none.exr") == 0 &&
               exrheader_says("none.exr", "compression (type compression): none"),
           "--exr-compression none");
}

/* ---------------------------------------------------------------- PNG and tone mapping */

static void test_png_formats(void)
{
    char path[1024];
    /* linear transfer, so libpng's 16-bit "linear" read converts nothing */
    TAP_OK(render("--bit-depth 16 --transfer linear -o ${T}/deep.png") == 0, "--bit-depth 16 renders");
    snprintf(path, sizeof path, "%s/deep.png", folder);
    png_image png = {.version = PNG_IMAGE_VERSION};
    int opened = png_image_begin_read_from_file(&png, path);
    TAP_OK(opened && (png.format & PNG_FORMAT_FLAG_LINEAR), "the PNG has 16-bit samples");
    png.format = PNG_FORMAT_LINEAR_RGB;
    unsigned short *deep = malloc(PNG_IMAGE_SIZE(png));
    int read = opened && deep && png_image_finish_read(&png, NULL, deep, 0, NULL);
    double centre = read ? deep[((SIZE / 2) * SIZE + SIZE / 2) * 3 + 1] : -1;
    TAP_NEAR(centre, centre_linear(0.5) * 65535, 0.008 * 65535,
             "16-bit samples hold the value with 16-bit precision");
    png_image_free(&png);
    free(deep);

    test_image image;
    TAP_OK(render("--transfer linear -o ${T}/linear.png") == 0, "--transfer linear renders");
    const unsigned char *p = centre_of("linear.png", &image);
    TAP_NEAR(p ? p[1] : -1, centre_linear(0.5) * 255, 2.0, "--transfer linear stores the linear value");
    if (p)
        free(image.rgb);
    char command[1024];
    snprintf(command, sizeof command,
             "grep -a -q Software %s/linear.png && grep -a -q Source %s/linear.png && "
             "grep -a -q Frame %s/linear.png && grep -a -q Time %s/linear.png",
             folder, folder, folder, folder);
    TAP_OK(system(command) == 0, "PNG text chunks: Software, Source, Frame, Time");
}

static void test_tonemap(void)
{
    write_plane_scene("plane.txt", "4 4 4"); /* HDR: far above 1 */
    double c = centre_linear(4.0);
    test_image image;
    const unsigned char *p;
    TAP_OK(render("--transfer linear -o ${T}/clamp.png") == 0, "a bright plane renders");
    p = centre_of("clamp.png", &image);
    TAP_OK(p && p[1] == 255, "--tonemap none clamps (%.2f -> 255)", c);
    if (p)
        free(image.rgb);
    TAP_OK(render("--transfer linear --tonemap reinhard -o ${T}/reinhard.png") == 0, "--tonemap reinhard");
    p = centre_of("reinhard.png", &image);
    TAP_NEAR(p ? p[1] : -1, c / (1 + c) * 255, 1.5, "reinhard: c / (1 + c)");
    if (p)
        free(image.rgb);
    TAP_OK(render("--transfer linear --tonemap reinhard --exposure -2 -o ${T}/exposed.png") == 0, "--exposure");
    p = centre_of("exposed.png", &image);
    TAP_NEAR(p ? p[1] : -1, (c / 4) / (1 + c / 4) * 255, 1.5, "--exposure -2 divides by 4 before the tone map");
    if (p)
        free(image.rgb);
    TAP_OK(render("--transfer linear --tonemap aces -o ${T}/aces.png") == 0, "--tonemap aces");
    p = centre_of("aces.png", &image);
    double aces = (c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14);
    TAP_NEAR(p ? p[1] : -1, fmin(aces, 1.0) * 255, 1.5, "aces: Narkowicz's fit");
    if (p)
        free(image.rgb);
    write_plane_scene("plane.txt", "0.5 0.5 0.5");
}

static void test_contact_sheet(void)
{
    TAP_OK(render("--contact-sheet ${T}/sheet.png -o ${T}/sheet_frame.png") == 0, "--contact-sheet renders");
    test_image image;
    char path[1024];
    snprintf(path, sizeof path, "%s/sheet.png", folder);
    int rc = read_png_rgb(path, &image);
    /* 10 tiles (beauty + 9 AOVs) in 3 columns, 4-pixel gaps */
    TAP_OK(rc == 0 && image.width == 3 * SIZE + 4 * 4 && image.height == 4 * SIZE + 5 * 4,
           "the sheet is a 3x4 grid of frame-sized tiles: %dx%d", rc ? 0 : image.width, rc ? 0 : image.height);
    if (rc == 0)
        free(image.rgb);
}

int main(void)
{
    folder = make_temp_folder();
    if (!folder) {
        TAP_OK(0, "cannot make a temporary folder");
        return tap_done();
    }
    setenv("T", folder, 1);
    write_text_file(folder, "plane.obj", PLANE_OBJ);
    write_text_file(folder, "plane.mtl", "newmtl surface\nKd 0.5 0.5 0.5\nKs 1 1 1\nNs 30\n");
    write_plane_scene("plane.txt", "0.5 0.5 0.5");
    test_views();
    test_forward_matches_deferred();
    test_exr();
    test_png_formats();
    test_tonemap();
    test_contact_sheet();
    remove_temp_folder(folder);
    return tap_done();
}
