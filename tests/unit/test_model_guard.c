/* model_guard: headers that announce more than their data holds are refused, with the
 * count in the reason; plausible headers, data it does not know and headers longer than
 * the head it was given pass. */
#include <string.h>

#include "model_guard.h"
#include "tap.h"

static int check(const char *text, size_t head_size, size_t size, const char *format,
                 char *why)
{
    why[0] = '\0';
    return em_model_guard_check((const unsigned char *)text, head_size, size, format, why, 256);
}

static void expect_bytes(const char *what, const char *text, size_t size, const char *format,
                         int expected, const char *words)
{
    char why[256];
    int rc = check(text, size, size, format, why);
    TAP_OK(rc == expected && (!words || strstr(why, words)), "%s: %s%s", what,
           rc ? "refused: " : "passed", why);
}

static void expect(const char *what, const char *text, const char *format, int expected,
                   const char *words)
{
    expect_bytes(what, text, strlen(text), format, expected, words);
}

/* A string literal with NUL bytes in it, and its length. */
#define BYTES(literal) literal, sizeof literal - 1

int main(void)
{
    expect("a plausible ASCII PLY",
           "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n0\n1\n2\n",
           "ply", 0, NULL);
    expect("PLY element counts add up",
           "ply\nformat ascii 1.0\nelement vertex 400\nproperty float x\nelement face 400\n"
           "property list uchar int vertex_indices\nend_header\n0\n",
           "ply", -1, "announces 800 elements");
    expect("the upper-case PLY magic, indented lines",
           "PLY\n  element vertex 999999\n  end_header\n", NULL, -1, "announces 999999");
    expect("a PLY header cut before end_header", "ply\nformat ascii 1.0\nelement vertex 1\n",
           "ply", -1, "no end_header");
    expect("Assimp's loose PLY magic (\"plyxyz\") in a .ply", "plyxyz\nformat ascii 1.0\n", "ply",
           -1, "no end_header");
    expect("the same text in a file not named .ply is not PLY", "plyxyz\nformat ascii 1.0\n",
           "obj", 0, NULL);
    expect("... but is under a name no importer takes it by (.glb: Assimp finds \"ply\")",
           "plyzgl\nformat ascii 1.0\nelement vertex 4000\n", "glb", -1, "no end_header");
    expect("data named .gltf without glTF's signature (Assimp would guess another format)",
           "Hvindexarrayt ", "gltf", -1, "not glTF");
    expect("... named .glb", "Hvindexarrayt ", "glb", -1, "not glTF");
    expect("glTF JSON after a byte order mark and blanks", "\xEF\xBB\xBF \n{\"asset\":{}}", "gltf", 0,
           NULL);
    expect("the same data under another name is left to Assimp", "Hvindexarrayt ", "obj", 0,
           NULL);
    expect("... and under no name", "plyzgl\nformat ascii 1.0\nelement vertex 4000\n", NULL, -1,
           "no end_header");
    expect("end_header at the very end of the data", "ply\nformat ascii 1.0\nend_header",
           "ply", 0, NULL);
    expect("the magic on the second line after a line end (Assimp skips the first line)",
           "\r\nply\nelement vertex 4000000000\nend_header\n", "ply", -1,
           "announces 4000000000");
    expect_bytes("... after a NUL and the rest of its line",
                 BYTES("\0junk\nply\nelement vertex 4000000000\nend_header\n"), "glb", -1,
                 "announces 4000000000");
    expect("\"end_header\" before a vertical tab ends no header (Assimp's token ends)",
           "ply\nformat ascii 1.0\nelement vertex 4\nend_header\v\n0\n1\n2\n3\n", "ply", -1,
           "no end_header");
    expect("... before a form feed it does",
           "ply\nformat ascii 1.0\nelement vertex 4\nend_header\f\n0\n1\n2\n3\n", "ply", 0, NULL);
    expect("a first line that does not start with a line end is not skipped",
           "junk\nply\nelement vertex 4000000000\nend_header\n", "ply", 0, NULL);
    expect("a 30-digit count saturates instead of wrapping",
           "ply\nelement v 123456789012345678901234567890\nend_header\n", "ply", -1,
           "18446744073709551615");
    expect("a plausible OFF", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "off", 0, NULL);
    expect("OFF faces beyond the size", "OFF\n# comment\n3 1000000000 0\n0 0 0\n", "off", -1,
           "announces 1000000000 faces");
    expect("OFF without its keyword, known by its name", "1000000000 1 0\n", "off", -1,
           "1000000000 vertices");
    expect("the same numbers in a file not named .off", "1000000000 1 0\n", "obj", 0, NULL);
    expect("COFF with a dimension (nOFF): the dimension is not a count",
           "CnOFF 3\n2000 1 0\n", "off", -1, "2000 vertices");
    expect_bytes("a GLB whose JSON chunk fits",
                 BYTES("glTF\x02\0\0\0\x1c\0\0\0\x04\0\0\0JSON{}  "), "glb", 0, NULL);
    expect_bytes("a GLB whose JSON chunk claims 4 GB",
                 BYTES("glTF\x02\0\0\0\x1c\0\0\0\xff\xff\xff\xff" "JSON"), "glb", -1,
                 "4294967295 bytes");
    expect("glTF MIME types with their '/' pass",
           "{\"images\":[{\"mimeType\" : \"image/png\"},{\"uri\":\"data:image/jpeg;base64,AA\"}],"
           "\"buffers\":[{\"uri\":\"data:;base64,AA\"},{\"uri\":\"data:,x\"}]}",
           "gltf", 0, NULL);
    expect("a glTF mimeType without '/'", "{\"images\":[{\"mimeType\":\"imageopng\"}]}", "gltf", -1,
           "\"imageopng\"");
    expect("a data URI whose media type has no '/'",
           "{\"images\":[{\"uri\":\"data:imagepng;base64,AAAA\"}]}", NULL, -1, "\"imagepng\"");
    expect("a key named like a MIME type value is not judged", "{\"imageopng\":{\"mimeType\":1}}",
           "gltf", 0, NULL);
    expect("an escaped MIME type is not judged", "{\"mimeType\":\"image\\u002fpng\"}", "gltf", 0,
           NULL);
    expect_bytes("a GLB whose JSON holds a MIME type without '/'",
                 BYTES("glTF\x02\0\0\0\x40\0\0\0\x1c\0\0\0JSON{\"mimeType\":\"imageopng\"}"),
                 "glb", -1, "imageopng");
    char big[200];
    size_t json_length = 150;
    TAP_OK(em_model_guard_wanted((const unsigned char *)"glTF\x02\0\0\0\0\0\0\0\x96\0\0\0JSON", 20,
                                 100000, "glb") == 20 + json_length,
           "for a GLB, the guard wants all of the JSON chunk");
    memset(big, ' ', sizeof big);
    big[0] = '{';
    TAP_OK(em_model_guard_wanted((const unsigned char *)big, 100, 5000, "gltf") == 5000 &&
               em_model_guard_wanted((const unsigned char *)"ply\n", 4, 5000, "ply") == 4,
           "for glTF JSON the whole file, for other formats only the head");
    expect("OBJ text passes untouched", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "obj", 0, NULL);

    char why[256];
    static const char long_header[] = "ply\ncomment a header longer than the head\n";
    TAP_OK(check(long_header, sizeof long_header - 1, 1000000, "ply", why) == 0,
           "a header that goes on past the head it was given is passed on unchecked");
    return tap_done();
}
