/* scene: the data model of an Emerald scene file and its parser.
 *
 * Owns: reading a scene file (SCENE-FORMAT.md: the original grammar plus emerald's
 * [camera] and [render] sections), validating every value, and resolving model paths
 * against the scene folder, the current folder and --asset-root folders. No GL, no
 * Assimp: a parsed scene is plain data, so it can be checked before any GPU work. */
#ifndef EM_SCENE_H
#define EM_SCENE_H

#include <stdbool.h>
#include <stddef.h>

#include "error.h"

/* A closed Catmull-Rom loop: N >= 4 control points, one lap per period. The parser
 * leaves it uniform (the original's); anim.h's em_paths_prepare can change how it is
 * parameterised and timed. */
typedef struct {
    float (*points)[3];
    int point_count;
    float period;
    int line; /* line of the scene file that defined it */
    float alpha;        /* knot exponent: 0 uniform, 0.5 centripetal, 1 chordal */
    float *arc_lengths; /* NULL, or the cumulative length table of constant speed */
    int arc_samples;    /* entries of arc_lengths */
} em_path;

typedef struct {
    float position[3]; /* world space for free lights, model space for attached ones */
    float color[3];    /* linear, may exceed 1 */
    int line;
} em_light_def;

/* One line of [models] or [flat]. */
typedef struct {
    char *model_path;    /* as written in the file */
    char *resolved_path; /* filled by em_scene_resolve_paths; NULL before */
    float rotation[3];   /* radians, applied as Rx(-rx) * Ry(-ry) * Rz(rz) */
    float position[3];
    float scale;         /* > 0 */
    int anim_id;         /* -1: static; else index into paths */
    float anim_start;
    em_light_def *lights; /* attached lights, offsets in model space */
    int light_count;
    bool flat;           /* from [flat]: unlit, one colour */
    int line;
    int path_column;     /* 1-based column of model_path in its line, for messages */
} em_instance_def;

typedef struct {
    bool present;
    int move_path; /* -1: none */
    float move_start;
    int look_path; /* -1: none */
    float look_start;
    int line;
} em_camera_anim;

/* [camera]: each value comes with a has_ flag so defaults and CLI can fill the rest. */
typedef struct {
    bool has_fov, has_near, has_far, has_position, has_look_at;
    float fov_degrees;
    float near_plane, far_plane;
    float position[3];
    float look_at[3];
} em_camera_def;

/* A [render] line, as written: `key v1 v2 ...`. Its meaning (which keys, which values)
 * is the command line's option table's: the values are kept joined by commas, as the
 * option of the same name takes them ("background 0 0 1" is `--background 0,0,1`). */
#define EM_MAX_RENDER_VALUES 8
typedef struct {
    char *key;
    char *value;      /* the values joined by ',' */
    int value_count;
    int line, key_column;
    int value_columns[EM_MAX_RENDER_VALUES];
} em_render_entry;

typedef struct {
    char *file_path; /* the scene file as given */
    char *folder;    /* its folder, for resolving model paths */
    em_path *paths;
    int path_count;
    em_light_def *lights; /* free lights of [lights] */
    int light_count;
    em_instance_def *instances; /* [models] and [flat], in file order */
    int instance_count;
    em_camera_anim camera_anim;
    em_camera_def camera;
    em_render_entry *render_entries; /* [render] lines in file order */
    int render_entry_count;
} em_scene;

/* Parses a scene held in memory; file_name is used for messages and for folder.
 * Returns 0, or -1 with err filled (FILE:LINE:COL, exit code EM_EXIT_INPUT). The scene
 * is overwritten; after a failure it holds nothing (freed and zeroed), so calling
 * em_scene_free on it is allowed but not needed. */
int em_scene_parse(const char *text, size_t length, const char *file_name, em_scene *scene,
                   em_error *err);

/* Reads and parses a scene file. */
int em_scene_load(const char *file_name, em_scene *scene, em_error *err);

/* Resolves every instance's model_path: the scene folder, then the current folder, then
 * each of asset_roots in order. An absolute path is used as it is. A path found nowhere
 * is an error naming the scene line and the places tried. */
int em_scene_resolve_paths(em_scene *scene, const char *const *asset_roots, int root_count,
                           em_error *err);

void em_scene_free(em_scene *scene);

#endif
