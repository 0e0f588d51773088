/* contact_sheet: tile layout, box-filtered shrinking and labels. */
#include "contact_sheet.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-braces"
#include "stb_easy_font.h"
#pragma GCC diagnostic pop

#define LABEL_SCALE 2 /* the font's cells are 7 pixels high: doubled to be readable */
#define GAP 4

int em_contact_sheet_init(em_contact_sheet *sheet, int frame_width, int frame_height,
                          int tile_count, em_error *err)
{
    memset(sheet, 0, sizeof *sheet);
    sheet->shrink = 1;
    while (frame_width / sheet->shrink > 640)
        sheet->shrink *= 2;
    sheet->tile_width = frame_width / sheet->shrink;
    sheet->tile_height = frame_height / sheet->shrink;
    sheet->tile_count = tile_count;
    int columns = tile_count < EM_SHEET_COLUMNS ? tile_count : EM_SHEET_COLUMNS;
    int rows = (tile_count + EM_SHEET_COLUMNS - 1) / EM_SHEET_COLUMNS;
    sheet->width = columns * sheet->tile_width + (columns + 1) * GAP;
    sheet->height = rows * sheet->tile_height + (rows + 1) * GAP;
    sheet->rgba = calloc((size_t)sheet->width * sheet->height, 4);
    if (!sheet->rgba)
        return em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0, "out of memory for a contact sheet");
    for (size_t i = 0; i < (size_t)sheet->width * sheet->height; i++)
        memcpy(sheet->rgba + 4 * i, (unsigned char[4]){40, 40, 40, 255}, 4);
    return 0;
}

static unsigned sample(const void *pixels, int bit_depth, size_t index)
{
    if (bit_depth == 16)
        return ((const unsigned short *)pixels)[index] >> 8;
    return ((const unsigned char *)pixels)[index];
}

/* Mean of the shrink x shrink block of frame pixels under tile pixel (x, y). */
static void shrink_pixel(const em_contact_sheet *sheet, const void *pixels, int bit_depth,
                         int x, int y, unsigned char out[4])
{
    int frame_width = sheet->tile_width * sheet->shrink, s = sheet->shrink;
    for (int c = 0; c < 3; c++) {
        unsigned sum = 0;
        for (int dy = 0; dy < s; dy++)
            for (int dx = 0; dx < s; dx++)
                sum += sample(pixels, bit_depth,
                              ((size_t)(y * s + dy) * frame_width + (size_t)(x * s + dx)) * 4 + c);
        out[c] = (unsigned char)((sum + (unsigned)(s * s) / 2) / (unsigned)(s * s));
    }
    out[3] = 255;
}

static void fill_rect(em_contact_sheet *sheet, int x0, int y0, int x1, int y1,
                      const unsigned char color[4])
{
    for (int y = y0 < 0 ? 0 : y0; y < y1 && y < sheet->height; y++)
        for (int x = x0 < 0 ? 0 : x0; x < x1 && x < sheet->width; x++)
            memcpy(sheet->rgba + ((size_t)y * sheet->width + x) * 4, color, 4);
}

/* stb_easy_font returns axis-aligned quads: each becomes a filled rectangle. */
static void draw_label(em_contact_sheet *sheet, int left, int top, const char *label)
{
    static char vertices[64 * 270];
    char text[64];
    snprintf(text, sizeof text, "%s", label);
    int width = stb_easy_font_width(text) * LABEL_SCALE;
    fill_rect(sheet, left, top, left + width + 6, top + 7 * LABEL_SCALE + 6,
              (unsigned char[4]){0, 0, 0, 255});
    int quads = stb_easy_font_print(0, 0, text, NULL, vertices, sizeof vertices);
    for (int q = 0; q < quads; q++) {
        const float *v0 = (const float *)(vertices + (size_t)q * 64);
        const float *v2 = (const float *)(vertices + (size_t)q * 64 + 32);
        fill_rect(sheet, left + 3 + (int)(v0[0] * LABEL_SCALE), top + 3 + (int)(v0[1] * LABEL_SCALE),
                  left + 3 + (int)(v2[0] * LABEL_SCALE), top + 3 + (int)(v2[1] * LABEL_SCALE),
                  (unsigned char[4]){255, 255, 255, 255});
    }
}

void em_contact_sheet_put(em_contact_sheet *sheet, int index, const void *pixels,
                          int bit_depth, const char *label)
{
    int left = GAP + (index % EM_SHEET_COLUMNS) * (sheet->tile_width + GAP);
    int top = GAP + (index / EM_SHEET_COLUMNS) * (sheet->tile_height + GAP);
    for (int y = 0; y < sheet->tile_height; y++)
        for (int x = 0; x < sheet->tile_width; x++)
            shrink_pixel(sheet, pixels, bit_depth, x, y,
                         sheet->rgba + ((size_t)(top + y) * sheet->width + left + x) * 4);
    draw_label(sheet, left, top, label);
}

void em_contact_sheet_free(em_contact_sheet *sheet)
{
    free(sheet->rgba);
    memset(sheet, 0, sizeof *sheet);
}
