/* contact_sheet: one picture of how a frame is composed: the beauty image and each AOV
 * visualisation side by side in a grid, each tile labelled (stb_easy_font's bitmap font). */
#ifndef EM_CONTACT_SHEET_H
#define EM_CONTACT_SHEET_H

#include "error.h"

#define EM_SHEET_COLUMNS 3
#define EM_SHEET_MAX_TILES 16

typedef struct {
    int tile_width, tile_height; /* each tile: the frame, halved while it is wider than 640 */
    int shrink;                  /* frame pixels per tile pixel along each side */
    int width, height;           /* the whole sheet */
    int tile_count;
    unsigned char *rgba;         /* width * height RGBA8, top row first */
} em_contact_sheet;

/* Allocates a sheet for up to tile_count tiles of a frame_width x frame_height frame. */
int em_contact_sheet_init(em_contact_sheet *sheet, int frame_width, int frame_height,
                          int tile_count, em_error *err);

/* Puts one image (RGBA, 8 or 16 bits per sample, top row first, frame-sized) into tile
 * `index` with a label. */
void em_contact_sheet_put(em_contact_sheet *sheet, int index, const void *pixels,
                          int bit_depth, const char *label);

void em_contact_sheet_free(em_contact_sheet *sheet);

#endif
