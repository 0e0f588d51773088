/* size_limits: a frame size that cannot work is refused at once with exit 2, before any
 * buffer is allocated: the memory the render targets and frame buffers need (an
 * estimate) against the memory available (MemAvailable of /proc/meminfo, and tighter
 * where set: ulimit -v, the cgroup's memory.max). The GL limits are the renderer's
 * (em_renderer_create). */
#ifndef EM_SIZE_LIMITS_H
#define EM_SIZE_LIMITS_H

#include <stddef.h>

#include "emerald.h"

/* The bytes a render of these options and outputs needs: GPU targets (in main memory
 * on llvmpipe), read-back buffers, frame buffers and the writer's two batches. */
size_t em_limits_estimate_bytes(const em_render_options *options, const em_batch_desc *batch);

/* Compares the estimate with the memory available; 0, or EM_EXIT_USAGE after printing
 * an error naming both numbers. Needs no context. */
int em_limits_check_memory(const em_render_options *options, const em_batch_desc *batch);

#endif
