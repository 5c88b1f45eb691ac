/* keys_run.c — scenario keys of the run as a whole: physics switches, time, output. */
#include "lasr/schema.h"
#include <math.h>

const lasr_key_def lasr_keys_run[] = {
    {"physics.mechanics", LASR_T_ENUM, "elastic", 0, 0, 0, "", "none|elastic|ldpm",
     "mechanics of the scene: none (chemistry only, no mesh), elastic facets, or the full LDPM facet law"},
    {"physics.chemistry", LASR_T_BOOL, "true", 0, 0, 0, "", NULL,
     "integrate the ASR chemistry (false: mechanics only, e.g. imposed eigenstrain)"},
    {"time.end_days", LASR_T_DOUBLE, "365", 0, 1e6, LASR_KEY_MIN_EXCLUSIVE, "day", NULL,
     "simulated duration"},
    {"time.output_interval_days", LASR_T_DOUBLE, "7", 0, 1e6, LASR_KEY_MIN_EXCLUSIVE, "day", NULL,
     "interval between output rows of series.csv (the end time is always written)"},
    {"output.fields", LASR_T_BOOL, "true", 0, 0, 0, "", NULL,
     "write per-step fields to result.h5/result.xdmf (false: series and summary only)"},
    {"output.field_every", LASR_T_INT, "4", 1, 1e9, 0, "", NULL,
     "write fields to result.h5 at every N-th output time (t = 0 and the end are always written)"},
    {"output.mesh_detail", LASR_T_ENUM, "lean", 0, 0, 0, "", "full|lean",
     "what /mesh in mesh.h5 holds (lasr mesh): lean = particles, tets, facet nodes, area and the "
     "facet triangles over shared vertices; full adds the facet tet, area_vector, centroid, frame "
     "n/m/l, length and volumes"},
    {"output.plot", LASR_T_BOOL, "true", 0, 0, 0, "", NULL,
     "draw series.png with gnuplot when gnuplot is installed (series.gp is always written)"},
    {"output.crack_opening_mm", LASR_T_DOUBLE, "0.001", 0, 10, LASR_KEY_MIN_EXCLUSIVE, "mm", NULL,
     "a facet whose crack opening exceeds this counts in cracked_facet_fraction (physics.mechanics: ldpm)"},
    {NULL, 0, NULL, 0, 0, 0, NULL, NULL, NULL},
};
