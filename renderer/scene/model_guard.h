/* model_guard: a look at a model's first bytes before Assimp sees them.
 *
 * Owns: refusing model data whose header announces more than the data can hold. Debian's
 * Assimp (5.2) trusts such numbers and allocates or loops over them before it reads any
 * further: an OFF header announcing 1e9 faces makes it construct 1e9 faces (minutes, and
 * gigabytes of memory, for a 30-byte file), a PLY element count of 4e9 makes it reserve
 * 48 GB, a GLB chunk length of 3.8e9 makes it zero-fill 3.8 GB; a PLY file cut short
 * inside its header makes it loop forever (or crash), and a glTF image whose MIME type
 * has no '/' makes it read address 1. Later Assimp versions check some of these
 * themselves. No Assimp, no GL: plain bytes in, a verdict out. */
#ifndef EM_MODEL_GUARD_H
#define EM_MODEL_GUARD_H

#include <stddef.h>

/* The first bytes of a file em_model_guard_check is given at least ... */
#define EM_MODEL_GUARD_HEAD 65536

/* ... and all it wants, judging by them (head, head_size; the file holds size bytes): the
 * head, or all of a glTF's JSON, whose MIME types are checked too. */
size_t em_model_guard_wanted(const unsigned char *head, size_t head_size, size_t size,
                             const char *format);

/* head: the first head_size bytes of the model (all of it when head_size == size);
 * size: its whole size in bytes; format: the file name's extension or the format hint
 * ("off", "ply", ...; NULL when there is none). Returns 0 when nothing announced exceeds
 * what size bytes can hold, or -1 with the reason in why ("its header announces ..."). */
int em_model_guard_check(const unsigned char *head, size_t head_size, size_t size,
                         const char *format, char *why, size_t why_size);

#endif
