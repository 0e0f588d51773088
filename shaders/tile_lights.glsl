// tile_lights.glsl: where the tiled lighting keeps each tile's lights: light_cull.comp
// writes them, the tiled lighting.frag reads them, gpu/pipeline.c sizes the buffer. The
// tile at (x, y) of a row of u_tile_columns tiles has em_tile_summaries() +
// em_tile_words() words from em_tile_first_word(tile): first the summaries, a bit for
// each mask word that has a light in it (which the shading loop skips to), then the mask
// words, a bit for each light. Needs u_light_count (shading.glsl) before it.
layout(std430, binding = EM_TILE_LIGHTS_BINDING) buffer TileLightMasks {
    uint tile_masks[];
};

uniform int u_tile_columns;

int em_tile_words()
{
    return (u_light_count + 31) / 32;
}

int em_tile_summaries()
{
    return (em_tile_words() + 31) / 32;
}

// The tile's first summary word; its mask word w is em_tile_summaries() + w after it.
int em_tile_first_word(ivec2 tile)
{
    return (tile.y * u_tile_columns + tile.x) * (em_tile_summaries() + em_tile_words());
}
