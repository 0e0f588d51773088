/* model_guard: header counts of PLY, OFF and GLB data checked against the data's size, a
 * PLY header checked for its end, data named .gltf or .glb for glTF's signature, and the
 * MIME types of a glTF's JSON for their '/'.
 *
 * Each element a header announces takes at least one byte of the data, so a count larger
 * than the size is a damaged or hostile header, whatever the format's encoding. The scan
 * is deliberately small: it reads only what it needs and passes anything it does not
 * recognise on to Assimp, which reports real syntax errors better. */
#include "model_guard.h"

#include <ctype.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

typedef struct {
    const unsigned char *at, *end;
} cursor;

static bool starts_with(const cursor *c, const char *text)
{
    size_t length = strlen(text);
    return (size_t)(c->end - c->at) >= length && memcmp(c->at, text, length) == 0;
}

static void skip_line(cursor *c)
{
    while (c->at < c->end && *c->at != '\n')
        c->at++;
    if (c->at < c->end)
        c->at++;
}

static void skip_blanks(cursor *c)
{
    while (c->at < c->end && (*c->at == ' ' || *c->at == '\t'))
        c->at++;
}

static void skip_space(cursor *c)
{
    while (c->at < c->end && isspace(*c->at))
        c->at++;
}

/* As Assimp's OFF reader: white space, line ends and '#' comment lines. */
static void skip_space_and_comments(cursor *c)
{
    for (;;) {
        while (c->at < c->end && isspace(*c->at))
            c->at++;
        if (c->at < c->end && *c->at == '#')
            skip_line(c);
        else
            return;
    }
}

/* A decimal number, saturated at UINT64_MAX; false when there is no digit. */
static bool read_count(cursor *c, uint64_t *value)
{
    if (c->at >= c->end || !isdigit(*c->at))
        return false;
    *value = 0;
    for (; c->at < c->end && isdigit(*c->at); c->at++)
        *value = *value > (UINT64_MAX - 9) / 10 ? UINT64_MAX : *value * 10 + (*c->at - '0');
    return true;
}

static int refuse(char *why, size_t why_size, uint64_t count, const char *what, size_t size)
{
    snprintf(why, why_size,
             "its header announces %llu %s, more than its %zu bytes can hold (a damaged or "
             "truncated file)",
             (unsigned long long)count, what, size);
    return -1;
}

/* ---- PLY: `element NAME COUNT` lines up to `end_header` ------------------------------ */

/* A line end to Assimp's text parsers (IsLineEnd). */
static bool assimp_line_end(unsigned char c)
{
    return c == '\n' || c == '\r' || c == '\f' || c == '\0';
}

/* What ends a token for Assimp's PLY header parser (TokenMatch): a blank or a line end,
 * not C's isspace, which also takes '\v': "end_header\v" is no end to Assimp, which
 * then read on for a header end that never came (found by make fuzz). */
static bool ends_ply_token(unsigned char c)
{
    return c == ' ' || c == '\t' || assimp_line_end(c);
}

static bool at_word(const cursor *c, const char *word)
{
    size_t length = strlen(word);
    return starts_with(c, word) && c->at + length < c->end && ends_ply_token(c->at[length]);
}

/* Where Assimp's PLY reader looks for its magic: the first line, or the second where the
 * first byte ends a line (it skips through the first '\n'). A header seen only at the
 * start let "\nply" with a count of 4e9 through, which hung it. */
static cursor ply_magic_line(cursor c)
{
    if (c.at < c.end && assimp_line_end(*c.at))
        skip_line(&c);
    return c;
}

/* Formats whose one importer reads data by its name alone: a first line like "plyxyz"
 * is theirs to reject. */
static bool read_by_name_alone(const char *format)
{
    static const char *const formats[] = {"obj", "off", "stl"};
    for (size_t i = 0; format && i < sizeof formats / sizeof formats[0]; i++)
        if (strcasecmp(format, formats[i]) == 0)
            return true;
    return false;
}

/* Assimp's PLY reader takes any line starting with "ply", in any case, as its magic. It
 * reads data named .ply; data of no known name, or of a name whose importers all turn it
 * down by its signature (.glb, .gltf), goes to the first importer that finds its token in
 * the data, which for PLY is "ply" anywhere in its first bytes ("plyzgl" with no
 * end_header hung it under the name .glb; found by make fuzz). Under the names of
 * read_by_name_alone, only the word "ply" counts. */
static bool is_ply(const cursor *c, const char *format)
{
    if (c->end - c->at < 3 || strncasecmp((const char *)c->at, "ply", 3) != 0)
        return false;
    if (!read_by_name_alone(format))
        return true;
    return c->end - c->at == 3 || !isalnum(c->at[3]);
}

/* Assimp 5.2 loops forever on a header that ends before its end_header line (a file cut
 * short in its header), so that line must be there. A header longer than the head that
 * files are read to is passed on unchecked. */
static int check_ply(cursor c, size_t head_size, size_t size, char *why, size_t why_size)
{
    uint64_t total = 0;
    bool ended = false;
    for (; c.at < c.end; skip_line(&c)) {
        skip_blanks(&c);
        ended = at_word(&c, "end_header") ||
                (starts_with(&c, "end_header") && c.at + strlen("end_header") == c.end);
        if (ended)
            break;
        if (!at_word(&c, "element"))
            continue;
        c.at += strlen("element");
        skip_blanks(&c);
        while (c.at < c.end && !isspace(*c.at))
            c.at++; /* the element's name */
        skip_blanks(&c);
        uint64_t count;
        if (read_count(&c, &count))
            total = total > UINT64_MAX - count ? UINT64_MAX : total + count;
    }
    if (!ended && head_size == size) {
        snprintf(why, why_size, "its PLY header has no end_header line (a truncated file)");
        return -1;
    }
    return total > size ? refuse(why, why_size, total, "elements", size) : 0;
}

/* ---- OFF: [ST][C][N][4][n]OFF [dimension] vertices faces edges ----------------------- */

/* Follows Assimp's reader: the prefix letters, then "OFF" with nothing required after
 * it, so that the numbers read here are the numbers it reads. */
static bool skip_off_keyword(cursor *c, bool *has_dimension)
{
    static const char *const prefixes[] = {"ST", "C", "N", "4"};
    for (size_t i = 0; i < sizeof prefixes / sizeof prefixes[0]; i++)
        if (starts_with(c, prefixes[i]))
            c->at += strlen(prefixes[i]);
    *has_dimension = starts_with(c, "n");
    if (*has_dimension)
        c->at++;
    if (!starts_with(c, "OFF"))
        return false;
    c->at += strlen("OFF");
    return true;
}

static int check_off(cursor c, size_t size, bool by_name, char *why, size_t why_size)
{
    skip_space_and_comments(&c);
    cursor start = c;
    bool has_dimension;
    if (!skip_off_keyword(&c, &has_dimension)) {
        if (!by_name)
            return 0; /* not OFF data: nothing to check */
        c = start;    /* OFF allows leaving the keyword out */
        has_dimension = false;
    }
    skip_space_and_comments(&c);
    uint64_t dimension, vertices, faces;
    if (has_dimension && read_count(&c, &dimension))
        skip_space_and_comments(&c);
    if (!read_count(&c, &vertices))
        return 0;
    skip_space_and_comments(&c);
    if (!read_count(&c, &faces))
        faces = 0;
    if (vertices > size)
        return refuse(why, why_size, vertices, "vertices", size);
    return faces > size ? refuse(why, why_size, faces, "faces", size) : 0;
}

/* ---- glTF: the MIME types of its JSON ------------------------------------------------ */

/* Assimp 5.2 takes an embedded image's file type from after the '/' of its MIME type
 * ("image/png") without checking that there is one, and crashes when there is not. The
 * JSON is scanned for the values of "mimeType" keys and for the media types of data URIs;
 * each must hold a '/' (as every MIME type does). Values with escapes are not judged. */
static bool mime_type_valid(const unsigned char *text, size_t length)
{
    return length == 0 || memchr(text, '/', length) || memchr(text, '\\', length);
}

static size_t data_uri_media_length(const unsigned char *text, size_t length)
{
    size_t n = strlen("data:");
    if (length < n || memcmp(text, "data:", n) != 0)
        return 0;
    size_t end = n;
    while (end < length && text[end] != ';' && text[end] != ',')
        end++;
    return end - n;
}

static int refuse_mime(char *why, size_t why_size, const unsigned char *text, size_t length)
{
    snprintf(why, why_size,
             "a MIME type without a '/' (\"%.*s\"): not a valid glTF file (a damaged one)",
             (int)(length < 40 ? length : 40), (const char *)text);
    return -1;
}

static int check_gltf_json(cursor c, char *why, size_t why_size)
{
    bool value_of_mime = false;
    while (c.at < c.end) {
        if (*c.at++ != '"')
            continue;
        const unsigned char *text = c.at;
        while (c.at < c.end && *c.at != '"')
            c.at += *c.at == '\\' && c.at + 1 < c.end ? 2 : 1;
        size_t length = (size_t)(c.at - text);
        c.at += c.at < c.end; /* the closing quote */
        cursor after = c;
        skip_space(&after);
        bool key = after.at < after.end && *after.at == ':';
        size_t media = key ? 0 : data_uri_media_length(text, length);
        if (value_of_mime && !key && !mime_type_valid(text, length))
            return refuse_mime(why, why_size, text, length);
        if (media && !mime_type_valid(text + strlen("data:"), media))
            return refuse_mime(why, why_size, text + strlen("data:"), media);
        value_of_mime = key && length == strlen("mimeType") && memcmp(text, "mimeType", length) == 0;
    }
    return 0;
}

static bool is_gltf_json(cursor c, const char *format)
{
    skip_space(&c);
    return (format && strcasecmp(format, "gltf") == 0) || (c.at < c.end && *c.at == '{');
}

/* ---- GLB: the first chunk (the JSON of glTF 2, the scene of glTF 1) ------------------- */

enum { GLB_LENGTH_OFFSET = 12, GLB_CHUNK_OFFSET = 20 }; /* after magic, version, length */

static uint64_t glb_first_chunk_length(const unsigned char *head)
{
    const unsigned char *field = head + GLB_LENGTH_OFFSET;
    return (uint64_t)field[0] | (uint64_t)field[1] << 8 | (uint64_t)field[2] << 16 |
           (uint64_t)field[3] << 24;
}

static int check_glb(const unsigned char *head, size_t head_size, size_t size, char *why,
                     size_t why_size)
{
    if (head_size < GLB_LENGTH_OFFSET + 4)
        return 0;
    uint64_t length = glb_first_chunk_length(head);
    if (length > size)
        return refuse(why, why_size, length, "bytes of scene description", size);
    if (head_size <= GLB_CHUNK_OFFSET)
        return 0;
    size_t json_end = GLB_CHUNK_OFFSET + length < head_size ? GLB_CHUNK_OFFSET + length
                                                             : head_size;
    cursor json = {head + GLB_CHUNK_OFFSET, head + json_end};
    return check_gltf_json(json, why, why_size);
}

size_t em_model_guard_wanted(const unsigned char *head, size_t head_size, size_t size,
                             const char *format)
{
    cursor c = {head, head + head_size};
    size_t wanted = head_size;
    if (starts_with(&c, "glTF") && head_size >= GLB_LENGTH_OFFSET + 4)
        wanted = GLB_CHUNK_OFFSET + glb_first_chunk_length(head); /* all of the JSON */
    else if (is_gltf_json(c, format))
        wanted = size;
    return wanted < size ? wanted : size;
}

/* ---- glTF by name: its signature ---------------------------------------------------- */

/* Assimp's glTF importers read .gltf and .glb data only with glTF's signature, and data
 * without it goes on to every other importer, each guessing by tokens it finds in it: the
 * Open Game Engine Exchange importer took "Hvindexarrayt " named .gltf and read past the
 * end of its buffer (found by make fuzz). Such data is no glTF, whatever it looks like. */
static bool named_gltf(const char *format)
{
    return format && (strcasecmp(format, "gltf") == 0 || strcasecmp(format, "glb") == 0);
}

static bool has_gltf_signature(cursor c)
{
    if (starts_with(&c, "glTF"))
        return true;
    if (starts_with(&c, "\xEF\xBB\xBF"))
        c.at += 3; /* a UTF-8 byte order mark */
    return is_gltf_json(c, NULL);
}

int em_model_guard_check(const unsigned char *head, size_t head_size, size_t size,
                         const char *format, char *why, size_t why_size)
{
    cursor c = {head, head + head_size}, magic = ply_magic_line(c);
    if (is_ply(&magic, format))
        return check_ply(magic, head_size, size, why, why_size);
    if (named_gltf(format) && !has_gltf_signature(c)) {
        snprintf(why, why_size,
                 "it is not glTF: a .gltf file holds JSON (from '{') and a .glb starts with "
                 "\"glTF\"");
        return -1;
    }
    if (starts_with(&c, "glTF"))
        return check_glb(head, head_size, size, why, why_size);
    if (is_gltf_json(c, format))
        return check_gltf_json(c, why, why_size);
    return check_off(c, size, format && strcasecmp(format, "off") == 0, why, why_size);
}
