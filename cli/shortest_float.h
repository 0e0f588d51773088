/* shortest_float: a float written with the fewest significant digits that read back
 * (strtof) to the very same float: 0.1f as "0.1", not "0.100000001", and never a
 * digit less than that needs. For CSV output that other tools read. */
#ifndef EM_SHORTEST_FLOAT_H
#define EM_SHORTEST_FLOAT_H

#include <stddef.h>

/* Writes value into out (32 bytes are always enough): the shortest %.Ng, N from 1 to 9
 * (9 digits round-trip every float); inf, -inf and nan as %g writes them. */
void em_format_shortest_float(float value, char *out, size_t size);

#endif
