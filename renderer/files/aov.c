/* aov: names and channel layout of the arbitrary output values. */
#include "aov.h"

#include <stdio.h>
#include <string.h>

static const em_aov_info AOVS[EM_AOV_COUNT] = {
    [EM_AOV_POSITION] = {"position", {"P.X", "P.Y", "P.Z"}, 3, false, EM_EXR_DATA},
    [EM_AOV_NORMAL] = {"normal", {"N.X", "N.Y", "N.Z"}, 3, false},
    [EM_AOV_ALBEDO] = {"albedo", {"albedo.R", "albedo.G", "albedo.B"}, 3, true},
    [EM_AOV_SPECULAR] = {"specular", {"specular.Y"}, 1, false},
    [EM_AOV_SHININESS] = {"shininess", {"shininess.Y"}, 1, false},
    [EM_AOV_DEPTH] = {"depth", {"Z"}, 1, false, EM_EXR_DATA},
    [EM_AOV_SSAO] = {"ssao", {"AO.Y"}, 1, false},
    [EM_AOV_SSAO_RAW] = {"ssao-raw", {"AO_raw.Y"}, 1, false},
    [EM_AOV_INSTANCE] = {"instance", {"id.instance"}, 1, false, EM_EXR_UINT, true, true},
    [EM_AOV_MESH] = {"mesh", {"id.mesh"}, 1, false, EM_EXR_UINT, true, true},
    [EM_AOV_MATERIAL] = {"material", {"id.material"}, 1, false, EM_EXR_UINT, true, true},
    [EM_AOV_MOTION] = {"motion", {"motion.X", "motion.Y"}, 2, false, EM_EXR_DATA, true, true},
    /* channels made from the ids by files/cryptomatte.c */
    [EM_AOV_CRYPTOMATTE] = {"cryptomatte", {NULL}, 0, false, EM_EXR_FLOAT32, true, true},
};

const em_aov_info *em_aov_describe(em_aov aov)
{
    return &AOVS[aov];
}

static int aov_by_name(const char *name, size_t length)
{
    for (int i = 0; i < EM_AOV_COUNT; i++)
        if (strlen(AOVS[i].name) == length && strncmp(AOVS[i].name, name, length) == 0)
            return i;
    return -1;
}

int em_aov_parse_list(const char *text, unsigned *set, char *message, size_t size)
{
    *set = 0;
    for (const char *start = text;;) {
        const char *comma = strchr(start, ',');
        size_t length = comma ? (size_t)(comma - start) : strlen(start);
        if (length == 3 && strncmp(start, "all", 3) == 0) {
            *set |= EM_AOV_ALL;
        } else {
            int aov = aov_by_name(start, length);
            if (aov < 0) {
                int used = snprintf(message, size, "unknown AOV \"%.*s\" (known: ",
                                    (int)length, start);
                for (int i = 0; i < EM_AOV_COUNT && used > 0 && (size_t)used < size; i++)
                    used += snprintf(message + used, size - (size_t)used, "%s, ", AOVS[i].name);
                if (used > 0 && (size_t)used < size)
                    snprintf(message + used, size - (size_t)used, "all)");
                return -1;
            }
            *set |= 1u << aov;
        }
        if (!comma)
            return 0;
        start = comma + 1;
    }
}

int em_aov_for_mode_name(const char *name)
{
    static const em_aov views[] = {EM_AOV_POSITION, EM_AOV_NORMAL, EM_AOV_ALBEDO,
                                   EM_AOV_SPECULAR, EM_AOV_SSAO};
    for (size_t i = 0; i < sizeof views / sizeof views[0]; i++)
        if (strcmp(AOVS[views[i]].name, name) == 0)
            return (int)views[i];
    return -1;
}
