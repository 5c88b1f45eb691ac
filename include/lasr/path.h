/* path.h — small path helpers shared by the scenario and sweep loaders. */
#ifndef LASR_PATH_H
#define LASR_PATH_H

/* File name without its folder and a .yaml/.yml ending ("a/b/scene.yaml" → "scene");
 * malloc'ed, NULL when out of memory. */
char *lasr_path_stem(const char *path);

#endif
