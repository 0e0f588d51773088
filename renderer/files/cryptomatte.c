/* cryptomatte: name hashes, manifests and ranked id/coverage channels. */
#include "cryptomatte.h"

#include <murmurhash.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

float em_crypto_hash(const char *name, uint32_t *bits)
{
    uint32_t hash[1];
    lmmh_x86_32(name, (unsigned)strlen(name), 0, hash);
    uint32_t exponent = hash[0] >> 23 & 255u;
    if (exponent == 0 || exponent == 255)
        hash[0] ^= 1u << 23;
    float value;
    memcpy(&value, hash, sizeof value);
    if (bits)
        *bits = hash[0];
    return value;
}

/* Appends "name": "hex" to the manifest unless the name is there already (two
 * materials of one name are one matte). */
static void add_to_manifest(FILE *file, const char *name, bool *first, char **seen, int *seen_count)
{
    for (int i = 0; i < *seen_count; i++)
        if (strcmp(seen[i], name) == 0)
            return;
    seen[(*seen_count)++] = strdup(name);
    uint32_t bits;
    em_crypto_hash(name, &bits);
    fputs(*first ? "" : ",", file);
    em_json_write_string(file, name);
    fprintf(file, ":\"%08x\"", bits);
    *first = false;
}

typedef const char *(*name_of_id)(const em_id_table *ids, const em_scene *scene,
                                  const em_assets *assets, int id, char *out, size_t size);

static const char *instance_name(const em_id_table *ids, const em_scene *scene,
                                 const em_assets *assets, int id, char *out, size_t size)
{
    (void)ids, (void)assets;
    return em_id_instance_name(scene, id, out, size);
}

static const char *material_name(const em_id_table *ids, const em_scene *scene,
                                 const em_assets *assets, int id, char *out, size_t size)
{
    (void)scene;
    return em_id_material_name(ids, assets, id, out, size);
}

static int make_layer(em_crypto_layer *layer, const char *layer_name, int id_count,
                      name_of_id name_of, const em_id_table *ids, const em_scene *scene,
                      const em_assets *assets)
{
    snprintf(layer->name, sizeof layer->name, "%s", layer_name);
    uint32_t bits[1]; /* the key comes from the hash itself, without the exponent fix */
    lmmh_x86_32(layer_name, (unsigned)strlen(layer_name), 0, bits);
    char hex[16];
    snprintf(hex, sizeof hex, "%08x", bits[0]);
    snprintf(layer->key, sizeof layer->key, "%.7s", hex);
    static const char *const suffixes[EM_CRYPTO_CHANNELS] = {"R", "G", "B", "A"};
    for (int c = 0; c < EM_CRYPTO_CHANNELS; c++)
        snprintf(layer->channel_names[c], sizeof layer->channel_names[c], "%s00.%s", layer_name,
                 suffixes[c]);
    static const char *const keys[4] = {"name", "hash", "conversion", "manifest"};
    for (int k = 0; k < 4; k++)
        snprintf(layer->attribute_names[k], sizeof layer->attribute_names[k], "cryptomatte/%s/%s",
                 layer->key, keys[k]);
    layer->id_count = id_count + 1;
    layer->ids = calloc((size_t)layer->id_count, sizeof *layer->ids);
    char **seen = calloc((size_t)layer->id_count, sizeof *seen);
    size_t size = 0;
    FILE *file = layer->ids && seen ? open_memstream(&layer->manifest, &size) : NULL;
    if (!file) {
        free(seen);
        return -1;
    }
    fputc('{', file);
    bool first = true;
    int seen_count = 0;
    for (int id = 1; id <= id_count; id++) {
        char name[4200];
        name_of(ids, scene, assets, id, name, sizeof name);
        layer->ids[id] = em_crypto_hash(name, NULL);
        add_to_manifest(file, name, &first, seen, &seen_count);
    }
    fputc('}', file);
    for (int i = 0; i < seen_count; i++)
        free(seen[i]);
    free(seen);
    return fclose(file) == 0 ? 0 : -1;
}

int em_cryptomatte_init(em_cryptomatte *crypto, const em_id_table *ids, const em_scene *scene,
                        const em_assets *assets, em_error *err)
{
    memset(crypto, 0, sizeof *crypto);
    if (make_layer(&crypto->layers[0], "CryptoObject", scene->instance_count, instance_name, ids,
                   scene, assets) ||
        make_layer(&crypto->layers[1], "CryptoMaterial", ids->material_count, material_name, ids,
                   scene, assets)) {
        em_cryptomatte_free(crypto);
        return em_error_set(err, EM_EXIT_OUTPUT, NULL, 0, 0, "out of memory for Cryptomatte");
    }
    return 0;
}

void em_cryptomatte_free(em_cryptomatte *crypto)
{
    for (int l = 0; l < EM_CRYPTO_LAYERS; l++) {
        free(crypto->layers[l].manifest);
        free(crypto->layers[l].ids);
    }
    memset(crypto, 0, sizeof *crypto);
}

void em_cryptomatte_fill(const em_cryptomatte *crypto, int layer, const float *ids, int stride,
                         size_t pixels, float *values)
{
    const em_crypto_layer *l = &crypto->layers[layer];
    for (size_t i = 0; i < pixels; i++) {
        int id = (int)(ids[i * (size_t)stride] + 0.5f);
        bool covered = id > 0 && id < l->id_count;
        values[4 * i + 0] = covered ? l->ids[id] : 0.0f; /* rank 0: the one id seen */
        values[4 * i + 1] = covered ? 1.0f : 0.0f;       /* its coverage: all of the pixel */
        values[4 * i + 2] = 0.0f;                        /* rank 1: none */
        values[4 * i + 3] = 0.0f;
    }
}

int em_cryptomatte_attributes(const em_cryptomatte *crypto, em_exr_attribute *attributes)
{
    int count = 0;
    for (int l = 0; l < EM_CRYPTO_LAYERS; l++) {
        const em_crypto_layer *layer = &crypto->layers[l];
        const char *values[4] = {layer->name, "MurmurHash3_32", "uint32_to_float32", layer->manifest};
        for (int k = 0; k < 4; k++)
            attributes[count++] = (em_exr_attribute){layer->attribute_names[k], values[k]};
    }
    return count;
}
