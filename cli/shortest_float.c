/* shortest_float: the shortest round-trip decimal form of a float (shortest_float.h). */
#include "shortest_float.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

void em_format_shortest_float(float value, char *out, size_t size)
{
    if (!isfinite(value)) {
        snprintf(out, size, "%g", (double)value);
        return;
    }
    for (int digits = 1; digits < 9; digits++) {
        snprintf(out, size, "%.*g", digits, (double)value);
        if (strtof(out, NULL) == value)
            return;
    }
    snprintf(out, size, "%.9g", (double)value);
}
