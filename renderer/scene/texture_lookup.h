/* texture_lookup: finding a texture file a model names with the wrong letter case
 * (models made on Windows or macOS name "TEST.PNG" for test.png). */
#ifndef EM_TEXTURE_LOOKUP_H
#define EM_TEXTURE_LOOKUP_H

#include <stdbool.h>
#include <stddef.h>

/* When path does not exist: a file whose name matches path's last component but for
 * letter case, first in path's own folder, then in the model's folder. Writes it to
 * out and returns true; false when there is none (or path exists). */
bool em_texture_case_insensitive(const char *path, const char *model_path, char *out,
                                 size_t size);

#endif
