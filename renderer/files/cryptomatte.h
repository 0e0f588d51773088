/* cryptomatte: Cryptomatte layers (specification 1.2) made from the id AOVs: the names of
 * instances (CryptoObject) and materials (CryptoMaterial) hashed with MurmurHash3_x86_32
 * (libmurmurhash) into float ids, the ranked id/coverage channels of each layer, and the
 * header keys: name, hash, conversion and the manifest of every name and its id.
 * Frames are not supersampled: rank 0 covers a covered pixel entirely. */
#ifndef EM_CRYPTOMATTE_H
#define EM_CRYPTOMATTE_H

#include <stdint.h>

#include "exr.h"
#include "ids.h"

#define EM_CRYPTO_LAYERS 2   /* CryptoObject, CryptoMaterial */
#define EM_CRYPTO_CHANNELS 4 /* per layer: id and coverage of ranks 0 and 1 */

typedef struct {
    char name[32];       /* "CryptoObject" */
    char key[8];         /* the first 7 hex digits of the layer name's hash (no fix) */
    char channel_names[EM_CRYPTO_CHANNELS][48]; /* "CryptoObject00.R", ... */
    char attribute_names[4][64];                /* cryptomatte/KEY/name, hash, ... */
    char *manifest;      /* JSON {"name": "3f800000", ...} */
    float *ids;          /* per emerald id (0: background, unused): the float id */
    int id_count;        /* entries of ids */
} em_crypto_layer;

typedef struct {
    em_crypto_layer layers[EM_CRYPTO_LAYERS];
} em_cryptomatte;

/* A name's Cryptomatte id: MurmurHash3_x86_32 (seed 0) with the exponent fix (an exponent
 * of 0 or 255 gets its lowest bit flipped, so that the float is neither denormal, nor
 * infinite, nor NaN). bits gets the integer (may be NULL). */
float em_crypto_hash(const char *name, uint32_t *bits);

/* The layers of a world's instances and materials. Errors: out of memory. */
int em_cryptomatte_init(em_cryptomatte *crypto, const em_id_table *ids, const em_scene *scene,
                        const em_assets *assets, em_error *err);
void em_cryptomatte_free(em_cryptomatte *crypto);

/* Fills layer `layer`'s 4 channels (values, 4 floats a pixel) from the frame's ids (one
 * float a pixel, stride floats apart). */
void em_cryptomatte_fill(const em_cryptomatte *crypto, int layer, const float *ids, int stride,
                         size_t pixels, float *values);

/* Appends the header keys of every layer (4 each) to attributes; returns how many. */
int em_cryptomatte_attributes(const em_cryptomatte *crypto, em_exr_attribute *attributes);

#endif
